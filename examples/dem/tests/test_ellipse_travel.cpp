// Issue 18 item 5's travel check in a run (docs/shapes.md): two spinning ellipses rolling over
// each other through the driver's step (System::step, the ellipse law with friction). The contact
// point's travel over each surface, measured between steps from the contact solver in each
// body's frame, against the predictions from the step's motion at the start of the step:
// rollkin's Type 3 (the mean travel) and contact_travel (touching surfaces, theory §3.6), and
// overlap_travel (the overlap form). The predictions are first order in the step, so the per-step
// disagreement, summed over the run, is O(dt) relative; the touching forms keep an O(δ/ρ) part.
#include "shapes/ellipse_law.hpp"
#include "shapes/overlap_travel.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#include <cmath>
#include <vector>

using namespace dem;

namespace {

/// Σ_k |measured − predicted| / Σ_k |measured| over the steps in contact, per prediction.
struct TravelErrors {
  double type3 = 0;          ///< ½(δr^p + δr^q) against rollkin's Type 3
  double touching = 0;       ///< δr^p, δr^q against rollkin's contact_travel (tangential)
  double overlap = 0;        ///< δr^p, δr^q against overlap_travel
  double path = 0;           ///< Σ|½(δr^p + δr^q)| over the run: the rolled length
  double max_overlap = 0;    ///< δ/b_min: peak overlap over the smallest semi-axis
  int steps = 0;             ///< steps in contact
};

TravelErrors rolling_run(double dt, double kn = 1e3) {
  System<2> s;
  s.ellipses = true;
  s.aspect = 2;
  s.H = Mat<2>::Identity() * 20;
  s.add(Vec<2>(9.5, 10.0), 0.5, 1.0);
  s.add(Vec<2>(10.45, 10.05), 0.6, 1.0);
  s.angle = {0.3, 1.2};
  s.v[0] = Vec<2>(0.25, 0.0);
  s.v[1] = Vec<2>(-0.25, 0.0);
  s.w[0](0) = 5.0;  // opposite senses: the surfaces move together at the contact (rolling)
  s.w[1](0) = -4.0;
  s.law = ContactLaw{};
  s.law.kn = kn;
  s.law.kt = kn;
  s.law.gamma_n = 0;
  s.law.gamma_t = 0;
  s.dt = dt;
  s.prepare();
  TravelErrors r;
  double sum_t3 = 0, sum_pq = 0;
  Vec<2> warm = Vec<2>::Zero();
  bool was = false;
  shapes::EllipsoidContact<2> c0;
  std::vector<Vec<2>> x0;
  std::vector<double> a0;
  const auto steps = static_cast<int>(std::lround(0.6 / dt));
  for (int k = 0; k <= steps; ++k) {
    const auto c = shapes::ellipsoid_contact<2>(s.body(0), s.body(1), warm);
    REQUIRE((c.touching() || c.status == shapes::ContactStatus::separated));
    if (c.touching() && was) {
      // the step's motion from the start of the step, at the contact there
      const rollkin::PairMotion<double, 2> m{s.x[0] - x0[0], s.x[1] - x0[1],
                                             Rot<2>::Constant(s.angle[0] - a0[0]),
                                             Rot<2>::Constant(s.angle[1] - a0[1])};
      const auto rc = rollkin::make_contact(x0[0], x0[1], c0.x_c, c0.n, c0.K_p, c0.K_q).value();
      const auto ov = shapes::overlap_travel<2>(rc, c0.overlap, m).value();
      const auto tc = rollkin::contact_travel(rc, m).value();
      const Vec<2> t3 = rollkin::rolling_type3(rc, m).value();
      const Mat<2> P = Mat<2>::Identity() - c0.n * c0.n.transpose();
      // measured: each surface point's move in its body's frame, in the start's global axes
      const auto travel = [&](std::size_t i, const Vec<2>& now, const Vec<2>& then) {
        const Mat<2> R0 = shapes::ellipse(x0[i], s.rad[i], 2, a0[i]).R;
        const Mat<2> R1 = s.body(i).R;
        return Vec<2>(R0 * (R1.transpose() * (now - s.x[i]) - R0.transpose() * (then - x0[i])));
      };
      const Vec<2> dp = travel(0, c.x_p, c0.x_p), dq = travel(1, c.x_q, c0.x_q);
      const Vec<2> mean = 0.5 * (dp + dq);
      r.type3 += (mean - t3).norm();
      r.touching += (dp - P * tc.dr_p).norm() + (dq - P * tc.dr_q).norm();
      r.overlap += (dp - ov.dr_p).norm() + (dq - ov.dr_q).norm();
      sum_t3 += mean.norm();
      sum_pq += dp.norm() + dq.norm();
      ++r.steps;
    }
    if (c.touching()) r.max_overlap = std::max(r.max_overlap, c.overlap / 0.25);
    was = c.touching();
    warm = was ? c.n : Vec<2>::Zero();
    c0 = c;
    x0 = s.x;
    a0 = s.angle;
    if (k < steps) s.step();
  }
  r.path = sum_t3;
  r.type3 /= sum_t3;
  r.touching /= sum_pq;
  r.overlap /= sum_pq;
  return r;
}

}  // namespace

TEST_CASE("ellipses in the driver: the contact point's travel over each surface is Type 3 and "
          "the per-surface travels, to O(dt)",
          "[dem][ellipse][travel]") {
  const double dts[3] = {2e-4, 1e-4, 5e-5};
  TravelErrors e[3];
  for (int k = 0; k < 3; ++k) {
    e[k] = rolling_run(dts[k]);
    WARN("rolling ellipses, dt " << dts[k] << ": " << e[k].steps << " steps in contact, rolled "
         << e[k].path << ", peak overlap " << e[k].max_overlap << " b; relative per-step "
         << "disagreement: Type 3 " << e[k].type3 << ", contact_travel " << e[k].touching
         << ", overlap_travel " << e[k].overlap);
    CHECK(e[k].path > 0.02);  // they did roll
  }
  for (int k = 0; k < 2; ++k) {
    const double order = std::log2(e[k].overlap / e[k + 1].overlap);
    CAPTURE(k, order);
    CHECK(order > 0.8);  // first order in dt
    CHECK(order < 1.2);
  }
  // the touching forms: the same O(dt) part plus an O(δ/ρ) part that does not shrink with dt
  CHECK(e[2].touching > 20 * e[2].overlap);
  CHECK(e[2].type3 > 20 * e[2].overlap);
  CHECK(e[2].touching == Catch::Approx(e[1].touching).epsilon(0.05));
  // ... and halves with the overlap (4× the stiffness: half the overlap at the same speeds)
  const TravelErrors stiff = rolling_run(5e-5, 4e3);
  WARN("rolling ellipses, dt 5e-05, 4x stiffer: peak overlap " << stiff.max_overlap
       << " b; Type 3 " << stiff.type3 << ", contact_travel " << stiff.touching
       << ", overlap_travel " << stiff.overlap);
  CHECK(stiff.max_overlap == Catch::Approx(0.5 * e[2].max_overlap).epsilon(0.05));
  CHECK(stiff.touching / e[2].touching == Catch::Approx(0.5).epsilon(0.2));
  CHECK(stiff.type3 / e[2].type3 == Catch::Approx(0.5).epsilon(0.2));
}

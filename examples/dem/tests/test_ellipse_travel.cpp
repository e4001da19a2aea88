// Issue 18 item 5's travel check in a run (docs/shapes-details.md): two spinning ellipses (2D) or
// spheroids (3D) rolling over each other through the driver's step (System::step, the shapes'
// law with friction). The contact
// point's travel over each surface, measured between steps from the contact solver in each
// body's frame, against the predictions from the step's motion at the start of the step:
// rollkin's Type 3 (the mean travel) and contact_travel (touching surfaces, theory §3.6), and
// overlap_travel (the overlap form). The predictions are first order in the step, so the per-step
// disagreement, summed over the run, is O(dt) relative; the touching forms keep an O(δ/ρ) part.
#include "shapes/ellipse_law.hpp"
#include <rollkin/rolling.hpp>
#include "support/catch.hpp"
#include "system.hpp"

#include <Eigen/Geometry>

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

/// Orientation state of the pair, to take a step's rotation from (2D: angles; 3D: quaternions).
template <int Dim>
struct Poses {
  std::vector<double> angle;
  std::vector<Eigen::Quaterniond> orient;
  explicit Poses(const System<Dim>& s) {
    if constexpr (Dim == 2)
      angle = s.angle;
    else
      orient = s.orient;
  }
  /// The rotation of particle i from these poses to the system's now.
  Rot<Dim> rotation_to(const System<Dim>& s, std::size_t i) const {
    if constexpr (Dim == 2) {
      return Rot<2>::Constant(s.angle[i] - angle[i]);
    } else {
      const Eigen::AngleAxisd turn(s.orient[i] * orient[i].conjugate());
      return turn.angle() * turn.axis();
    }
  }
};

/// The two bodies, their motion and spins (opposite senses about the normal's perpendicular:
/// the surfaces move together at the contact, rolling), friction on, undamped.
template <int Dim>
System<Dim> rolling_pair(double dt, double kn) {
  System<Dim> s;
  s.ellipses = true;
  s.aspect = 2;
  s.H = Mat<Dim>::Identity() * 20;
  Vec<Dim> xp = Vec<Dim>::Constant(10.0), xq = Vec<Dim>::Constant(10.0);
  xp(0) = 9.5;
  xq(0) = 10.45;
  xq(1) = 10.05;
  s.add(xp, 0.5, 1.0);
  s.add(xq, 0.6, 1.0);
  s.v[0](0) = 0.25;
  s.v[1](0) = -0.25;
  if constexpr (Dim == 2) {
    s.angle = {0.3, 1.2};
    s.w[0](0) = 5.0;
    s.w[1](0) = -4.0;
  } else {
    s.orient[0] = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec<3>(0.6, 0, 0.8)));
    s.orient[1] = Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Vec<3>(0, 0.8, 0.6)));
    const Vec<3> wp(0.5, 0.3, 5.0), wq(-0.4, 0.6, -4.0);
    for (std::size_t i = 0; i < 2; ++i) {
      const Mat<3> R = s.rigid_body(i).rotation();
      s.Lmom[i] = R * s.inertia[i].cwiseProduct(R.transpose() * (i == 0 ? wp : wq));
      s.w[i] = s.rigid_body(i).omega();
    }
  }
  s.law = ContactLaw{};
  s.law.kn = kn;
  s.law.kt = kn;
  s.law.gamma_n = 0;
  s.law.gamma_t = 0;
  s.dt = dt;
  return s;
}

template <int Dim>
TravelErrors rolling_run(double dt, double kn = 1e3) {
  System<Dim> s = rolling_pair<Dim>(dt, kn);
  s.prepare();
  TravelErrors r;
  double sum_t3 = 0, sum_pq = 0;
  Vec<Dim> warm = Vec<Dim>::Zero();
  bool was = false;
  shapes::EllipsoidContact<Dim> c0;
  std::vector<Vec<Dim>> x0;
  std::vector<Mat<Dim>> R0(2);
  Poses<Dim> pose0(s);
  const auto steps = static_cast<int>(std::lround(0.6 / dt));
  for (int k = 0; k <= steps; ++k) {
    const auto c = shapes::ellipsoid_contact<Dim>(s.body(0), s.body(1), warm);
    REQUIRE((c.touching() || c.status == shapes::ContactStatus::separated));
    if (c.touching() && was) {
      // the step's motion from the start of the step, at the contact there
      const rollkin::PairMotion<double, Dim> m{s.x[0] - x0[0], s.x[1] - x0[1],
                                               pose0.rotation_to(s, 0), pose0.rotation_to(s, 1)};
      const auto rc = rollkin::make_contact(x0[0], x0[1], c0.x_c, c0.n, c0.K_p, c0.K_q).value();
      const auto ov = rollkin::overlap_travel(rc, m, c0.overlap).value();
      const auto tc = rollkin::contact_travel(rc, m).value();
      const Vec<Dim> t3 = rollkin::rolling_type3(rc, m).value();
      const Mat<Dim> P = Mat<Dim>::Identity() - c0.n * c0.n.transpose();
      // measured: each surface point's move in its body's frame, in the start's global axes
      const auto travel = [&](std::size_t i, const Vec<Dim>& now, const Vec<Dim>& then) {
        const Mat<Dim> R1 = s.body(i).R;
        return Vec<Dim>(R0[i] * (R1.transpose() * (now - s.x[i]) - R0[i].transpose() * (then - x0[i])));
      };
      const Vec<Dim> dp = travel(0, c.x_p, c0.x_p), dq = travel(1, c.x_q, c0.x_q);
      const Vec<Dim> mean = 0.5 * (dp + dq);
      r.type3 += (mean - t3).norm();
      r.touching += (dp - P * tc.dr_p).norm() + (dq - P * tc.dr_q).norm();
      r.overlap += (dp - ov.dr_p).norm() + (dq - ov.dr_q).norm();
      sum_t3 += mean.norm();
      sum_pq += dp.norm() + dq.norm();
      ++r.steps;
    }
    if (c.touching()) r.max_overlap = std::max(r.max_overlap, c.overlap / 0.25);
    was = c.touching();
    warm = was ? c.n : Vec<Dim>::Zero();
    c0 = c;
    x0 = s.x;
    for (std::size_t i = 0; i < 2; ++i) R0[i] = s.body(i).R;
    pose0 = Poses<Dim>(s);
    if (k < steps) s.step();
  }
  r.path = sum_t3;
  r.type3 /= sum_t3;
  r.touching /= sum_pq;
  r.overlap /= sum_pq;
  return r;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("ellipses and ellipsoids in the driver: the contact point's travel over "
                       "each surface is Type 3 and the per-surface travels, to O(dt)",
                       "[dem][ellipse][ellipsoid][travel]", ((int Dim), Dim), 2, 3) {
  const double dts[3] = {2e-4, 1e-4, 5e-5};
  TravelErrors e[3];
  for (int k = 0; k < 3; ++k) {
    e[k] = rolling_run<Dim>(dts[k]);
    WARN(Dim << "D rolling pair, dt " << dts[k] << ": " << e[k].steps << " steps in contact, rolled "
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
  CHECK(e[2].touching > 5 * e[2].overlap);
  CHECK(e[2].type3 > 5 * e[2].overlap);
  CHECK(e[2].touching == Catch::Approx(e[1].touching).epsilon(0.05));
  // ... and halves with the overlap (4× the stiffness: half the overlap at the same speeds)
  const TravelErrors stiff = rolling_run<Dim>(5e-5, 4e3);
  WARN(Dim << "D rolling pair, dt 5e-05, 4x stiffer: peak overlap " << stiff.max_overlap
       << " b; Type 3 " << stiff.type3 << ", contact_travel " << stiff.touching
       << ", overlap_travel " << stiff.overlap);
  CHECK(stiff.max_overlap == Catch::Approx(0.5 * e[2].max_overlap).epsilon(0.05));
  CHECK(stiff.touching / e[2].touching == Catch::Approx(0.5).epsilon(0.2));
  CHECK(stiff.type3 / e[2].type3 == Catch::Approx(0.5).epsilon(0.2));
}

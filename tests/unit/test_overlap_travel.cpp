// theory.md §3.6.1, the travel of the two surface points of overlapping bodies
// (rollkin::overlap_travel): the two equations that define it, the closed form for spheres
// (disks), δ = 0 against contact_travel, p ↔ q relabelling and the statuses. Its objectivity and
// reference-point independence are rows of support/measures.hpp; its agreement with finite
// motions of overlapping ellipses and ellipsoids is examples/dem/tests/test_overlap_travel.cpp.
#include "support/instantiations.hpp"
#include "support/random_geometry.hpp"

#include <limits>

namespace {
namespace overlap_travel_test {

/// The defining equations of theory §3.6.1 hold for (a, b) = overlap_travel(c, m, δ), and a, b
/// are tangent: residuals against the sizes of the terms.
template <class S, int D>
void check_equations(const rk::Contact<S, D>& c, const rk::PairMotion<S, D>& m, double delta) {
  const auto t = rk::overlap_travel(c, m, S(delta));
  REQUIRE(t.ok());
  const V<S, D>& a = t.value().dr_p;
  const V<S, D>& b = t.value().dr_q;
  const Mt<S, D> I = Mt<S, D>::Identity();
  const S h = S(delta / 2);
  const V<S, D> slide = c.projector() * rk::deformation(c, m);
  const V<S, D> w = rk::rolling_type1_cross_n(c, m);  // dθ^rel × n (eq. 5)
  const double size = static_cast<double>(a.norm() + b.norm() + slide.norm() + w.norm());
  const double tl = tol<S>();
  H4_CHECK_NEAR(V<S, D>((I + h * c.K_p()) * a - (I + h * c.K_q()) * b), slide, tl, tl * size);
  H4_CHECK_NEAR(V<S, D>(c.K_p() * a + c.K_q() * b), V<S, D>(-w), tl, tl * size);
  CHECK(std::abs(static_cast<double>(a.dot(c.n()))) <= tl * size);
  CHECK(std::abs(static_cast<double>(b.dot(c.n()))) <= tl * size);
  CHECK(size > 1e-3);  // not vacuous
}

}  // namespace overlap_travel_test
}  // namespace

TEMPLATE_TEST_CASE_SIG("overlap travel: the two equations of theory 3.6.1 on random ellipsoid and "
                       "sphere contacts", "[overlap][travel]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  Rng g(20261224);
  for (Shape shape : {Shape::spheres, Shape::ellipsoids}) {
    for (int trial = 0; trial < 6; ++trial) {
      CAPTURE(static_cast<int>(shape), trial);
      const auto c = random_contact<S, D>(g, shape, 0.2);
      const auto m = random_motion<S, D>(g, 1e-2);
      for (double delta : {0.0, 0.01, 0.08, -0.03}) {
        CAPTURE(delta);
        overlap_travel_test::check_equations<S, D>(c, m, delta);
      }
    }
  }
}

TEMPLATE_TEST_CASE_SIG("overlap travel: spheres in closed form, delta = 0 is contact_travel, p and q "
                       "relabelled", "[overlap][travel][spheres][relabel]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  Rng g(20261225);
  const double tl = tol<S>();
  SECTION("spheres: dr_p = rho_p (slide + (rho_q - delta/2) w) / l, dr_q = rho_q ((rho_p - delta/2) w - slide) / l") {
    for (int trial = 0; trial < 8; ++trial) {
      CAPTURE(trial);
      const double rp = 0.5 + 0.75 * (g.uniform() + 1), rq = 0.5 + 0.75 * (g.uniform() + 1);
      const double delta = 0.05 * std::min(rp, rq) * (g.uniform() + 1);
      const Vd<D> n = random_unit<D>(g), xc = g.vector<Vd<D>>();
      const auto c = rk::make_contact(Vd<D>(xc - (rp - delta / 2) * n).template cast<S>(),
                                      Vd<D>(xc + (rq - delta / 2) * n).template cast<S>(),
                                      xc.template cast<S>(), n.template cast<S>(),
                                      rk::sphere_curvature(S(rp), n.template cast<S>()),
                                      rk::sphere_curvature(S(rq), n.template cast<S>()))
                         .value();
      const auto m = random_motion<S, D>(g, 1e-2);
      const V<S, D> slide = c.projector() * rk::deformation(c, m);
      const V<S, D> w = rk::rolling_type1_cross_n(c, m);
      const double ell = rp + rq - delta;
      const V<S, D> want_p = S(rp / ell) * (slide + S(rq - delta / 2) * w);
      const V<S, D> want_q = S(rq / ell) * (S(rp - delta / 2) * w - slide);
      const auto t = rk::overlap_travel(c, m, S(delta));
      REQUIRE(t.ok());
      const double size = static_cast<double>(slide.norm() + w.norm());
      H4_CHECK_NEAR(t.value().dr_p, want_p, tl, tl * size);
      H4_CHECK_NEAR(t.value().dr_q, want_q, tl, tl * size);
      // the overlap matters: the touching form differs by O(δ/ρ)
      const auto touching = rk::contact_travel(c, m).value();
      CHECK(static_cast<double>((c.projector() * touching.dr_p - want_p).norm()) > 1e-3 * delta * size);
    }
  }
  SECTION("delta = 0: the tangential parts of contact_travel") {
    for (Shape shape : {Shape::spheres, Shape::ellipsoids}) {
      for (int trial = 0; trial < 6; ++trial) {
        CAPTURE(static_cast<int>(shape), trial);
        const auto c = random_contact<S, D>(g, shape, 0.2);
        const auto m = random_motion<S, D>(g, 1e-2);
        const auto t = rk::overlap_travel(c, m, S(0));
        const auto touching = rk::contact_travel(c, m);
        REQUIRE(t.ok());
        REQUIRE(touching.ok());
        const double size = static_cast<double>(touching.value().dr_p.norm() + touching.value().dr_q.norm());
        H4_CHECK_NEAR(t.value().dr_p, V<S, D>(c.projector() * touching.value().dr_p), tl, tl * size);
        H4_CHECK_NEAR(t.value().dr_q, V<S, D>(c.projector() * touching.value().dr_q), tl, tl * size);
      }
    }
  }
  SECTION("p <-> q (theory 7): the two travels swap") {
    for (int trial = 0; trial < 6; ++trial) {
      CAPTURE(trial);
      const auto c = random_contact<S, D>(g, Shape::ellipsoids, 0.2);
      const auto m = random_motion<S, D>(g, 1e-2);
      const rk::PairMotion<S, D> ms{m.du_q, m.du_p, m.dth_q, m.dth_p};
      const auto t = rk::overlap_travel(c, m, S(0.04)).value();
      const auto ts = rk::overlap_travel(rk::swapped(c), ms, S(0.04)).value();
      const double size = static_cast<double>(t.dr_p.norm() + t.dr_q.norm());
      H4_CHECK_NEAR(ts.dr_p, t.dr_q, tl, tl * size);
      H4_CHECK_NEAR(ts.dr_q, t.dr_p, tl, tl * size);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("overlap travel: statuses", "[overlap][travel][status]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const V<S, D> z = V<S, D>::Zero(), n = V<S, D>::Unit(D - 1);
  const rk::PairMotion<S, D> m{z, V<S, D>::Unit(0), Rt<S, D>::Zero(), Rt<S, D>::Constant(S(0.01))};
  // two unit spheres whose centres are 2 − δ apart; the contact point mid-way
  const auto spheres = [&](S delta) {
    return rk::make_contact(z, V<S, D>((S(2) - delta) * n), V<S, D>((S(1) - delta / 2) * n), n,
                            rk::sphere_curvature(S(1), n), rk::sphere_curvature(S(1), n))
        .value();
  };
  const auto ok = rk::overlap_travel(spheres(S(0.1)), m, S(0.1));
  CHECK(ok.status() == rk::Status::ok);
  CHECK(ok.value().dr_p.norm() > S(1e-3));
  // ½δ at the centre of curvature (δ = 2ρ) or beyond: no offset surface, zero travels
  for (const S delta : {S(2), S(2.5)}) {
    const auto t = rk::overlap_travel(spheres(S(0.1)), m, delta);
    CHECK(t.status() == rk::Status::overlap_too_large);
    CHECK(t.value_or_fallback().dr_p == z);
    CHECK(t.value_or_fallback().dr_q == z);
  }
  // a sphere q (ρq = 0.5) inside a concave cup p (ρp = 1, K^p = +P/ρp, n from the wall inward):
  // the offsets reach q's centre at δ = 2ρq = 1 and, for a gap, the cup's centre at δ = −2ρp
  const auto cup = rk::make_contact(z, V<S, D>(S(0.5) * n), n, V<S, D>(-n),
                                    Mt<S, D>(-rk::sphere_curvature(S(1), n)),
                                    rk::sphere_curvature(S(0.5), n))
                       .value();
  CHECK(rk::overlap_travel(cup, m, S(0.5)).status() == rk::Status::ok);
  CHECK(rk::overlap_travel(cup, m, S(-1.5)).status() == rk::Status::ok);
  CHECK(rk::overlap_travel(cup, m, S(1.2)).status() == rk::Status::overlap_too_large);
  CHECK(rk::overlap_travel(cup, m, S(-2.5)).status() == rk::Status::overlap_too_large);
  // NaN / Inf overlap, NaN motion
  for (const S bad : {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity()}) {
    const auto t = rk::overlap_travel(spheres(S(0.1)), m, bad);
    CHECK(t.status() == rk::Status::non_finite_input);
    CHECK(t.value_or_fallback().dr_p == z);
    rk::PairMotion<S, D> mb = m;
    mb.du_q(0) = bad;
    CHECK(rk::overlap_travel(spheres(S(0.1)), mb, S(0.1)).status() == rk::Status::non_finite_input);
  }
  // flat on flat: the offset curvature sum is singular too (pseudo-inverse fallback, as contact_travel)
  const auto flats = rk::make_contact(z, V<S, D>(S(2) * n), n, n, rk::plane_curvature<S, D>(),
                                      rk::plane_curvature<S, D>())
                         .value();
  const auto t = rk::overlap_travel(flats, m, S(0.01));
  CHECK(t.status() == rk::Status::singular_curvature_sum);
  CHECK(t.value_or_fallback().dr_p.allFinite());
}

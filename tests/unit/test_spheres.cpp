// Unit file of spheres.hpp: the spheres/disks path (SphereContact and its measures, the closed
// forms of theory §3.6 for K = −P/ρ) equals the general path on the same contact built with
// sphere_curvature, to rounding, over seeded random contacts (float and double, 2D and 3D); its
// geometry equals the mid-overlap rule computed independently here; bad input gives the
// documented status (theory §9).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>
#include <limits>

#include "support/catch.hpp"
#include "support/random_geometry.hpp"

namespace {


/// Two random spheres (disks): radii in [0.5, 2], centre p random in [−1, 1)^D, q along a random
/// unit n at ℓ = (ρp + ρq)(1 − s), s in [−0.05, 0.1) (overlapping, some separated).
template <int D>
struct RandomSpheres {
  Vd<D> xp, xq, n;
  double rp, rq, ell;
};
template <int D>
RandomSpheres<D> random_spheres(Rng& g) {
  RandomSpheres<D> s;
  s.rp = 1.25 + 0.75 * g.uniform();
  s.rq = 1.25 + 0.75 * g.uniform();
  s.n = random_unit<D>(g);
  s.ell = (s.rp + s.rq) * (1.0 - (0.025 + 0.075 * g.uniform()));
  s.xp = g.vector<Vd<D>>();
  s.xq = s.xp + s.ell * s.n;
  return s;
}

template <class S, int D>
rk::SphereContact<S, D> sphere_contact(const RandomSpheres<D>& s) {
  const auto c = rk::make_sphere_contact(s.xp.template cast<S>().eval(), s.xq.template cast<S>().eval(),
                                         S(s.rp), S(s.rq));
  REQUIRE(c.status() == rk::Status::ok);
  return c.value();
}

/// The tolerance of a comparison of two paths in S: the default (1000 ε) relative to the scale
/// of the inputs (O(1) here, and at most ~5).
template <class S>
void check_same(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  H4_CHECK_NEAR(a, b, tol<S>(), 5.0 * tol<S>());
}
template <class S, class A, class B>
void check_same_measure(const A& a, const B& b) {
  check_same<S>(rk::check::flatten(a), rk::check::flatten(b));
}

constexpr int kContacts = 200;

}  // namespace

TEMPLATE_TEST_CASE_SIG("spheres: the geometry is the mid-overlap rule", "[spheres]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x5A11);
  for (int k = 0; k < kContacts; ++k) {
    const RandomSpheres<D> s = random_spheres<D>(g);
    const rk::SphereContact<S, D> c = sphere_contact<S, D>(s);
    // Independent double reference: n out of p, x^c mid-way in the overlap δ = ρp + ρq − ℓ.
    const double delta = s.rp + s.rq - s.ell;
    const Vd<D> xc = s.xp + (s.rp - 0.5 * delta) * s.n;
    check_same_measure<S>(c.n(), s.n);
    check_same_measure<S>(c.x_c(), xc);
    check_same_measure<S>(c.r_p(), Vd<D>(xc - s.xp));
    check_same_measure<S>(c.r_q(), Vd<D>(xc - s.xq));
    check_same_measure<S>(c.ell(), s.ell);
    check_same_measure<S>(c.overlap(), delta);
    check_same_measure<S>(c.effective_radius(), s.rp * s.rq / (s.rp + s.rq));
    check_same_measure<S>(c.sliding_coupling(), 0.5 * (s.rp - s.rq) / (s.rp + s.rq));
    // The general contact of c: curvatures −P/ρ (theory §3.6), so (K^p+K^q)⁺ = −R* P.
    const rk::Contact<S, D> gc = c.contact();
    const Md<D> P = Md<D>::Identity() - s.n * s.n.transpose();
    check_same_measure<S>(gc.K_p(), Md<D>(-P / s.rp));
    check_same_measure<S>(gc.curvature_sum_inverse(), Md<D>(-(s.rp * s.rq / (s.rp + s.rq)) * P));
  }
}

TEMPLATE_TEST_CASE_SIG("spheres: every measure equals the general path to rounding", "[spheres]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x5A12);
  for (int k = 0; k < kContacts; ++k) {
    const RandomSpheres<D> s = random_spheres<D>(g);
    const rk::SphereContact<S, D> c = sphere_contact<S, D>(s);
    const rk::Contact<S, D> gc = c.contact();
    const rk::PairMotion<S, D> m = random_motion<S, D>(g);
    CAPTURE(k);
    check_same_measure<S>(rk::contact_velocity_p(c, m), rk::contact_velocity_p(gc, m));
    check_same_measure<S>(rk::contact_velocity_q(c, m), rk::contact_velocity_q(gc, m));
    check_same_measure<S>(rk::deformation(c, m), rk::deformation(gc, m));
    check_same_measure<S>(rk::relative_rotation(c, m), rk::relative_rotation(gc, m));
    const auto core = rk::objective_core(c, m), gcore = rk::objective_core(gc, m);
    check_same_measure<S>(core.du_def, gcore.du_def);
    check_same_measure<S>(core.dth_rel, gcore.dth_rel);
    check_same_measure<S>(rk::normal_deformation(c, m), rk::normal_deformation(gc, m));
    check_same_measure<S>(rk::tangential_deformation(c, m), rk::tangential_deformation(gc, m));
    check_same_measure<S>(rk::rolling_type1(c, m), rk::rolling_type1(gc, m));
    check_same_measure<S>(rk::rolling_type1_cross_n(c, m), rk::rolling_type1_cross_n(gc, m));
    if constexpr (D == 3) {
      check_same_measure<S>(rk::twist(c, m), rk::twist(gc, m));
      check_same_measure<S>(rk::twist_vector(c, m), rk::twist_vector(gc, m));
    }
    const auto t3 = rk::rolling_type3(c, m), gt3 = rk::rolling_type3(gc, m);
    CHECK(t3.status() == gt3.status());
    check_same_measure<S>(t3, gt3);
    const auto tr = rk::contact_travel(c, m), gtr = rk::contact_travel(gc, m);
    CHECK(tr.status() == gtr.status());
    check_same_measure<S>(tr.value_or_fallback().dr_p, gtr.value_or_fallback().dr_p);
    check_same_measure<S>(tr.value_or_fallback().dr_q, gtr.value_or_fallback().dr_q);
    const auto t2 = rk::rolling_type2_vector(c, m), gt2 = rk::rolling_type2_vector(gc, m);
    CHECK(t2.status() == gt2.status());
    check_same_measure<S>(t2, gt2);
    for (const auto which : {rk::RigidCoordinates::contact_mean, rk::RigidCoordinates::branch}) {
      const auto r = rk::rigid_coordinates(c, m, which), gr = rk::rigid_coordinates(gc, m, which);
      check_same_measure<S>(r.dw_c, gr.dw_c);
      check_same_measure<S>(r.dOmega, gr.dOmega);
    }
    check_same_measure<S>(rk::tangent_basis(c).matrix, rk::tangent_basis(gc.n()).matrix);
  }
}

TEMPLATE_TEST_CASE_SIG("spheres: decompose equals the general decompose to rounding", "[spheres]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  using RC = rk::RollingCoordinates;
  using GC = rk::RigidCoordinates;
  Rng g(0x5A13);
  for (int k = 0; k < kContacts; ++k) {
    const RandomSpheres<D> s = random_spheres<D>(g);
    const rk::SphereContact<S, D> c = sphere_contact<S, D>(s);
    const rk::Contact<S, D> gc = c.contact();
    const rk::PairMotion<S, D> m = random_motion<S, D>(g);
    CAPTURE(k);
    for (const RC ro : {RC::type3, RC::type1}) {
      for (const GC ri : {GC::contact_mean, GC::branch}) {
        const rk::DecompositionOptions o{ro, ri};
        const auto d = rk::decompose(c, m, o), gd = rk::decompose(gc, m, o);
        REQUIRE(d.status() == rk::Status::ok);
        CHECK(gd.status() == rk::Status::ok);
        check_same_measure<S>(d.value().y, gd.value().y);
        check_same_measure<S>(d.value().basis.matrix, gd.value().basis.matrix);
        CHECK(d.value().options.rolling == ro);
        CHECK(d.value().options.rigid == ri);
        // On a basis of the caller's (rotated in the tangent plane in 3D).
        rk::TangentBasis<S, D> b = rk::tangent_basis(gc.n());
        if constexpr (D == 3) {
          const double a = 3.0 * g.uniform();
          const rk::Vec<S, 3> t1 = S(std::cos(a)) * b.t1() + S(std::sin(a)) * b.t2();
          b = rk::make_tangent_basis(gc.n(), rk::Vec<S, 3>(t1.normalized())).value();
        }
        const auto db = rk::decompose(c, m, b, o), gdb = rk::decompose(gc, m, b, o);
        CHECK(db.status() == gdb.status());
        check_same_measure<S>(db.value().y, gdb.value().y);
        // And the general reconstruct inverts the spheres coordinates.
        const auto back = rk::reconstruct(gc, db.value());
        REQUIRE(back.status() == rk::Status::ok);
        check_same_measure<S>(back.value().vector(), m.vector());
      }
    }
  }
}

TEMPLATE_TEST_CASE_SIG("spheres: a contact point of the caller, make_sphere_contact_at", "[spheres]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x5A14);
  for (int k = 0; k < 50; ++k) {
    const RandomSpheres<D> s = random_spheres<D>(g);
    const Vd<D> xc = s.xp + (s.rp + 0.1 * g.uniform()) * s.n + 0.05 * g.vector<Vd<D>>();
    const auto c = rk::make_sphere_contact_at(s.xp.template cast<S>().eval(), s.xq.template cast<S>().eval(),
                                              S(s.rp), S(s.rq), xc.template cast<S>().eval());
    REQUIRE(c.status() == rk::Status::ok);
    const rk::Contact<S, D> gc = rk::make_contact(s.xp.template cast<S>().eval(), s.xq.template cast<S>().eval(),
                                                  xc.template cast<S>().eval(), c.value().n(),
                                                  rk::sphere_curvature(S(s.rp), c.value().n()),
                                                  rk::sphere_curvature(S(s.rq), c.value().n()))
                                     .value();
    check_same_measure<S>(c.value().x_c(), xc);
    const rk::PairMotion<S, D> m = random_motion<S, D>(g);
    check_same_measure<S>(rk::rolling_type3(c.value(), m), rk::rolling_type3(gc, m));
    check_same_measure<S>(rk::rolling_type2_vector(c.value(), m), rk::rolling_type2_vector(gc, m));
    check_same_measure<S>(rk::decompose(c.value(), m).value().y, rk::decompose(gc, m).value().y);
    const auto ub = rk::SphereContact<S, D>::unchecked_at(s.xp.template cast<S>().eval(),
                                                          s.xq.template cast<S>().eval(), S(s.rp), S(s.rq),
                                                          xc.template cast<S>().eval());
    CHECK(ub.x_c() == c.value().x_c());
  }
}

TEMPLATE_TEST_CASE_SIG("spheres: from Eigen::Map of raw arrays, unchecked equals checked", "[spheres]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x5A15);
  const RandomSpheres<D> s = random_spheres<D>(g);
  S x[std::size_t(2 * D)];
  for (int i = 0; i < D; ++i) {
    x[i] = S(s.xp(i));
    x[D + i] = S(s.xq(i));
  }
  const Eigen::Map<const rk::Vec<S, D>> xp(x), xq(x + D);
  const auto checked = rk::make_sphere_contact(xp, xq, S(s.rp), S(s.rq));
  REQUIRE(checked.ok());
  const auto un = rk::SphereContact<S, D>::unchecked(xp, xq, S(s.rp), S(s.rq));
  CHECK(un.n() == checked.value().n());
  CHECK(un.r_p() == checked.value().r_p());
  CHECK(un.r_q() == checked.value().r_q());
  CHECK(un.effective_radius() == checked.value().effective_radius());
}

TEMPLATE_TEST_CASE_SIG("spheres: bad input gives the documented status", "[spheres][bad_input]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  using St = rk::Status;
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  const S big = std::numeric_limits<S>::max() / S(4);
  const V<S, D> o = V<S, D>::Zero();
  V<S, D> e = V<S, D>::Zero();
  e(0) = S(1.9);
  const auto status = [](const auto& c) {
    // A failed factory gives a finite placeholder, never NaN.
    const auto& v = c.value_or_fallback();
    CHECK(std::isfinite(static_cast<double>(v.n().norm() + v.x_c().norm() + v.effective_radius())));
    return c.status();
  };
  CHECK(status(rk::make_sphere_contact(o, e, S(1), S(1))) == St::ok);
  // Zero or negative radius, coincident centres.
  CHECK(status(rk::make_sphere_contact(o, e, S(0), S(1))) == St::invalid_size);
  CHECK(status(rk::make_sphere_contact(o, e, S(1), S(-1))) == St::invalid_size);
  CHECK(status(rk::make_sphere_contact(o, o, S(1), S(1))) == St::coincident_reference_points);
  V<S, D> tiny = V<S, D>::Zero();
  tiny(D - 1) = S(10) * std::numeric_limits<S>::epsilon();
  CHECK(status(rk::make_sphere_contact(o, tiny, S(1), S(1))) == St::coincident_reference_points);
  // NaN or Inf anywhere.
  V<S, D> bad = e;
  bad(D - 1) = nan;
  CHECK(status(rk::make_sphere_contact(bad, e, S(1), S(1))) == St::non_finite_input);
  CHECK(status(rk::make_sphere_contact(o, bad, S(1), S(1))) == St::non_finite_input);
  CHECK(status(rk::make_sphere_contact(o, e, nan, S(1))) == St::non_finite_input);
  CHECK(status(rk::make_sphere_contact(o, e, S(1), inf)) == St::non_finite_input);
  CHECK(status(rk::make_sphere_contact_at(o, e, S(1), S(1), bad)) == St::non_finite_input);
  // Finite input whose geometry overflows: ℓ² overflows (far-apart huge coordinates).
  V<S, D> far = V<S, D>::Zero();
  far(0) = big;
  CHECK(status(rk::make_sphere_contact(V<S, D>(-far), far, S(1), S(1))) == St::non_finite_result);

  // The measures on a valid contact with a non-finite motion: non_finite_input, value 0.
  const rk::SphereContact<S, D> c = rk::make_sphere_contact(o, e, S(1), S(2)).value();
  rk::PairMotion<S, D> m;
  m.du_q(0) = nan;
  const auto t3 = rk::rolling_type3(c, m);
  CHECK(t3.status() == St::non_finite_input);
  CHECK(t3.value_or_fallback().isZero());
  const auto d = rk::decompose(c, m);
  CHECK(d.status() == St::non_finite_input);
  CHECK(d.value_or_fallback().y.isZero());
  CHECK(rk::rolling_type2_vector(c, m).status() == St::non_finite_input);
  CHECK(rk::contact_travel(c, m).status() == St::non_finite_input);
  // Finite motion whose result overflows: non_finite_result, value 0.
  const S mx = std::numeric_limits<S>::max();
  rk::PairMotion<S, D> huge;  // du^q − du^p overflows
  huge.du_p(1) = -mx;
  huge.du_q(1) = mx;
  const auto dh = rk::decompose(c, huge);
  CHECK(dh.status() == rk::decompose(c.contact(), huge).status());
  CHECK(dh.status() == St::non_finite_result);
  CHECK(dh.value_or_fallback().y.isZero());
  CHECK(rk::contact_travel(c, huge).status() == St::non_finite_result);
}

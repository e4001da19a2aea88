// Property file, the worked examples: the closed-form cases of theory §11.1–§11.8, the sphere
// formulas of theory §3.6 and the 2D formulas of theory §8, against the library. Expected
// numbers are those of docs/theory.md; the random checks compare with independent reference
// formulas written in this file and in support/random_geometry.hpp (double).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>

#include "support/catch.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/random_geometry.hpp"

namespace {
/// Relative tolerance for the closed forms and the absolute one (× the scale of the case).
template <class S>
double ctol() {
  return tol<S>();
}

/// Two spheres (disks) p at x_p with radius a, q with radius b, touching on the line x_p + s n.
template <class S, int D>
rk::Contact<S, D> sphere_pair(const V<S, D>& xp, double a, double b, const V<S, D>& n) {
  const V<S, D> xc = xp + S(a) * n;
  const V<S, D> xq = xc + S(b) * n;
  return rk::make_contact(xp, xq, xc, n, rk::sphere_curvature(S(a), n), rk::sphere_curvature(S(b), n))
      .value();
}

template <class S, int D>
double component(const V<S, D>& v, const V<S, D>& t) {
  return static_cast<double>(v.dot(t));
}
}  // namespace

// ------------------------------------------------------------------------------------------
// theory §11.1 meshing gears (2D; in 3D the same planar motion of two spheres)
TEMPLATE_TEST_CASE_SIG("closed forms: 11.1 meshing gears", "[closed_forms][11.1]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const double a = 1, b = 2, w = 0.01;
  const V<S, D> n = vxy<S, D>(1, 0), t = vxy<S, D>(0, 1);
  const auto c = sphere_pair<S, D>(V<S, D>::Zero(), a, b, n);
  REQUIRE(c.x_q().isApprox(vxy<S, D>(3, 0)));
  REQUIRE(c.x_c().isApprox(vxy<S, D>(1, 0)));
  rk::PairMotion<S, D> m;
  m.dth_p = rz<S, D>(w);
  m.dth_q = rz<S, D>(-(a / b) * w);
  const double tl = ctol<S>(), ab = tl * w;

  H4_CHECK_NEAR(rk::deformation(c, m), V<S, D>::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rk::relative_rotation(c, m), rz<S, D>(-0.015), tl, ab);
  const auto u3 = rk::rolling_type3(c, m);
  CHECK(u3.ok());
  H4_CHECK_NEAR(u3.value(), vxy<S, D>(0, -a * w), tl, ab);  // Type 3 = −aω along t
  const auto tr = rk::contact_travel(c, m);
  REQUIRE(tr.ok());
  CHECK(component(tr.value().dr_p, t) == Catch::Approx(-0.01).epsilon(tl).margin(ab));
  CHECK(component(tr.value().dr_q, t) == Catch::Approx(-0.01).epsilon(tl).margin(ab));
  H4_CHECK_NEAR(tr.value().dr_p, vxy<S, D>(0, -0.01), tl, ab);
  H4_CHECK_NEAR(tr.value().dr_q, vxy<S, D>(0, -0.01), tl, ab);
  const auto t2 = rk::rolling_type2(c, m, t);
  REQUIRE(t2.ok());
  CHECK(static_cast<double>(t2.value()) == Catch::Approx(a * w).epsilon(tl).margin(ab));  // +aω
  CHECK(static_cast<double>(rk::tangential_average(c, m, t)) ==
        Catch::Approx(0.01).epsilon(tl).margin(ab));
  H4_CHECK_NEAR(rk::iwashita_oda_rolling(c, m), vxy<S, D>(0, 0.01), tl, ab);
  const auto rc = rk::rigid_coordinates(c, m, rk::RigidCoordinates::contact_mean);
  H4_CHECK_NEAR(rc.dw_c, vxy<S, D>(0, 0.01), tl, ab);
  H4_CHECK_NEAR(rc.dOmega, rz<S, D>(0.5 * w * (1 - a / b)), tl, ab);  // 0.0025
  const auto rb = rk::rigid_coordinates(c, m, rk::RigidCoordinates::branch);
  H4_CHECK_NEAR(rb.dw_c, V<S, D>::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rb.dOmega, Rt<S, D>::Zero().eval(), tl, ab);
  // The 2D tangent of the library is perp(n) = e2 here; Type 2 vector along it.
  const auto t2v = rk::rolling_type2_vector(c, m);
  REQUIRE(t2v.ok());
  H4_CHECK_NEAR(t2v.value(), vxy<S, D>(0, a * w), tl, ab);
}

// ------------------------------------------------------------------------------------------
// theory §11.2 sphere on a fixed sphere, exactly as printed (3D, n = e3)
TEMPLATE_TEST_CASE("closed forms: 11.2 sphere on a fixed sphere, n = e3",
                   "[closed_forms][11.2]", ROLLKIN_TEST_SCALARS) {
  using S = TestType;
  using V3 = V<S, 3>;
  const double a = 1, b = 0.5, dx = 1e-3;
  const auto c = sphere_pair<S, 3>(V3::Zero(), a, b, V3::UnitZ());
  REQUIRE(c.x_q().isApprox(V3(0, 0, S(1.5))));
  rk::PairMotion<S, 3> m;
  m.du_q = S(dx) * V3::UnitX();
  m.dth_q = S(dx / b) * V3::UnitY();
  const double tl = ctol<S>(), ab = tl * dx;
  const double u = a * dx / (a + b);  // 6.6667e-4
  REQUIRE(u == Catch::Approx(6.6667e-4).epsilon(1e-4));
  const V3 e1 = V3::UnitX(), e2 = V3::UnitY();

  H4_CHECK_NEAR(rk::deformation(c, m), V3::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type1(c, m), (S(2e-3) * e2).eval(), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type1_cross_n(c, m), (S(2e-3) * e1).eval(), tl, ab);
  CHECK(static_cast<double>(rk::twist(c, m)) == Catch::Approx(0).margin(ab));
  H4_CHECK_NEAR(rk::twist_vector(c, m), V3::Zero().eval(), tl, ab);
  const auto u3 = rk::rolling_type3(c, m);
  REQUIRE(u3.ok());
  H4_CHECK_NEAR(u3.value(), (S(u) * e1).eval(), tl, ab);
  const auto tr = rk::contact_travel(c, m).value();
  H4_CHECK_NEAR(tr.dr_p, (S(u) * e1).eval(), tl, ab);  // = δr^p = δr^q = dx^c
  H4_CHECK_NEAR(tr.dr_q, (S(u) * e1).eval(), tl, ab);
  CHECK(static_cast<double>(rk::rolling_type2(c, m, e1).value()) ==
        Catch::Approx(-u).epsilon(tl).margin(ab));
  CHECK(static_cast<double>(rk::rolling_type2(c, m, e2).value()) == Catch::Approx(0).margin(ab));
  H4_CHECK_NEAR(rk::rolling_type2_vector(c, m).value(), (S(-u) * e1).eval(), tl, ab);
  const auto rc = rk::rigid_coordinates(c, m);
  H4_CHECK_NEAR(rc.dw_c, V3::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rc.dOmega, (S(1e-3) * e2).eval(), tl, ab);
  const auto rb = rk::rigid_coordinates(c, m, rk::RigidCoordinates::branch);
  H4_CHECK_NEAR(rb.dw_c, (S(u) * e1).eval(), tl, ab);
  H4_CHECK_NEAR(rb.dOmega, (S(u) * e2).eval(), tl, ab);
  // The Type 2 "normal" measure is undefined for spheres with centre reference points
  // (theory §3.7).
  CHECK(rk::rolling_type2_normal(c, m).status() == rk::Status::direction_parallel_to_branch);
}

// theory §11.2 rotated so the motion is planar (n = e2, rotation about e3): the same numbers in
// 2D and 3D.
TEMPLATE_TEST_CASE_SIG("closed forms: 11.2 sphere on a fixed sphere, in-plane, n = e2",
                       "[closed_forms][11.2]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const double a = 1, b = 0.5, dx = 1e-3, u = a * dx / (a + b);
  const auto c = sphere_pair<S, D>(V<S, D>::Zero(), a, b, vxy<S, D>(0, 1));
  rk::PairMotion<S, D> m;
  m.du_q = vxy<S, D>(dx, 0);
  m.dth_q = rz<S, D>(-dx / b);  // rolling without slip over p
  const double tl = ctol<S>(), ab = tl * dx;
  const V<S, D> e1 = vxy<S, D>(1, 0);
  H4_CHECK_NEAR(rk::deformation(c, m), V<S, D>::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type1(c, m), rz<S, D>(-2e-3), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type1_cross_n(c, m), vxy<S, D>(2e-3, 0), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), vxy<S, D>(u, 0), tl, ab);
  const auto tr = rk::contact_travel(c, m).value();
  H4_CHECK_NEAR(tr.dr_p, vxy<S, D>(u, 0), tl, ab);
  H4_CHECK_NEAR(tr.dr_q, vxy<S, D>(u, 0), tl, ab);
  CHECK(static_cast<double>(rk::rolling_type2(c, m, e1).value()) ==
        Catch::Approx(-u).epsilon(tl).margin(ab));
  const auto rc = rk::rigid_coordinates(c, m);
  H4_CHECK_NEAR(rc.dw_c, V<S, D>::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rc.dOmega, rz<S, D>(-1e-3), tl, ab);
  const auto rb = rk::rigid_coordinates(c, m, rk::RigidCoordinates::branch);
  H4_CHECK_NEAR(rb.dw_c, vxy<S, D>(u, 0), tl, ab);
  H4_CHECK_NEAR(rb.dOmega, rz<S, D>(-u), tl, ab);
}

// ------------------------------------------------------------------------------------------
// theory §11.3 sphere (b = 0.5) rolling on a plane, several reference points of the plane
TEMPLATE_TEST_CASE_SIG("closed forms: 11.3 sphere rolling on a plane", "[closed_forms][11.3]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const double b = 0.5, dx = 1e-3;
  const V<S, D> n = vxy<S, D>(0, 1), xc = V<S, D>::Zero(), xq = vxy<S, D>(0, b);
  const Mt<S, D> Kp = rk::plane_curvature<S, D>(), Kq = rk::sphere_curvature(S(b), n);
  rk::PairMotion<S, D> m;
  m.du_q = vxy<S, D>(dx, 0);
  m.dth_q = rz<S, D>(-dx / b);
  const double tl = ctol<S>(), ab = tl * dx;
  const V<S, D> e1 = vxy<S, D>(1, 0);

  // Type 3 = dx e1 for any reference point of the plane (on and off the normal line, on the
  // surface, far away).
  const double refs[][2] = {{0, -1}, {0, -10}, {0, -1e6}, {2, -1}, {-3, -0.2}, {5, 0}, {0.3, -7}};
  for (const auto& xy : refs) {
    CAPTURE(xy[0], xy[1]);
    const auto c = rk::make_contact(vxy<S, D>(xy[0], xy[1]), xq, xc, n, Kp, Kq).value();
    REQUIRE(c.type3_status() == rk::Status::ok);
    H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), vxy<S, D>(dx, 0), tl, ab);
    H4_CHECK_NEAR(rk::rolling_type1_cross_n(c, m), vxy<S, D>(dx / b, 0), tl, ab);
  }
  // T2(e1) at plane reference depth D on the normal line: ½[−dx − dx(D−ρ)/(D+ρ)] (theory §4),
  // printed −6.667e-4, −9.524e-4, −1.000e-3 (theory §11.3).
  const double depth[] = {1, 10, 1e6};
  const double printed[] = {-6.667e-4, -9.524e-4, -1.000e-3};
  for (int k = 0; k < 3; ++k) {
    const double Dd = depth[k];
    CAPTURE(Dd);
    const auto c = rk::make_contact(vxy<S, D>(0, -Dd), xq, xc, n, Kp, Kq).value();
    const double expect = 0.5 * (-dx - dx * (Dd - b) / (Dd + b));
    const double got = static_cast<double>(rk::rolling_type2(c, m, e1).value());
    CHECK(got == Catch::Approx(expect).epsilon(tl).margin(ab));
    CHECK(got == Catch::Approx(printed[k]).epsilon(5e-4));  // theory.md's 4-digit numbers
  }
}

// theory §11.4 sphere (b = 1) inside a spherical cup (a = 3), both reference points at the centres
TEMPLATE_TEST_CASE_SIG("closed forms: 11.4 sphere rolling in a cup", "[closed_forms][11.4]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const double a = 3, b = 1, dx = 1e-3;
  const V<S, D> n = vxy<S, D>(0, 1);  // outward from the cup p: into the cavity, towards q
  const auto c = rk::make_contact(V<S, D>::Zero(), vxy<S, D>(0, -2), vxy<S, D>(0, -3), n,
                                  rk::cup_curvature(S(a), n), rk::sphere_curvature(S(b), n))
                     .value();
  H4_CHECK_NEAR(c.K_p(), (Mt<S, D>(c.projector()) / S(3)).eval(), tol<S>(), 0.0);  // K^p = +P/3
  rk::PairMotion<S, D> m;
  m.du_q = vxy<S, D>(dx, 0);
  m.dth_q = rz<S, D>(-dx / b);
  const double tl = ctol<S>(), ab = tl * dx;
  H4_CHECK_NEAR(rk::deformation(c, m), V<S, D>::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), vxy<S, D>(a * dx / (a - b), 0), tl, ab);  // 1.5e-3
  CHECK(static_cast<double>(rk::rolling_type2(c, m, vxy<S, D>(1, 0)).value()) ==
        Catch::Approx(-1.5e-3).epsilon(tl).margin(ab));
}

// theory §11.5 disk sliding on a flat without rotation
TEMPLATE_TEST_CASE_SIG("closed forms: 11.5 disk sliding on a flat", "[closed_forms][11.5]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const double s = 2e-3;
  const V<S, D> n = vxy<S, D>(0, 1), t = vxy<S, D>(-1, 0);
  // flat p with its reference point at depth 1; disk q of radius 1
  const auto c = rk::make_contact(vxy<S, D>(0, -1), vxy<S, D>(0, 1), V<S, D>::Zero(), n,
                                  rk::plane_curvature<S, D>(), rk::sphere_curvature(S(1), n))
                     .value();
  if constexpr (D == 2) REQUIRE(rk::tangent_basis(n).t1().isApprox(t));
  rk::PairMotion<S, D> m;
  m.du_q = vxy<S, D>(s, 0);
  const double tl = ctol<S>(), ab = tl * s;
  CHECK(component(rk::deformation(c, m), t) == Catch::Approx(-s).epsilon(tl).margin(ab));  // d_t
  const auto u3 = rk::rolling_type3(c, m).value();
  CHECK(component(u3, t) == Catch::Approx(-s / 2).epsilon(tl).margin(ab));
  H4_CHECK_NEAR(u3, vxy<S, D>(s / 2, 0), tl, ab);  // pure sliding produces Type 3 rolling
  const auto tr = rk::contact_travel(c, m).value();
  CHECK(component(tr.dr_p, t) == Catch::Approx(-s).epsilon(tl).margin(ab));  // over the flat
  H4_CHECK_NEAR(tr.dr_q, V<S, D>::Zero().eval(), tl, ab);                    // not over the disk
  CHECK(static_cast<double>(rk::rolling_type2(c, m, t).value()) == Catch::Approx(0).margin(ab));
  H4_CHECK_NEAR(rk::iwashita_oda_rolling(c, m), V<S, D>::Zero().eval(), tl, ab);
}

// theory §11.6 twist
TEMPLATE_TEST_CASE("closed forms: 11.6 twist", "[closed_forms][11.6]", ROLLKIN_TEST_SCALARS) {
  using S = TestType;
  using V3 = V<S, 3>;
  const auto c = sphere_pair<S, 3>(V3::Zero(), 1, 0.5, V3::UnitZ());
  rk::PairMotion<S, 3> m;
  m.dth_q = S(3e-3) * V3::UnitZ();
  const double tl = ctol<S>(), ab = tl * 3e-3;
  CHECK(static_cast<double>(rk::twist(c, m)) == Catch::Approx(3e-3).epsilon(tl));
  H4_CHECK_NEAR(rk::twist_vector(c, m), (S(3e-3) * V3::UnitZ()).eval(), tl, ab);
  H4_CHECK_NEAR(rk::deformation(c, m), V3::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type1(c, m), V3::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), V3::Zero().eval(), tl, ab);
  H4_CHECK_NEAR(rk::contact_travel(c, m).value().dr_p, V3::Zero().eval(), tl, ab);
  CHECK(static_cast<double>(rk::rolling_type2(c, m, V3::UnitX()).value()) == Catch::Approx(0).margin(ab));
  CHECK(static_cast<double>(rk::rolling_type2(c, m, V3::UnitY()).value()) == Catch::Approx(0).margin(ab));
  Eigen::Matrix<double, 12, 1> y;
  y << 0, 0, 0, 0, 0, 3e-3, 0, 0, 0, 0, 0, 1.5e-3;  // twist, and the rigid mean rotation ½dθ^q
  H4_CHECK_NEAR(rk::decompose(c, m).value().y, y, tl, ab);
}

// theory §11.7 normal approach
TEMPLATE_TEST_CASE_SIG("closed forms: 11.7 normal approach", "[closed_forms][11.7]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const V<S, D> n = vxy<S, D>(0, 1);
  const auto c = sphere_pair<S, D>(V<S, D>::Zero(), 1, 0.5, n);
  rk::PairMotion<S, D> m;
  m.du_q = S(-1e-4) * n;
  const double tl = ctol<S>(), ab = tl * 1e-4;
  H4_CHECK_NEAR(rk::deformation(c, m), (S(-1e-4) * n).eval(), tl, ab);
  CHECK(static_cast<double>(rk::normal_deformation(c, m)) == Catch::Approx(-1e-4).epsilon(tl));
  const auto tr = rk::contact_travel(c, m).value();
  H4_CHECK_NEAR(tr.dr_p, (S(-5e-5) * n).eval(), tl, ab);
  H4_CHECK_NEAR(tr.dr_q, (S(5e-5) * n).eval(), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), V<S, D>::Zero().eval(), tl, ab);
}

// ------------------------------------------------------------------------------------------
// theory §11.8: two spheres, a general motion, every mode coordinate
TEMPLATE_TEST_CASE("closed forms: 11.8 every mode coordinate of two spheres",
                   "[closed_forms][11.8][decomposition]",
                   ROLLKIN_TEST_SCALARS) {
  using S = TestType;
  using V3 = V<S, 3>;
  const auto c = sphere_pair<S, 3>(V3::Zero(), 1, 2, V3::UnitZ());
  REQUIRE(c.x_q().isApprox(V3(0, 0, 3)));
  Eigen::Matrix<double, 12, 1> mv, y;
  mv << 0.01, -0.02, 0.003, 0.04, 0.01, -0.005, 0.02, 0.01, -0.03, -0.01, 0.05, 0.02;
  y << -0.008, -0.08, 0.03, 0.04, 0.015, 0.05, -0.02, -0.025, -0.001, 0.005, 0.03, -0.005;
  const auto m = rk::PairMotion<S, 3>::from_vector(mv.cast<S>());
  rk::TangentBasis<S, 3> basis;
  basis.matrix << V3::UnitX(), V3::UnitY();
  const double tl = ctol<S>(), ab = tl * 0.08;
  // the hand check of theory §11.8
  H4_CHECK_NEAR(rk::contact_velocity_p(c, m), V3(S(0.02), S(-0.04), S(0.003)), tl, ab);
  H4_CHECK_NEAR(rk::contact_velocity_q(c, m), V3(S(-0.06), S(-0.01), S(-0.005)), tl, ab);
  H4_CHECK_NEAR(rk::relative_rotation(c, m), V3(S(-0.03), S(0.04), S(0.05)), tl, ab);
  H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), V3(S(0.04), S(0.015), S(0)), tl, ab);
  const auto md = rk::decompose(c, m, basis);
  REQUIRE(md.ok());
  H4_CHECK_NEAR(md.value().y, y, tl, ab);
  // the library's robust basis for n = e3 is (e1, e2), so the default overload agrees
  H4_CHECK_NEAR(rk::decompose(c, m).value().y, y, tl, ab);
  H4_CHECK_NEAR(rk::reconstruct(c, md.value()).value().vector(), mv, tl, ab);
}

// ------------------------------------------------------------------------------------------
// theory §3.6 sphere formulas for random motions (reference points also off-centre: Type 3 and the
// travel are independent of them)
TEMPLATE_TEST_CASE_SIG("closed forms: sphere formulas of theory 3.6 for random motions",
                       "[closed_forms][type3]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x5eed0004u + static_cast<unsigned>(D));
  for (int trial = 0; trial < 50; ++trial) {
    CAPTURE(trial);
    const Vd<D> n = random_unit<D>(g), xc = g.vector<Vd<D>>();
    const double rp = 1.25 + 0.75 * g.uniform(), rq = 1.25 + 0.75 * g.uniform();
    const double off = trial % 2 == 0 ? 0.0 : 0.4;
    const Vd<D> xp = xc - rp * n + off * g.vector<Vd<D>>();
    const Vd<D> xq = xc + rq * n + off * g.vector<Vd<D>>();
    const auto c = rk::make_contact(xp.template cast<S>(), xq.template cast<S>(),
                                    xc.template cast<S>(), n.template cast<S>(),
                                    rk::sphere_curvature(S(rp), V<S, D>(n.template cast<S>())),
                                    rk::sphere_curvature(S(rq), V<S, D>(n.template cast<S>())))
                       .value();
    const auto m = random_motion<S, D>(g);
    const auto rc = ref(c);
    const auto rm = ref(m);
    const Vd<D> d = ref_def(rc, rm), dbar = rc.P() * d, nn = rc.n;
    const Vd<D> wxn = rxv(Rd<D>(rm.dtq - rm.dtp), nn);
    const double Rs = rp * rq / (rp + rq);
    const Vd<D> u3 = Rs * wxn + 0.5 * (rp - rq) / (rp + rq) * dbar;
    const Vd<D> drp = Rs * wxn + rp / (rp + rq) * dbar + 0.5 * nn.dot(d) * nn;
    const Vd<D> drq = Rs * wxn - rq / (rp + rq) * dbar - 0.5 * nn.dot(d) * nn;
    const double tl = 10 * tol<S>(), sc = tl * 4;
    H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), u3, tl, sc);
    const auto tr = rk::contact_travel(c, m).value();
    H4_CHECK_NEAR(tr.dr_p, drp, tl, sc);
    H4_CHECK_NEAR(tr.dr_q, drq, tl, sc);
    // Luding-style velocity = Type 3 minus the sliding coupling (theory §3.9)
    H4_CHECK_NEAR(rk::rolling_velocity_luding(c, m, S(Rs)), Vd<D>(u3 - 0.5 * (rp - rq) / (rp + rq) * dbar),
                  tl, sc);
    // sphere on a plane (K^p = 0): ρ(dθ^rel×n) + ½ dū
    const auto cf = rk::make_contact(xp.template cast<S>(), xq.template cast<S>(),
                                     xc.template cast<S>(), n.template cast<S>(),
                                     rk::plane_curvature<S, D>(),
                                     rk::sphere_curvature(S(rq), V<S, D>(n.template cast<S>())))
                        .value();
    H4_CHECK_NEAR(rk::rolling_type3(cf, m).value(), Vd<D>(rq * wxn + 0.5 * dbar), tl, sc);
    // theory §3.8: under a superposed rigid motion (dw, dΩ) t-avr changes by (dw + dΩ × x^c)·t
    // and the Iwashita–Oda vector by ½(ρp − ρq) P(dΩ × n) (spheres with centre reference
    // points)
    {
      const V<S, D> dw = g.vector<Vd<D>>().template cast<S>();
      const Rt<S, D> dO = g.vector<Rd<D>>().template cast<S>();
      const V<S, D> tt = (rc.P() * random_unit<D>(g)).normalized().template cast<S>();
      const Eigen::VectorXd davr = rk::check::rigid_motion_change(
          [&tt](const auto& cc, const auto& mm) { return rk::tangential_average(cc, mm, tt); }, c, m, dw, dO);
      const Vd<D> dwd = dw.template cast<double>();
      const Rd<D> dOd = dO.template cast<double>();
      CHECK(davr(0) == Catch::Approx((dwd + rxv(dOd, rc.xc)).dot(tt.template cast<double>()))
                           .epsilon(tl)
                           .margin(sc));
      if (off == 0.0) {
        const Eigen::VectorXd dio = rk::check::rigid_motion_change(
            [](const auto& cc, const auto& mm) { return rk::iwashita_oda_rolling(cc, mm); }, c, m, dw, dO);
        H4_CHECK_NEAR(dio, Eigen::VectorXd(0.5 * (rp - rq) * rc.P() * rxv(dOd, nn)), tl, sc);
      }
    }
    // spheres with centre reference points: T2(t) = −t·Type 3 for any tangent t (theory §4)
    if (off == 0.0) {
      const Vd<D> t = (rc.P() * random_unit<D>(g)).normalized();
      CHECK(static_cast<double>(rk::rolling_type2(c, m, t.template cast<S>()).value()) ==
            Catch::Approx(-t.dot(u3)).epsilon(tl).margin(sc));
    }
  }
}

// ------------------------------------------------------------------------------------------
// theory §8 2D formulas on random planar convex curves (ellipses) with off-centre reference points
TEMPLATE_TEST_CASE("closed forms: 2D formulas of theory 8 on random ellipses",
                   "[closed_forms][2D]", ROLLKIN_TEST_SCALARS) {
  using S = TestType;
  Rng g(0x20d0010u);
  for (int trial = 0; trial < 100; ++trial) {
    CAPTURE(trial);
    const auto c = random_contact<S, 2>(g, trial % 3 == 0 ? Shape::spheres : Shape::ellipsoids,
                                        trial % 2 == 0 ? 0.0 : 0.4);
    const auto m = random_motion<S, 2>(g);
    const auto rc = ref(c);
    const auto rm = ref(m);
    const Vd<2> n = rc.n, t = perp2(n), rp = rc.rp(), rq = rc.rq(), l = rc.l();
    const double kp = -t.dot(rc.Kp * t), kq = -t.dot(rc.Kq * t);  // signed curvatures
    REQUIRE(kp > 0);
    REQUIRE(kq > 0);
    const double dtp = rm.dtp(0), dtq = rm.dtq(0), w = dtq - dtp;
    const Vd<2> d = rm.duq - rm.dup + dtq * perp2(rq) - dtp * perp2(rp);
    const double dn = d.dot(n), dt = d.dot(t);
    const double u3 = (w + 0.5 * (kq - kp) * dt) / (kp + kq);
    const double dsp = (w + kq * dt) / (kp + kq), dsq = (w - kp * dt) / (kp + kq);
    const double a = rp.dot(n), b = rq.dot(n);
    const double T2raw =
        0.5 * (dtp * a + dtq * b - (rm.duq - rm.dup).dot(t) * (rp + rq).dot(n) / l.dot(n));
    const double T2red = a * b / (a - b) * w - (a + b) / (2 * (a - b)) * dt;
    const double io = 0.5 * (dtp * a + dtq * b);
    const double tl = 100 * tol<S>(), sc = tl * (1 + std::abs(u3) + std::abs(T2raw));
    const Vd<2> x_m = 0.5 * (rc.xp + rc.xq);
    // the two printed T2 forms agree (independent check of the reduced form itself)
    CHECK(T2red == Catch::Approx(T2raw).epsilon(1e-9).margin(1e-12));

    const V<S, 2> tS = t.cast<S>();
    CHECK(static_cast<double>(rk::normal_deformation(c, m)) == Catch::Approx(dn).epsilon(tl).margin(sc));
    CHECK(component(rk::deformation(c, m), tS) == Catch::Approx(dt).epsilon(tl).margin(sc));
    CHECK(static_cast<double>(rk::rolling_type1(c, m)(0)) == Catch::Approx(w).epsilon(tl).margin(sc));
    CHECK(component(rk::rolling_type3(c, m).value(), tS) == Catch::Approx(u3).epsilon(tl).margin(sc));
    H4_CHECK_NEAR(rk::rolling_type3(c, m).value(), Vd<2>(u3 * t), tl, sc);  // along t only
    const auto tr = rk::contact_travel(c, m).value();
    CHECK(component(tr.dr_p, tS) == Catch::Approx(dsp).epsilon(tl).margin(sc));
    CHECK(component(tr.dr_q, tS) == Catch::Approx(dsq).epsilon(tl).margin(sc));
    const double t2 = static_cast<double>(rk::rolling_type2(c, m, tS).value());
    CHECK(t2 == Catch::Approx(T2raw).epsilon(tl).margin(sc));
    CHECK(component(rk::iwashita_oda_rolling(c, m), tS) == Catch::Approx(io).epsilon(tl).margin(sc));
    // rigid C and B of theory §8 (and §5)
    const auto rC = rk::rigid_coordinates(c, m);
    H4_CHECK_NEAR(rC.dOmega(0), 0.5 * (dtp + dtq), tl, sc);
    H4_CHECK_NEAR(rC.dw_c, Vd<2>(0.5 * (rm.dup + dtp * perp2(rp) + rm.duq + dtq * perp2(rq))), tl, sc);
    const auto rB = rk::rigid_coordinates(c, m, rk::RigidCoordinates::branch);
    const Vd<2> du = rm.duq - rm.dup;
    const double OmB = (l(0) * du(1) - l(1) * du(0)) / l.squaredNorm();
    H4_CHECK_NEAR(rB.dOmega(0), OmB, tl, sc);
    H4_CHECK_NEAR(rB.dw_c, Vd<2>(0.5 * (rm.dup + rm.duq) + OmB * perp2(rc.xc - x_m)), tl, sc);
    // the 6×6 map: y = [d_n, d_t, u3, dw_c, dΩ]
    Eigen::Matrix<double, 6, 1> y;
    y << dn, dt, u3, 0.5 * (rm.dup + dtp * perp2(rp) + rm.duq + dtq * perp2(rq)), 0.5 * (dtp + dtq);
    H4_CHECK_NEAR(rk::decompose(c, m).value().y, y, tl, sc);
  }
}

// Disks with centre reference points: u3 = R* dθ^rel + ½(ρp−ρq)/(ρp+ρq) d_t = −T2, and
// T2 = IO − ½(ρp−ρq)/(ρp+ρq)(du^q−du^p)·t (theory §3.8, §8).
TEMPLATE_TEST_CASE("closed forms: 2D disks, Type 2 = -Type 3 and the Iwashita-Oda relation",
                   "[closed_forms][2D]", ROLLKIN_TEST_SCALARS) {
  using S = TestType;
  Rng g(0xd15c5u);
  for (int trial = 0; trial < 50; ++trial) {
    CAPTURE(trial);
    const Vd<2> n = random_unit<2>(g), xc = g.vector<Vd<2>>(), t = perp2(n);
    const double rp = 1.25 + 0.75 * g.uniform(), rq = 1.25 + 0.75 * g.uniform();
    const V<S, 2> nS = n.cast<S>();
    const auto c = rk::make_contact(Vd<2>(xc - rp * n).cast<S>(), Vd<2>(xc + rq * n).cast<S>(),
                                    xc.cast<S>(), nS, rk::sphere_curvature(S(rp), nS),
                                    rk::sphere_curvature(S(rq), nS))
                       .value();
    const auto m = random_motion<S, 2>(g);
    const auto rm = ref(m);
    const auto rc = ref(c);
    const double w = rm.dtq(0) - rm.dtp(0), dt = ref_def(rc, rm).dot(t);
    const double u3 = rp * rq / (rp + rq) * w + 0.5 * (rp - rq) / (rp + rq) * dt;
    const double io = 0.5 * (rp * rm.dtp(0) - rq * rm.dtq(0));
    const double tl = 100 * tol<S>(), sc = tl * 4;
    const V<S, 2> tS = t.cast<S>();
    CHECK(component(rk::rolling_type3(c, m).value(), tS) == Catch::Approx(u3).epsilon(tl).margin(sc));
    CHECK(static_cast<double>(rk::rolling_type2(c, m, tS).value()) == Catch::Approx(-u3).epsilon(tl).margin(sc));
    CHECK(component(rk::iwashita_oda_rolling(c, m), tS) == Catch::Approx(io).epsilon(tl).margin(sc));
    CHECK(static_cast<double>(rk::rolling_type2(c, m, tS).value()) ==
          Catch::Approx(io - 0.5 * (rp - rq) / (rp + rq) * (rm.duq - rm.dup).dot(t))
              .epsilon(tl)
              .margin(sc));
  }
}

// contact.hpp: make_contact, validate and unchecked agree; the derived lever arms, branch vector
// and projector (theory §1); (K^p+K^q)⁺ against an independent inverse, and type3_status() for
// regular, singular and overflowing curvature sums (theory §9); the three tangent bases of
// theory §6.1 — tangent_basis, geometric_tangent_basis and the checked make_tangent_basis with
// every status it returns. Bad input to make_contact: test_bad_input.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/random_geometry.hpp"

/// ‖t1 × t2 − n‖ (3D), and for 2D the distance of t1 from ±perp(n).
template <class S, int D>
double basis_defect(const rk::TangentBasis<S, D>& b, const V<S, D>& n) {
  const Eigen::Matrix<double, D, D - 1> T = b.matrix.template cast<double>();
  const Vd<D> nd = n.template cast<double>();
  const double orthonormal =
      (T.transpose() * T - Eigen::Matrix<double, D - 1, D - 1>::Identity()).norm() +
      (T.transpose() * nd).norm();
  if constexpr (D == 3) {
    return orthonormal + (Vd<3>(T.col(0)).cross(Vd<3>(T.col(1))) - nd).norm();
  } else {
    const Vd<2> t = T.col(0);
    return orthonormal + std::min((t - perp2(nd)).norm(), (t + perp2(nd)).norm());
  }
}

/// Two spheres of radius rho touching at the origin, normal n, with the reference points at
/// ∓n (material points of the bodies, not their centres: ℓ stays 2 for any rho).
template <class S, int D>
rk::Checked<rk::Contact<S, D>> equal_spheres(S rho, const V<S, D>& n) {
  return rk::make_contact(V<S, D>(-n), n, V<S, D>::Zero(), n, rk::sphere_curvature(rho, n),
                          rk::sphere_curvature(rho, n));
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("contact: accessors, lever arms, branch vector and projector", "[contact]",
                       ((typename S, int D), S, D), (float, 2), (float, 3), (double, 2),
                       (double, 3)) {
  Rng g(0xc0a1u + static_cast<unsigned>(D));
  for (int k = 0; k < 8; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto rc = ref(c);
    // make_contact, validate and unchecked describe the same contact
    CHECK(rk::Contact<S, D>::validate(c.x_p(), c.x_q(), c.x_c(), c.n(), c.K_p(), c.K_q()) ==
          rk::Status::ok);
    const auto cu =
        rk::Contact<S, D>::unchecked(c.x_p(), c.x_q(), c.x_c(), c.n(), c.K_p(), c.K_q());
    CHECK(cu.curvature_sum_inverse() == c.curvature_sum_inverse());
    CHECK(cu.type3_status() == c.type3_status());
    CHECK(c.r_p() == V<S, D>(c.x_c() - c.x_p()));
    CHECK(c.r_q() == V<S, D>(c.x_c() - c.x_q()));
    H4_CHECK_NEAR(c.l(), rc.l(), tol<S>(), tol<S>());
    H4_CHECK_NEAR(c.l(), V<S, D>(c.r_p() - c.r_q()), tol<S>(), tol<S>());
    H4_CHECK_NEAR(c.projector(), rc.P(), tol<S>(), tol<S>());
    H4_CHECK_NEAR(V<S, D>(c.projector() * c.n()), V<S, D>::Zero().eval(), 0.0, tol<S>());
    // swapped(): the labels exchanged, n reversed; twice is the identity
    const auto s = rk::swapped(c);
    CHECK(s.x_p() == c.x_q());
    CHECK(s.K_p() == c.K_q());
    CHECK(s.n() == V<S, D>(-c.n()));
    CHECK(rk::swapped(s).x_p() == c.x_p());
    CHECK(s.curvature_sum_inverse() == c.curvature_sum_inverse());
  }
  // the default constructor: a finite placeholder whose Type 3 is undefined
  const rk::Contact<S, D> placeholder;
  CHECK(placeholder.curvature_sum_inverse().allFinite());
  CHECK(placeholder.type3_status() == rk::Status::singular_curvature_sum);
  CHECK(placeholder.n().norm() == S(1));
}

TEMPLATE_TEST_CASE_SIG("contact: curvature_sum_inverse is the tangent-plane inverse of K^p + K^q",
                       "[contact][type3]", ((typename S, int D), S, D), (float, 2), (float, 3),
                       (double, 2), (double, 3)) {
  Rng g(0xc0a2u + static_cast<unsigned>(D));
  for (int k = 0; k < 8; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.0);
    REQUIRE(c.type3_status() == rk::Status::ok);
    const auto rc = ref(c);
    const Md<D> Ai = c.curvature_sum_inverse().template cast<double>();
    H4_CHECK_NEAR(Ai, ref_Ainv(rc), 10 * tol<S>(), 10 * tol<S>());
    H4_CHECK_NEAR(Md<D>((rc.Kp + rc.Kq) * Ai), rc.P(), 10 * tol<S>(), 10 * tol<S>());  // A A⁺ = P
  }
  // singular sums (theory §9): flat on flat → 0; parallel cylinders (3D) → A/‖A‖²
  const V<S, D> n = V<S, D>::Unit(D - 1);
  const auto flat =
      rk::make_contact(V<S, D>(-n), n, V<S, D>::Zero(), n, Mt<S, D>::Zero(), Mt<S, D>::Zero());
  REQUIRE(flat.ok());
  CHECK(flat.value().type3_status() == rk::Status::singular_curvature_sum);
  CHECK(flat.value().curvature_sum_inverse().isZero());
  if constexpr (D == 3) {
    const V<S, D> t = V<S, D>::Unit(0);
    const Mt<S, D> A = -t * t.transpose() * S(1.5);
    const auto cyl = rk::make_contact(V<S, D>(-n), n, V<S, D>::Zero(), n, Mt<S, D>(A / S(3)),
                                      Mt<S, D>(A * S(2) / S(3)));
    REQUIRE(cyl.ok());
    CHECK(cyl.value().type3_status() == rk::Status::singular_curvature_sum);
    H4_CHECK_NEAR(cyl.value().curvature_sum_inverse(), Mt<S, D>(A / A.squaredNorm()), tol<S>(),
                  tol<S>());
  }
}

// Finite curvatures whose sum has an inverse beyond the range of S (radii near the limits of
// the type): the contact is valid, but its Type 3 status must not be ok, and the stored
// inverse stays finite (zero). Regression test for a silent Inf in curvature_sum_inverse().
TEMPLATE_TEST_CASE_SIG("contact: type3_status is non_finite_result when the inverse overflows",
                       "[contact][type3][overflow]", ((typename S, int D), S, D), (float, 2),
                       (float, 3), (double, 2), (double, 3)) {
  const int e = std::numeric_limits<S>::max_exponent10;  // 38 / 308
  const V<S, D> n = V<S, D>::Unit(D - 1);
  // K ~ 10^(−e/2): ‖A‖² ~ 10^−e is still representable (subnormal), 1/‖A‖² is not
  const auto huge = equal_spheres<S, D>(S(std::pow(10.0, e / 2 + 1)), n);
  REQUIRE(huge.ok());
  CHECK(huge.value().type3_status() == rk::Status::non_finite_result);
  CHECK(huge.value().curvature_sum_inverse().isZero());
  // K ~ 10^(e/2 + 1): ‖A‖² overflows (3D: so does det); the inverse would underflow to 0
  const auto tiny = equal_spheres<S, D>(S(std::pow(10.0, -(e / 2 + 1))), n);
  REQUIRE(tiny.ok());
  CHECK(tiny.value().type3_status() == rk::Status::non_finite_result);
  CHECK(tiny.value().curvature_sum_inverse().isZero());
  // well inside the range: regular, and ρ/2 on the tangent plane (−(K^p+K^q)⁻¹ = ρ/2 P)
  const S rho = S(std::pow(10.0, e / 4));
  const auto fine = equal_spheres<S, D>(rho, n);
  REQUIRE(fine.ok());
  CHECK(fine.value().type3_status() == rk::Status::ok);
  H4_CHECK_NEAR(fine.value().curvature_sum_inverse(),
                Mt<S, D>(-rho / S(2) * fine.value().projector()), tol<S>(), 0.0);
}

TEMPLATE_TEST_CASE_SIG(
    "contact: tangent_basis and geometric_tangent_basis are orthonormal with "
    "t1 x t2 = n",
    "[contact][basis]", ((typename S, int D), S, D), (float, 2), (float, 3), (double, 2),
    (double, 3)) {
  Rng g(0xc0a3u + static_cast<unsigned>(D));
  for (int k = 0; k < 32; ++k) {
    CAPTURE(k);
    V<S, D> n = random_unit<D>(g).template cast<S>();
    if (k < D) n = V<S, D>::Unit(k);  // the coordinate axes, where e3 × n would fail
    if (k >= D && k < 2 * D) n = -V<S, D>::Unit(k - D);
    const auto b = rk::tangent_basis(n);
    CHECK(basis_defect<S, D>(b, n) <= 10 * tol<S>());
    if constexpr (D == 2) {
      CHECK(b.t1() == V<S, D>(-n(1), n(0)));  // perp(n) = e3 × n
    } else {
      // t1 lies in the plane of n and the axis of smallest |n_i| (ties: the lowest i)
      int i = 0;
      for (int j = 1; j < 3; ++j)
        if (std::abs(n(j)) < std::abs(n(i))) i = j;
      CHECK(std::abs(b.t2()(i)) <= 10 * tol<S>());
      CHECK(b.t1()(i) > S(0.5));
    }
    const auto c = random_contact<S, D>(g, Shape::ellipsoids, 0.4);
    const auto gb = rk::geometric_tangent_basis(c);
    CHECK(basis_defect<S, D>(gb, c.n()) <= 10 * tol<S>());
    if constexpr (D == 3) {
      const V<S, D> pl = c.projector() * c.l();
      H4_CHECK_NEAR(gb.t1(), V<S, D>(pl / pl.norm()), 10 * tol<S>(), 10 * tol<S>());
    } else {
      CHECK(gb.matrix == rk::tangent_basis(c.n()).matrix);
    }
  }
  // l ∥ n (spheres with centre reference points): the geometric basis falls back to the robust one
  const V<S, D> n = random_unit<D>(g).template cast<S>();
  const auto s = equal_spheres<S, D>(S(1), n);
  REQUIRE(s.ok());
  CHECK(rk::geometric_tangent_basis(s.value()).matrix == rk::tangent_basis(n).matrix);
}

TEMPLATE_TEST_CASE_SIG("contact: make_tangent_basis, every status and the fallback",
                       "[contact][basis][bad_input]", ((typename S, int D), S, D), (float, 2),
                       (float, 3), (double, 2), (double, 3)) {
  Rng g(0xc0a4u + static_cast<unsigned>(D));
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  const auto fallback = rk::tangent_basis(V<S, D>(V<S, D>::Unit(0))).matrix;
  const S eps = std::sqrt(std::numeric_limits<S>::epsilon());  // Tolerance::unit()
  for (int k = 0; k < 8; ++k) {
    CAPTURE(k);
    const V<S, D> n = random_unit<D>(g).template cast<S>();
    const auto robust = rk::tangent_basis(n);
    // ok: any unit t1 ⊥ n (3D: turned by an angle a in the plane; 2D: ±perp(n))
    V<S, D> t1 = robust.t1();
    if constexpr (D == 3) {
      const S a = S(3 * g.uniform());
      t1 = std::cos(a) * robust.t1() + std::sin(a) * robust.t2();
    } else if (k % 2) {
      t1 = -t1;
    }
    const auto b = rk::make_tangent_basis(n, t1);
    REQUIRE(b.ok());
    CHECK(b.value().t1() == t1);
    CHECK(basis_defect<S, D>(b.value(), n) <= 10 * tol<S>());
    if constexpr (D == 3) CHECK(b.value().t2() == V<S, D>(n.cross(t1)));  // t1 × t2 = n
    if (k == 0) CHECK(rk::make_tangent_basis(n, robust.t1()).value().matrix == robust.matrix);
    // every failure, with the finite fallback tangent_basis(e1), and value() throws
    const auto expect = [&](const rk::Checked<rk::TangentBasis<S, D>>& r, rk::Status s) {
      CHECK(r.status() == s);
      CHECK(r.value_or_fallback().matrix == fallback);
      CHECK(r.value_or_fallback().matrix.allFinite());
      CHECK_THROWS_AS(r.value(), rk::Error);
    };
    V<S, D> bad = n;
    bad(0) = nan;
    expect(rk::make_tangent_basis(bad, t1), rk::Status::non_finite_input);
    bad = t1;
    bad(D - 1) = inf;
    expect(rk::make_tangent_basis(n, bad), rk::Status::non_finite_input);
    expect(rk::make_tangent_basis(V<S, D>::Zero().eval(), t1), rk::Status::zero_normal);
    expect(rk::make_tangent_basis(n, V<S, D>::Zero().eval()), rk::Status::zero_normal);
    expect(rk::make_tangent_basis(V<S, D>(S(1.1) * n), t1), rk::Status::non_unit_normal);
    expect(rk::make_tangent_basis(n, V<S, D>(S(0.9) * t1)), rk::Status::non_unit_normal);
    expect(rk::make_tangent_basis(n, n), rk::Status::not_tangent);
    // tilted towards n: not tangent beyond Tolerance::unit(), accepted within it
    const V<S, D> far = (t1 + S(4) * eps * n).normalized(),
                  near = (t1 + eps / S(4) * n).normalized();
    expect(rk::make_tangent_basis(n, far), rk::Status::not_tangent);
    CHECK(rk::make_tangent_basis(n, near).ok());
  }
}

// curvature.hpp (1 of 2): the curvature helpers in the sign convention of theory §1 —
// K = −S (minus the shape operator w.r.t. the body's own outward normal), so that moving over
// the surface by a tangent δ changes the outward normal by δN = −K δ; K symmetric, K N = 0,
// negative semidefinite for convex bodies. Sphere −P/ρ, cup +P/ρ, plane 0, the implicit recipe
// on a sphere, and the ellipse κ = ab/(a² sin²s + b² cos²s)^{3/2}, K = −κ t tᵀ.
// Ellipsoids: test_curvature_ellipsoid.cpp.
//
// Every expected value is computed independently of the library (closed forms, and the
// formulas of theory §1 coded here).

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "support/catch.hpp"
#include "support/curvature_helpers.hpp"

using namespace curvature_test;

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE_SIG("sphere, cup and plane curvature follow the sign convention of theory 1",
                       "[curvature][theory1]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  using V = Vec<S, D>;
  using M = Mat<S, D>;
  const double t = tol<S>();

  SECTION("closed form: rho = 2, N = last axis gives diag(-1/2, ..., -1/2, 0)") {
    const V N = V::Unit(D - 1);
    const M K = rollkin::sphere_curvature(S(2), N);
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) {
        const double expected = (i == j && i < D - 1) ? -0.5 : 0.0;
        CHECK(static_cast<double>(K(i, j)) == Catch::Approx(expected).margin(t));
      }
    const M C = rollkin::cup_curvature(S(2), N);
    for (int i = 0; i < D - 1; ++i) CHECK(static_cast<double>(C(i, i)) == Catch::Approx(0.5).epsilon(t));
    CHECK(static_cast<double>(C(D - 1, D - 1)) == Catch::Approx(0.0).margin(t));
    CHECK(rollkin::plane_curvature<S, D>().isZero(S(0)));
  }

  SECTION("random normals and radii: K t = -t/rho on the tangent plane, K N = 0, even in N") {
    Rng rng(1001);
    for (int trial = 0; trial < 32; ++trial) {
      const Vec<double, D> Nd = random_unit<D>(rng);
      const double rho = 0.3 + 2.0 * (1.0 + rng.uniform());
      const V N = Nd.template cast<S>();
      const M K = rollkin::sphere_curvature(S(rho), N);
      const M Kneg = rollkin::sphere_curvature(S(rho), V(-N));
      const M C = rollkin::cup_curvature(S(rho), N);
      CAPTURE(trial, rho);
      CHECK(rollkin::check::near(K, K.transpose(), t, t / rho).ok);
      CHECK(rollkin::check::near(V(K * N), V::Zero(), t, t / rho).ok);
      CHECK(rollkin::check::near(K, Kneg, t, t / rho).ok);
      CHECK(rollkin::check::near(C, M(-K), t, t / rho).ok);
      const auto T = rollkin::tangent_basis(N).matrix;
      for (int k = 0; k < D - 1; ++k) {
        const V tk = T.col(k);
        CHECK(rollkin::check::near(V(K * tk), V(-tk / S(rho)), t, t / rho).ok);
        CHECK(rollkin::check::near(V(C * tk), V(tk / S(rho)), t, t / rho).ok);
      }
    }
  }

  SECTION("the cup equals the implicit recipe for the body outside a hole, F = rho^2 - |x|^2") {
    // Material outside the sphere: F <= 0 inside the body, increasing outward (into the hole).
    Rng rng(1002);
    for (int trial = 0; trial < 8; ++trial) {
      const double rho = 1.0 + 0.5 * rng.uniform();
      const Vec<double, D> x = rho * random_unit<D>(rng);
      const V grad = (-2.0 * x).template cast<S>();
      const M hess = (-2.0 * Mat<double, D>::Identity()).template cast<S>();
      const auto K = rollkin::implicit_surface_curvature(grad, hess);
      REQUIRE(K.ok());
      const V N = grad.normalized();  // the body's outward normal points towards the centre
      CHECK(rollkin::check::near(K.value(), rollkin::cup_curvature(S(rho), N), t, t).ok);
    }
  }

  SECTION("invalid radius: NaN entries, which make_contact reports as non_finite_input") {
    const V N = V::Unit(0);
    for (const S bad : {S(0), S(-1), std::numeric_limits<S>::infinity(),
                        std::numeric_limits<S>::quiet_NaN()}) {
      const M K = rollkin::sphere_curvature(bad, N);
      CHECK(K.array().isNaN().all());
      const auto c = rollkin::make_contact(V::Zero(), V(S(2) * N), N, N, K, M::Zero());
      CHECK(c.status() == rollkin::Status::non_finite_input);
    }
  }
}

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE("ellipse_at_parameter: kappa = ab/(a^2 sin^2 s + b^2 cos^2 s)^(3/2), K = -kappa t t^T",
                   "[curvature][theory1][2d]", ROLLKIN_TEST_SCALARS) {
  using S = TestType;
  using V = Vec<S, 2>;
  using M = Mat<S, 2>;
  const double t = tol<S>();

  SECTION("closed form at the vertices of a = 2, b = 1") {
    // s = 0: point (2, 0), normal e1, kappa = a/b^2 = 2; s = pi/2: point (0, 1), kappa = b/a^2.
    const auto v0 = rollkin::ellipse_at_parameter(S(2), S(1), S(0), S(0));
    REQUIRE(v0.ok());
    CHECK(rollkin::check::near(v0.value().point, V(S(2), S(0)), t, t).ok);
    CHECK(rollkin::check::near(v0.value().normal, V(S(1), S(0)), t, t).ok);
    M K0;
    K0 << S(0), S(0), S(0), S(-2);
    CHECK(rollkin::check::near(v0.value().K, K0, t, t).ok);

    const auto v1 = rollkin::ellipse_at_parameter(S(2), S(1), S(0), S(kPi / 2));
    REQUIRE(v1.ok());
    CHECK(rollkin::check::near(v1.value().point, V(S(0), S(1)), t, t).ok);
    M K1;
    K1 << S(-0.25), S(0), S(0), S(0);
    CHECK(rollkin::check::near(v1.value().K, K1, t, t).ok);

    // rotated by 90 degrees: the vertex (2, 0) moves to (0, 2), tangent along -e1
    const auto v2 = rollkin::ellipse_at_parameter(S(2), S(1), S(kPi / 2), S(0));
    REQUIRE(v2.ok());
    CHECK(rollkin::check::near(v2.value().point, V(S(0), S(2)), t, t).ok);
    CHECK(rollkin::check::near(v2.value().normal, V(S(0), S(1)), t, t).ok);
    M K2;
    K2 << S(-2), S(0), S(0), S(0);
    CHECK(rollkin::check::near(v2.value().K, K2, t, t).ok);
  }

  SECTION("random ellipses, angles and parameters") {
    Rng rng(2001);
    for (int trial = 0; trial < 64; ++trial) {
      const double a = 1.25 + 0.75 * rng.uniform(), b = 1.25 + 0.75 * rng.uniform();
      const double ang = kPi * rng.uniform(), s = kPi * rng.uniform();
      const auto sp = rollkin::ellipse_at_parameter(S(a), S(b), S(ang), S(s));
      REQUIRE(sp.ok());
      CAPTURE(trial, a, b, ang, s);
      // Independent reference, straight from the formulas of theory §1.
      const double ss = std::sin(s), cs = std::cos(s);
      const double kappa = a * b / std::pow(a * a * ss * ss + b * b * cs * cs, 1.5);
      Mat<double, 2> R;
      R << std::cos(ang), -std::sin(ang), std::sin(ang), std::cos(ang);
      const Vec<double, 2> x = R * Vec<double, 2>(a * cs, b * ss);
      const Vec<double, 2> N = (R * Vec<double, 2>(b * cs, a * ss)).normalized();
      const Vec<double, 2> tt(-N(1), N(0));
      const Mat<double, 2> K = -kappa * tt * tt.transpose();
      const double scale = std::max(1.0, kappa);
      CHECK(rollkin::check::near(sp.value().point, x, 4 * t, 4 * t).ok);
      CHECK(rollkin::check::near(sp.value().normal, N, 4 * t, 4 * t).ok);
      CHECK(rollkin::check::near(to_double<S, 2>(sp.value().K), K, 8 * t, 8 * t * scale).ok);
      // the curvature of the planar curve is the nonzero eigenvalue, with the minus sign
      CHECK(static_cast<double>(sp.value().K.trace()) == Catch::Approx(-kappa).epsilon(8 * t));
    }
  }

  SECTION("finite differences along the parametrised curve: N(s+h) - N(s-h) = -K (x(s+h) - x(s-h))") {
    Rng rng(2002);
    for (int trial = 0; trial < 8; ++trial) {
      const double a = 1.25 + 0.75 * rng.uniform(), b = 1.25 + 0.75 * rng.uniform();
      const double ang = kPi * rng.uniform(), s = kPi * rng.uniform();
      const auto sp = rollkin::ellipse_at_parameter(S(a), S(b), S(ang), S(s));
      REQUIRE(sp.ok());
      const Mat<double, 2> K = to_double<S, 2>(sp.value().K);
      Mat<double, 2> R;
      R << std::cos(ang), -std::sin(ang), std::sin(ang), std::cos(ang);
      auto x = [&](double u) { return Vec<double, 2>(R * Vec<double, 2>(a * std::cos(u), b * std::sin(u))); };
      auto N = [&](double u) {
        return Vec<double, 2>((R * Vec<double, 2>(b * std::cos(u), a * std::sin(u))).normalized());
      };
      double err[3];
      double h = 0.04;
      for (double& e : err) {
        const Vec<double, 2> dx = x(s + h) - x(s - h);
        e = (N(s + h) - N(s - h) + K * dx).norm() / dx.norm();
        h /= 2;
      }
      CAPTURE(trial, err[0], err[1], err[2]);
      if constexpr (std::is_same_v<S, double>) {
        CHECK(err[0] / err[1] > 3.0);
        CHECK(err[0] / err[1] < 5.0);
        CHECK(err[1] / err[2] > 3.0);
        CHECK(err[1] / err[2] < 5.0);
      }
      CHECK(err[2] < 1e-3 + 20 * t);
      // The opposite (Montana/robotics) sign is rejected by an O(1) margin.
      const Vec<double, 2> dx = x(s + 0.01) - x(s - 0.01);
      CHECK((N(s + 0.01) - N(s - 0.01) - K * dx).norm() / dx.norm() > 0.1);
    }
  }
}

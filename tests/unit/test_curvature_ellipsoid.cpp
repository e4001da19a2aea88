// curvature.hpp (2 of 2): ellipsoids (ellipses in 2D), K_body = −P M P/|M X| (theory §1):
// ellipsoid_at_normal and ellipsoid_at_point agree; the curvature equals the implicit-function
// recipe of theory §1 coded here from the gradient and Hessian of F = xᵀ R M Rᵀ x − 1 and the
// closed forms (axis points, Gaussian and mean curvature); and geometric finite differences of
// the outward normal between neighbouring surface points give δN = −K δ (computed in double
// here). Spheres, cups, planes and the ellipse parametrisation: test_curvature.cpp.

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/catch.hpp"
#include "support/curvature_helpers.hpp"
#include "support/instantiations.hpp"

using namespace curvature_test;

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE_SIG(
    "ellipsoid_at_normal and ellipsoid_at_point agree (normal -> point -> normal)",
    "[curvature][theory1][ellipsoid]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  using V = Vec<S, D>;
  using M = Mat<S, D>;
  const double t = tol<S>();
  Rng rng(3001 + static_cast<std::uint64_t>(D));
  for (int trial = 0; trial < 32; ++trial) {
    const Vec<double, D> Ad = random_semi_axes<D>(rng);
    const Mat<double, D> Rd = random_rotation<D>(rng);
    const V A = Ad.template cast<S>();
    const M R = Rd.template cast<S>();
    CAPTURE(trial);

    // normal -> point -> normal
    const Vec<double, D> Nd = random_unit<D>(rng);
    const auto sn = rollkin::ellipsoid_at_normal(A, R, Nd.template cast<S>());
    REQUIRE(sn.ok());
    const V Xb = R.transpose() * sn.value().point;
    // the point is on the surface and its gradient is parallel to the requested normal
    CHECK(std::abs(Xb.template cast<double>().cwiseQuotient(Ad).squaredNorm() - 1.0) < 10 * t);
    CHECK(rollkin::check::near(Rd * body_normal<D>(Ad, Xb.template cast<double>()), Nd, 10 * t,
                                 10 * t)
              .ok);
    CHECK(rollkin::check::near(sn.value().normal, Nd, 10 * t, 10 * t).ok);
    const auto sp = rollkin::ellipsoid_at_point(A, R, Xb);
    REQUIRE(sp.ok());
    CHECK(rollkin::check::near(sp.value().point, sn.value().point, 10 * t, 10 * t).ok);
    CHECK(rollkin::check::near(sp.value().normal, sn.value().normal, 10 * t, 10 * t).ok);
    CHECK(rollkin::check::near(sp.value().K, sn.value().K, 100 * t, 100 * t).ok);

    // point -> normal -> point
    const Vec<double, D> X2 = random_body_surface_point<D>(Ad, rng);
    const auto sp2 = rollkin::ellipsoid_at_point(A, R, X2.template cast<S>());
    REQUIRE(sp2.ok());
    CHECK(rollkin::check::near(sp2.value().point, Rd * X2, 10 * t, 10 * t).ok);
    CHECK(
        rollkin::check::near(sp2.value().normal, Rd * body_normal<D>(Ad, X2), 10 * t, 10 * t).ok);
    const auto sn2 = rollkin::ellipsoid_at_normal(A, R, sp2.value().normal);
    REQUIRE(sn2.ok());
    CHECK(rollkin::check::near(sn2.value().point, Rd * X2, 100 * t, 100 * t).ok);
    CHECK(rollkin::check::near(sn2.value().K, sp2.value().K, 1000 * t, 1000 * t).ok);
  }

  SECTION("statuses") {
    const V A = V::Constant(S(1));
    const M R = M::Identity();
    CHECK(rollkin::ellipsoid_at_normal(V(-A), R, V::Unit(0)).status() ==
          rollkin::Status::invalid_size);
    CHECK(rollkin::ellipsoid_at_normal(A, R, V::Zero()).status() == rollkin::Status::zero_normal);
    CHECK(rollkin::ellipsoid_at_normal(A, R, V(S(2) * V::Unit(0))).status() ==
          rollkin::Status::non_unit_normal);
    CHECK(rollkin::ellipsoid_at_point(A, R, V(S(2) * V::Unit(0))).status() ==
          rollkin::Status::point_not_on_surface);
    CHECK(rollkin::ellipsoid_at_point(A, R, V::Constant(std::numeric_limits<S>::quiet_NaN()))
              .status() == rollkin::Status::non_finite_input);
  }
}

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE_SIG(
    "ellipsoid curvature = implicit recipe of F = x^T R M R^T x - 1 and closed forms",
    "[curvature][theory1][ellipsoid]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  using V = Vec<S, D>;
  using M = Mat<S, D>;
  const double t = tol<S>();

  SECTION("axis points: principal curvatures A_i / A_j^2") {
    // 2D A = (2, 1) at (2, 0): K_body = diag(0, -2). 3D A = (2, 1, 0.5) at (2, 0, 0):
    // K_body = diag(0, -2, -8); at (0, 0, 0.5): diag(-1/8, -1/2, 0).
    Rng rng(4001);
    const Mat<double, D> Rd = random_rotation<D>(rng);
    Vec<double, D> A;
    if constexpr (D == 2)
      A << 2, 1;
    else
      A << 2, 1, 0.5;
    const auto s1 = rollkin::ellipsoid_at_point(A.template cast<S>(), Rd.template cast<S>(),
                                                V(S(2) * V::Unit(0)));
    REQUIRE(s1.ok());
    Vec<double, D> k1;
    if constexpr (D == 2)
      k1 << 0, -2;
    else
      k1 << 0, -2, -8;
    const Mat<double, D> K1 = Rd * k1.asDiagonal() * Rd.transpose();
    CHECK(rollkin::check::near(to_double<S, D>(s1.value().K), K1, 10 * t, 10 * t * 8).ok);
    CHECK(rollkin::check::near(s1.value().normal, Rd.col(0), t, t).ok);
    if constexpr (D == 3) {
      const auto s2 = rollkin::ellipsoid_at_point(A.template cast<S>(), Rd.template cast<S>(),
                                                  V(S(0.5) * V::Unit(2)));
      REQUIRE(s2.ok());
      const Mat<double, 3> K2 = Rd * Vec<double, 3>(-0.125, -0.5, 0).asDiagonal() * Rd.transpose();
      CHECK(rollkin::check::near(to_double<S, D>(s2.value().K), K2, 10 * t, 10 * t).ok);
    }
  }

  SECTION("equal semi-axes reproduce the sphere") {
    Rng rng(4002);
    const double rho = 1.7;
    const Mat<double, D> Rd = random_rotation<D>(rng);
    const Vec<double, D> N = random_unit<D>(rng);
    const auto sp = rollkin::ellipsoid_at_normal(V::Constant(S(rho)), Rd.template cast<S>(),
                                                 N.template cast<S>());
    REQUIRE(sp.ok());
    CHECK(rollkin::check::near(sp.value().point, rho * N, 10 * t, 10 * t).ok);
    CHECK(rollkin::check::near(
              sp.value().K, rollkin::sphere_curvature(S(rho), N.template cast<S>()), 10 * t, 10 * t)
              .ok);
  }

  SECTION("random orientations: implicit recipe, Gaussian/mean curvature, properties") {
    Rng rng(4003 + static_cast<std::uint64_t>(D));
    for (int trial = 0; trial < 48; ++trial) {
      const Vec<double, D> Ad = random_semi_axes<D>(rng);
      const Mat<double, D> Rd = random_rotation<D>(rng);
      const Vec<double, D> Xb = random_body_surface_point<D>(Ad, rng);
      const auto sp = rollkin::ellipsoid_at_point(Ad.template cast<S>(), Rd.template cast<S>(),
                                                  Xb.template cast<S>());
      REQUIRE(sp.ok());
      CAPTURE(trial);
      const Mat<double, D> K = to_double<S, D>(sp.value().K);
      const Vec<double, D> N = sp.value().normal.template cast<double>();
      const double scale = K.norm();

      // implicit recipe (library) on F, coded here in global axes: grad 2 G x, Hessian 2 G,
      // G = R diag(A^-2) R^T; scaling F by 3 must not change K.
      const Mat<double, D> G =
          Rd * Ad.cwiseProduct(Ad).cwiseInverse().asDiagonal() * Rd.transpose();
      const Vec<double, D> x = Rd * Xb;
      for (const double f : {1.0, 3.0}) {
        const auto Ki = rollkin::implicit_surface_curvature(V((2 * f * G * x).template cast<S>()),
                                                            M((2 * f * G).template cast<S>()));
        REQUIRE(Ki.ok());
        CHECK(rollkin::check::near(Ki.value(), sp.value().K, 100 * t, 100 * t * scale).ok);
      }
      // the same recipe written out here in double
      {
        const Vec<double, D> g = 2 * G * x;
        const Vec<double, D> Ng = g.normalized();
        const Mat<double, D> P = Mat<double, D>::Identity() - Ng * Ng.transpose();
        const Mat<double, D> Kref = -P * (2 * G) * P / g.norm();
        CHECK(rollkin::check::near(K, Kref, 100 * t, 100 * t * scale).ok);
        CHECK(rollkin::check::near(N, Ng, 10 * t, 10 * t).ok);
      }

      // closed-form invariants in body coordinates (independent of orientation)
      const double q = Xb.cwiseQuotient(Ad.cwiseProduct(Ad)).squaredNorm();  // sum x_i^2 / A_i^4
      const double prodA2 = Ad.cwiseProduct(Ad).prod();
      if constexpr (D == 2) {
        const double kappa = 1.0 / (prodA2 * std::pow(q, 1.5));
        CHECK(K.trace() == Catch::Approx(-kappa).epsilon(100 * t));
      } else {
        const double gauss = 1.0 / (prodA2 * q * q);
        const double twoH = (Xb.squaredNorm() - Ad.squaredNorm()) / (prodA2 * std::pow(q, 1.5));
        const auto T = rollkin::tangent_basis(N).matrix;
        const Mat<double, 2> Kt = T.transpose() * K * T;
        CHECK(Kt.determinant() == Catch::Approx(gauss).epsilon(1000 * t));
        CHECK(K.trace() == Catch::Approx(twoH).epsilon(100 * t));
      }

      // symmetric, K N = 0, negative semidefinite with D-1 strictly negative eigenvalues
      CHECK((K - K.transpose()).norm() <= 10 * t * scale);
      CHECK((K * N).norm() <= 100 * t * scale);
      Eigen::SelfAdjointEigenSolver<Mat<double, D>> es(K);
      const Vec<double, D> ev = es.eigenvalues();  // ascending
      CHECK(std::abs(ev(D - 1)) <= 100 * t * scale);
      CHECK(std::abs(std::abs(es.eigenvectors().col(D - 1).dot(N)) - 1.0) < 1000 * t);
      for (int i = 0; i < D - 1; ++i) CHECK(ev(i) < -0.05);
    }
  }
}

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE_SIG("finite differences over an ellipsoid: delta N = -K delta of theory 1",
                       "[curvature][theory1][finite-difference]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  // Neighbouring surface points x(h) = proj(X + h T) and their outward normals are computed
  // here, in double, from the implicit function only; the library's K (in S) must predict the
  // normal change: N(x(h)) − N(x(0)) = −K (x(h) − x(0)) + O(h²) (one-sided, error/|Δx| = O(h))
  // and N(x(h)) − N(x(−h)) = −K (x(h) − x(−h)) + O(h³) (central, error/|Δx| = O(h²)).
  const double t = tol<S>();
  Rng rng(5001 + static_cast<std::uint64_t>(D));
  for (int trial = 0; trial < 16; ++trial) {
    const Vec<double, D> A = random_semi_axes<D>(rng);
    const Mat<double, D> R = random_rotation<D>(rng);
    const Vec<double, D> X = random_body_surface_point<D>(A, rng);
    const auto sp = rollkin::ellipsoid_at_point(A.template cast<S>(), R.template cast<S>(),
                                                X.template cast<S>());
    REQUIRE(sp.ok());
    const Mat<double, D> K = to_double<S, D>(sp.value().K);
    const Vec<double, D> N0 = R * body_normal<D>(A, X);
    // random unit tangent at X (body frame)
    const Vec<double, D> Nb = body_normal<D>(A, X);
    Vec<double, D> T = random_unit<D>(rng);
    T = (T - T.dot(Nb) * Nb).normalized();

    auto point = [&](double h) { return Vec<double, D>(R * project_to_surface<D>(A, X + h * T)); };
    auto normal = [&](double h) {
      return Vec<double, D>(R * body_normal<D>(A, project_to_surface<D>(A, X + h * T)));
    };
    double one[3], central[3];
    double h = 0.02;
    for (int k = 0; k < 3; ++k, h /= 2) {
      const Vec<double, D> dx1 = point(h) - point(0);
      one[k] = (normal(h) - N0 + K * dx1).norm() / dx1.norm();
      const Vec<double, D> dx2 = point(h) - point(-h);
      central[k] = (normal(h) - normal(-h) + K * dx2).norm() / dx2.norm();
    }
    CAPTURE(trial, one[0], one[1], one[2], central[0], central[1], central[2]);
    // one-sided: first order
    CHECK(one[0] / one[1] > 1.6);
    CHECK(one[0] / one[1] < 2.4);
    CHECK(one[1] / one[2] > 1.6);
    CHECK(one[1] / one[2] < 2.4);
    // central: second order (the float K is accurate to ~1e-6, well below 1e-4 h^2-errors)
    if constexpr (std::is_same_v<S, double>) {
      CHECK(central[0] / central[1] > 3.0);
      CHECK(central[0] / central[1] < 5.0);
      CHECK(central[1] / central[2] > 3.0);
      CHECK(central[1] / central[2] < 5.0);
    }
    CHECK(central[2] < 1e-3 + 20 * t * K.norm());
    CHECK(one[2] < 2e-2);
    // The opposite sign (robotics / Montana convention, +K) is rejected by an O(1) margin:
    const Vec<double, D> dx = point(0.005) - point(-0.005);
    CHECK((normal(0.005) - normal(-0.005) - K * dx).norm() / dx.norm() > 0.1);

    // Body q sees the contact normal n = −(its own outward normal): δn = +K^q δ (theory §1).
    const Vec<double, D> n_plus = -normal(0.005), n_minus = -normal(-0.005);
    CHECK((n_plus - n_minus - K * dx).norm() / dx.norm() < 1e-3 + 20 * t * K.norm());
  }
}

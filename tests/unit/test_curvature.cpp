// Curvature helpers of include/rollkin/curvature.hpp in the sign convention of spec §1:
// K = −S (minus the shape operator w.r.t. the body's own outward normal), so that moving over
// the surface by a tangent δ changes the outward normal by δN = −K δ; K symmetric, K N = 0,
// negative semidefinite for convex bodies. Sphere −P/ρ, cup +P/ρ, plane 0; ellipse
// κ = ab/(a² sin²s + b² cos²s)^{3/2}, K = −κ t tᵀ; ellipsoid K_body = −P M P/|M X|.
//
// Every expected value is computed independently of the library: closed forms (axis points,
// Gaussian and mean curvature of an ellipsoid), the implicit-function recipe of spec §1 coded
// here from the gradient and Hessian of F = xᵀ R M Rᵀ x − 1, and geometric finite differences
// of the outward normal between neighbouring surface points (computed in double here).

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/catch.hpp"

namespace {
namespace curvature_test {

using rollkin::Mat;
using rollkin::Vec;
using Rng = rollkin::testing::detail::Random;

constexpr double kPi = 3.14159265358979323846;

template <class S>
double tol() {
  return rollkin::testing::default_tolerance<S>();
}

/// Seeded random rotation (2D: angle in [−π, π); 3D: normalised random quaternion).
template <int D>
Mat<double, D> random_rotation(Rng& rng) {
  if constexpr (D == 2) {
    const double a = kPi * rng.uniform();
    Mat<double, 2> R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return R;
  } else {
    Eigen::Quaterniond q(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
    q.normalize();
    return q.toRotationMatrix();
  }
}

/// Unequal semi-axes in [0.5, 2).
template <int D>
Vec<double, D> random_semi_axes(Rng& rng) {
  Vec<double, D> A;
  for (int i = 0; i < D; ++i) A(i) = 1.25 + 0.75 * rng.uniform();
  return A;
}

template <int D>
Vec<double, D> random_unit(Rng& rng) {
  Vec<double, D> v;
  do {
    v = rng.vector<Vec<double, D>>();
  } while (v.norm() < 0.1);
  return v.normalized();
}

/// A body-frame point of the ellipsoid xᵀ diag(A⁻²) x = 1 (radial projection of a random
/// direction; independent of the normal → point formula of the library).
template <int D>
Vec<double, D> random_body_surface_point(const Vec<double, D>& A, Rng& rng) {
  const Vec<double, D> u = random_unit<D>(rng);
  return u / std::sqrt(u.cwiseQuotient(A).squaredNorm());
}

/// Outward unit normal of the ellipsoid at a body-frame surface point: unit(∇F), F = xᵀMx − 1.
template <int D>
Vec<double, D> body_normal(const Vec<double, D>& A, const Vec<double, D>& X) {
  return X.cwiseQuotient(A.cwiseProduct(A)).normalized();
}

/// Radial projection onto the ellipsoid surface (body frame).
template <int D>
Vec<double, D> project_to_surface(const Vec<double, D>& A, const Vec<double, D>& Y) {
  return Y / std::sqrt(Y.cwiseQuotient(A).squaredNorm());
}

template <class S, int D>
Mat<double, D> to_double(const Mat<S, D>& m) {
  return m.template cast<double>();
}

}  // namespace curvature_test
}  // namespace

using namespace curvature_test;

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE_SIG("sphere, cup and plane curvature follow the sign convention of spec 1",
                       "[curvature][spec1]", ((typename S, int D), S, D), (float, 2), (float, 3),
                       (double, 2), (double, 3)) {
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
      CHECK(rollkin::testing::near(K, K.transpose(), t, t / rho).ok);
      CHECK(rollkin::testing::near(V(K * N), V::Zero(), t, t / rho).ok);
      CHECK(rollkin::testing::near(K, Kneg, t, t / rho).ok);
      CHECK(rollkin::testing::near(C, M(-K), t, t / rho).ok);
      const auto T = rollkin::tangent_basis(N).matrix;
      for (int k = 0; k < D - 1; ++k) {
        const V tk = T.col(k);
        CHECK(rollkin::testing::near(V(K * tk), V(-tk / S(rho)), t, t / rho).ok);
        CHECK(rollkin::testing::near(V(C * tk), V(tk / S(rho)), t, t / rho).ok);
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
      CHECK(rollkin::testing::near(K.value(), rollkin::cup_curvature(S(rho), N), t, t).ok);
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
                   "[curvature][spec1][2d]", float, double) {
  using S = TestType;
  using V = Vec<S, 2>;
  using M = Mat<S, 2>;
  const double t = tol<S>();

  SECTION("closed form at the vertices of a = 2, b = 1") {
    // s = 0: point (2, 0), normal e1, kappa = a/b^2 = 2; s = pi/2: point (0, 1), kappa = b/a^2.
    const auto v0 = rollkin::ellipse_at_parameter(S(2), S(1), S(0), S(0));
    REQUIRE(v0.ok());
    CHECK(rollkin::testing::near(v0.value().point, V(S(2), S(0)), t, t).ok);
    CHECK(rollkin::testing::near(v0.value().normal, V(S(1), S(0)), t, t).ok);
    M K0;
    K0 << S(0), S(0), S(0), S(-2);
    CHECK(rollkin::testing::near(v0.value().K, K0, t, t).ok);

    const auto v1 = rollkin::ellipse_at_parameter(S(2), S(1), S(0), S(kPi / 2));
    REQUIRE(v1.ok());
    CHECK(rollkin::testing::near(v1.value().point, V(S(0), S(1)), t, t).ok);
    M K1;
    K1 << S(-0.25), S(0), S(0), S(0);
    CHECK(rollkin::testing::near(v1.value().K, K1, t, t).ok);

    // rotated by 90 degrees: the vertex (2, 0) moves to (0, 2), tangent along -e1
    const auto v2 = rollkin::ellipse_at_parameter(S(2), S(1), S(kPi / 2), S(0));
    REQUIRE(v2.ok());
    CHECK(rollkin::testing::near(v2.value().point, V(S(0), S(2)), t, t).ok);
    CHECK(rollkin::testing::near(v2.value().normal, V(S(0), S(1)), t, t).ok);
    M K2;
    K2 << S(-2), S(0), S(0), S(0);
    CHECK(rollkin::testing::near(v2.value().K, K2, t, t).ok);
  }

  SECTION("random ellipses, angles and parameters") {
    Rng rng(2001);
    for (int trial = 0; trial < 64; ++trial) {
      const double a = 1.25 + 0.75 * rng.uniform(), b = 1.25 + 0.75 * rng.uniform();
      const double ang = kPi * rng.uniform(), s = kPi * rng.uniform();
      const auto sp = rollkin::ellipse_at_parameter(S(a), S(b), S(ang), S(s));
      REQUIRE(sp.ok());
      CAPTURE(trial, a, b, ang, s);
      // Independent reference, straight from the spec formulas.
      const double ss = std::sin(s), cs = std::cos(s);
      const double kappa = a * b / std::pow(a * a * ss * ss + b * b * cs * cs, 1.5);
      Mat<double, 2> R;
      R << std::cos(ang), -std::sin(ang), std::sin(ang), std::cos(ang);
      const Vec<double, 2> x = R * Vec<double, 2>(a * cs, b * ss);
      const Vec<double, 2> N = (R * Vec<double, 2>(b * cs, a * ss)).normalized();
      const Vec<double, 2> tt(-N(1), N(0));
      const Mat<double, 2> K = -kappa * tt * tt.transpose();
      const double scale = std::max(1.0, kappa);
      CHECK(rollkin::testing::near(sp.value().point, x, 4 * t, 4 * t).ok);
      CHECK(rollkin::testing::near(sp.value().normal, N, 4 * t, 4 * t).ok);
      CHECK(rollkin::testing::near(to_double<S, 2>(sp.value().K), K, 8 * t, 8 * t * scale).ok);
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

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE_SIG("ellipsoid_at_normal and ellipsoid_at_point agree (normal -> point -> normal)",
                       "[curvature][spec1][ellipsoid]", ((typename S, int D), S, D), (float, 2),
                       (float, 3), (double, 2), (double, 3)) {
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
    CHECK(rollkin::testing::near(Rd * body_normal<D>(Ad, Xb.template cast<double>()), Nd, 10 * t, 10 * t).ok);
    CHECK(rollkin::testing::near(sn.value().normal, Nd, 10 * t, 10 * t).ok);
    const auto sp = rollkin::ellipsoid_at_point(A, R, Xb);
    REQUIRE(sp.ok());
    CHECK(rollkin::testing::near(sp.value().point, sn.value().point, 10 * t, 10 * t).ok);
    CHECK(rollkin::testing::near(sp.value().normal, sn.value().normal, 10 * t, 10 * t).ok);
    CHECK(rollkin::testing::near(sp.value().K, sn.value().K, 100 * t, 100 * t).ok);

    // point -> normal -> point
    const Vec<double, D> X2 = random_body_surface_point<D>(Ad, rng);
    const auto sp2 = rollkin::ellipsoid_at_point(A, R, X2.template cast<S>());
    REQUIRE(sp2.ok());
    CHECK(rollkin::testing::near(sp2.value().point, Rd * X2, 10 * t, 10 * t).ok);
    CHECK(rollkin::testing::near(sp2.value().normal, Rd * body_normal<D>(Ad, X2), 10 * t, 10 * t).ok);
    const auto sn2 = rollkin::ellipsoid_at_normal(A, R, sp2.value().normal);
    REQUIRE(sn2.ok());
    CHECK(rollkin::testing::near(sn2.value().point, Rd * X2, 100 * t, 100 * t).ok);
    CHECK(rollkin::testing::near(sn2.value().K, sp2.value().K, 1000 * t, 1000 * t).ok);
  }

  SECTION("statuses") {
    const V A = V::Constant(S(1));
    const M R = M::Identity();
    CHECK(rollkin::ellipsoid_at_normal(V(-A), R, V::Unit(0)).status() == rollkin::Status::invalid_size);
    CHECK(rollkin::ellipsoid_at_normal(A, R, V::Zero()).status() == rollkin::Status::zero_normal);
    CHECK(rollkin::ellipsoid_at_normal(A, R, V(S(2) * V::Unit(0))).status() ==
          rollkin::Status::non_unit_normal);
    CHECK(rollkin::ellipsoid_at_point(A, R, V(S(2) * V::Unit(0))).status() ==
          rollkin::Status::point_not_on_surface);
    CHECK(rollkin::ellipsoid_at_point(A, R, V::Constant(std::numeric_limits<S>::quiet_NaN())).status() ==
          rollkin::Status::non_finite_input);
  }
}

// ---------------------------------------------------------------------------------------------
TEMPLATE_TEST_CASE_SIG("ellipsoid curvature = implicit recipe of F = x^T R M R^T x - 1 and closed forms",
                       "[curvature][spec1][ellipsoid]", ((typename S, int D), S, D), (float, 2),
                       (float, 3), (double, 2), (double, 3)) {
  using V = Vec<S, D>;
  using M = Mat<S, D>;
  const double t = tol<S>();

  SECTION("axis points: principal curvatures A_i / A_j^2") {
    // 2D A = (2, 1) at (2, 0): K_body = diag(0, -2). 3D A = (2, 1, 0.5) at (2, 0, 0):
    // K_body = diag(0, -2, -8); at (0, 0, 0.5): diag(-1/8, -1/2, 0).
    Rng rng(4001);
    const Mat<double, D> Rd = random_rotation<D>(rng);
    Vec<double, D> A;
    if constexpr (D == 2) A << 2, 1; else A << 2, 1, 0.5;
    const auto s1 = rollkin::ellipsoid_at_point(A.template cast<S>(), Rd.template cast<S>(),
                                                V(S(2) * V::Unit(0)));
    REQUIRE(s1.ok());
    Vec<double, D> k1;
    if constexpr (D == 2) k1 << 0, -2; else k1 << 0, -2, -8;
    const Mat<double, D> K1 = Rd * k1.asDiagonal() * Rd.transpose();
    CHECK(rollkin::testing::near(to_double<S, D>(s1.value().K), K1, 10 * t, 10 * t * 8).ok);
    CHECK(rollkin::testing::near(s1.value().normal, Rd.col(0), t, t).ok);
    if constexpr (D == 3) {
      const auto s2 = rollkin::ellipsoid_at_point(A.template cast<S>(), Rd.template cast<S>(),
                                                  V(S(0.5) * V::Unit(2)));
      REQUIRE(s2.ok());
      const Mat<double, 3> K2 = Rd * Vec<double, 3>(-0.125, -0.5, 0).asDiagonal() * Rd.transpose();
      CHECK(rollkin::testing::near(to_double<S, D>(s2.value().K), K2, 10 * t, 10 * t).ok);
    }
  }

  SECTION("equal semi-axes reproduce the sphere") {
    Rng rng(4002);
    const double rho = 1.7;
    const Mat<double, D> Rd = random_rotation<D>(rng);
    const Vec<double, D> N = random_unit<D>(rng);
    const auto sp = rollkin::ellipsoid_at_normal(V::Constant(S(rho)), Rd.template cast<S>(), N.template cast<S>());
    REQUIRE(sp.ok());
    CHECK(rollkin::testing::near(sp.value().point, rho * N, 10 * t, 10 * t).ok);
    CHECK(rollkin::testing::near(sp.value().K, rollkin::sphere_curvature(S(rho), N.template cast<S>()),
                                 10 * t, 10 * t).ok);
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
      const Mat<double, D> G = Rd * Ad.cwiseProduct(Ad).cwiseInverse().asDiagonal() * Rd.transpose();
      const Vec<double, D> x = Rd * Xb;
      for (const double f : {1.0, 3.0}) {
        const auto Ki = rollkin::implicit_surface_curvature(V((2 * f * G * x).template cast<S>()),
                                                            M((2 * f * G).template cast<S>()));
        REQUIRE(Ki.ok());
        CHECK(rollkin::testing::near(Ki.value(), sp.value().K, 100 * t, 100 * t * scale).ok);
      }
      // the same recipe written out here in double
      {
        const Vec<double, D> g = 2 * G * x;
        const Vec<double, D> Ng = g.normalized();
        const Mat<double, D> P = Mat<double, D>::Identity() - Ng * Ng.transpose();
        const Mat<double, D> Kref = -P * (2 * G) * P / g.norm();
        CHECK(rollkin::testing::near(K, Kref, 100 * t, 100 * t * scale).ok);
        CHECK(rollkin::testing::near(N, Ng, 10 * t, 10 * t).ok);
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
TEMPLATE_TEST_CASE_SIG("finite differences over an ellipsoid: delta N = -K delta (spec 1)",
                       "[curvature][spec1][finite-difference]", ((typename S, int D), S, D),
                       (float, 2), (float, 3), (double, 2), (double, 3)) {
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
    const auto sp = rollkin::ellipsoid_at_point(A.template cast<S>(), R.template cast<S>(), X.template cast<S>());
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

    // Body q sees the contact normal n = −(its own outward normal): δn = +K^q δ (spec §1).
    const Vec<double, D> n_plus = -normal(0.005), n_minus = -normal(-0.005);
    CHECK((n_plus - n_minus - K * dx).norm() / dx.norm() < 1e-3 + 20 * t * K.norm());
  }
}

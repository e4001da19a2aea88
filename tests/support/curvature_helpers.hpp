#pragma once
// Helpers of the curvature tests (test_curvature.cpp, test_curvature_ellipsoid.cpp), written
// independently of the library: seeded rotations, semi-axes, unit vectors and surface points
// and normals of an ellipsoid xᵀ diag(A⁻²) x = 1 in its body frame. Anonymous namespace:
// internal linkage in each test TU.
#include <Eigen/Geometry>
#include <cmath>
#include <rollkin/testing.hpp>

namespace {
namespace curvature_test {

using rollkin::Mat;
using rollkin::Vec;
using Rng = rollkin::check::Random;

constexpr double kPi = 3.14159265358979323846;

template <class S>
double tol() {
  return rollkin::check::default_tolerance<S>();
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

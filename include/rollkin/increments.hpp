#pragma once
/// @file increments.hpp
/// @brief Finite DEM increments (theory §10): the rotation increment
/// between two orientations by the log map. For second-order accuracy over a step, evaluate
/// the geometry (x^c, n, K, lever arms) at mid-step and feed the motion `[Δx^p, Δx^q, Δθ^p,
/// Δθ^q]` with `Δθ = rotation_increment(R_k, R_{k+1})` (2D: `angle_increment`).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "config.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief The spatial rotation vector `log(R1 R0ᵀ)` (angle × unit axis, angle in [0, π]) that
/// takes orientation R0 to R1. @pre R0, R1 rotation matrices.
template <class E1, class E2>
Vec<typename E1::Scalar, 3> rotation_increment(const Eigen::MatrixBase<E1>& R0,
                                               const Eigen::MatrixBase<E2>& R1) {
  using S = typename E1::Scalar;
  const Mat<S, 3> dR = R1 * R0.transpose();
  const Eigen::AngleAxis<S> aa(dR);
  return aa.angle() * aa.axis();
}

/// @brief 2D: the angle increment from angle0 to angle1, wrapped to (−π, π].
template <class Scalar>
Scalar angle_increment(const Scalar& angle0, const Scalar& angle1) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const Scalar d = angle1 - angle0;
  return atan2(sin(d), cos(d));
}

ROLLKIN_END_NAMESPACE

#pragma once
// The driver's Eigen types in Dim = 2 or 3 dimensions, and the inlining hints of its hot loop.
#include <Eigen/Core>

namespace dem {

/// A point or vector.
template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;
/// A matrix (the cell, its rate, the stress).
template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;
/// A rotation, spin or torque: a scalar (about e3) in 2D, a vector in 3D.
template <int Dim>
using Rot = Eigen::Matrix<double, Dim == 2 ? 1 : 3, 1>;

}  // namespace dem

/// Forces inlining of the small functions called from the force loop.
#if defined(__GNUC__)
#define DEM_INLINE inline __attribute__((always_inline))
#define DEM_LAMBDA_INLINE __attribute__((always_inline))  ///< after a lambda's parameters
#else
#define DEM_INLINE inline
#define DEM_LAMBDA_INLINE
#endif

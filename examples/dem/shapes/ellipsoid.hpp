#pragma once
// An ellipse (2D) or ellipsoid (3D) with its pose, and what the contact solver needs of it: the
// support function h(n), the surface point whose outward normal is n, and the tensor of the
// principal radii of curvature there (docs/shapes-details.md). Mass and body-frame inertia for the
// rigid-body integrator (rigid_body.hpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <rollkin/curvature.hpp>

#include "../types.hpp"

namespace dem::shapes {

/// An ellipse (Dim = 2) or ellipsoid (Dim = 3): `(X/A)·(X/A) ≤ 1` in the body frame,
/// `x = centre + R X` in global axes.
template <int Dim>
struct Ellipsoid {
  using Point = Vec<Dim>;
  Vec<Dim> centre = Vec<Dim>::Zero();
  Mat<Dim> R = Mat<Dim>::Identity();      ///< body → global; its columns are the principal axes
  Vec<Dim> semi_axes = Vec<Dim>::Ones();  ///< A, in the body frame

  /// The radius of the smallest centred sphere (disk) holding the body: max A_i.
  double bounding_radius() const { return semi_axes.maxCoeff(); }
  /// `B = R diag(A²) Rᵀ`: the support function is `h(n) = √(nᵀ B n)`.
  Mat<Dim> support_matrix() const {
    return R * semi_axes.cwiseProduct(semi_axes).asDiagonal() * R.transpose();
  }
};

/// Semi-axes finite and positive, centre finite, R a proper rotation to 1e-9 (every entry of
/// RᵀR − I within 1e-9, det R > 0; a NaN or Inf in R fails that test). Written out entry by
/// entry: the solver checks both bodies of every pair, and Eigen's `RᵀR` and `determinant()`
/// cost several times as much.
template <int Dim>
bool valid(const Ellipsoid<Dim>& e) {
  double nonfinite = 0;  // x − x is 0 for a finite x and NaN for ±Inf or NaN
  for (int i = 0; i < Dim; ++i)
    nonfinite += (e.centre(i) - e.centre(i)) + (e.semi_axes(i) - e.semi_axes(i));
  if (!(nonfinite == 0)) return false;
  for (int i = 0; i < Dim; ++i)
    if (!(e.semi_axes(i) > 0.0)) return false;
  for (int i = 0; i < Dim; ++i)
    for (int j = i; j < Dim; ++j) {
      double d = i == j ? -1.0 : 0.0;
      for (int k = 0; k < Dim; ++k) d += e.R(k, i) * e.R(k, j);
      if (!(std::abs(d) <= 1e-9)) return false;
    }
  double det;
  if constexpr (Dim == 2) {
    det = e.R(0, 0) * e.R(1, 1) - e.R(0, 1) * e.R(1, 0);
  } else {
    det = e.R.col(0).cross(e.R.col(1)).dot(e.R.col(2));
  }
  return det > 0.0;
}

/// The support of a body in the unit direction n: `h = √(nᵀ B n)`, the surface point whose
/// outward normal is n, `offset = B n / h` (= ∇h, relative to the centre), and
/// `radii = ∇²h = (B − offset offsetᵀ)/h`, the principal radii of curvature there on the
/// tangent plane (radii n = 0): the pseudo-inverse of −K, K the library's curvature tensor.
template <int Dim>
struct Support {
  double h;
  Vec<Dim> offset;
  Mat<Dim> radii;
};

template <int Dim>
Support<Dim> support(const Mat<Dim>& B, const Vec<Dim>& n) {
  const Vec<Dim> Bn = B * n;
  const double h = std::sqrt(n.dot(Bn));
  const Vec<Dim> s = Bn / h;
  return {h, s, (B - s * s.transpose()) / h};
}

/// The curvature tensor K (theory §1) at the point of `e` whose outward unit normal is `n`:
/// `rollkin::ellipsoid_at_normal(e.semi_axes, e.R, n).value().K` bitwise (its arithmetic,
/// `detail::ellipsoid_point_at_normal`; a test), without its input checks, which `valid(e)` and a unit n already passed. A finite
/// input can still overflow: the caller checks that K is finite.
template <int Dim>
Mat<Dim> curvature_at_normal(const Ellipsoid<Dim>& e, const Vec<Dim>& n) {
  return rollkin::detail::ellipsoid_point_at_normal<double, Dim>(e.semi_axes, e.R, n).K;
}

/// Area (2D) or volume (3D) of the body: π a b, 4/3 π a b c.
template <int Dim>
double measure(const Vec<Dim>& A) {
  constexpr double pi = 3.14159265358979323846;
  return Dim == 2 ? pi * A.prod() : 4.0 / 3.0 * pi * A.prod();
}

/// Principal moments of inertia in the body frame for a uniform body of the given mass:
/// 3D `m/5 (A₂² + A₃², A₁² + A₃², A₁² + A₂²)`; 2D (a lamina, about e3) `m (a² + b²)/4`.
template <int Dim>
Rot<Dim> principal_inertia(double mass, const Vec<Dim>& A) {
  const Vec<Dim> A2 = A.cwiseProduct(A);
  if constexpr (Dim == 2) {
    return Rot<2>::Constant(mass * (A2(0) + A2(1)) / 4.0);
  } else {
    return Rot<3>(A2(1) + A2(2), A2(0) + A2(2), A2(0) + A2(1)) * (mass / 5.0);
  }
}

}  // namespace dem::shapes

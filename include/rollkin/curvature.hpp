#pragma once
/// @file curvature.hpp
/// @brief Curvature tensors in the library's sign convention (theory §1): `K = −S`, minus the
/// shape operator w.r.t. the body's own outward normal; negative semidefinite for convex
/// bodies, `K N = 0`, symmetric. Global axes. Works for Dim = 2 (curves) and 3 (surfaces).
///
/// Each body's K is computed with its own outward normal: for q that is −n. (Robotics/Montana
/// curvature forms are positive for convex bodies: flip their sign before use, theory §1.)
///
/// The checked helpers also check what they return: finite input whose result overflows
/// (semi-axes or gradients near the limits of Scalar) gives `non_finite_result` and the same
/// finite fallback as a bad input.

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "detail/checks.hpp"
#include "config.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief A point of a body's surface with its outward unit normal and curvature tensor.
template <class Scalar, int Dim>
struct SurfacePoint {
  Vec<Scalar, Dim> point;   ///< relative to the body's centre, global axes
  Vec<Scalar, Dim> normal;  ///< outward unit normal, global axes
  Mat<Scalar, Dim> K;       ///< curvature tensor (theory §1 sign)
};

/// @brief Sphere or disk of radius ρ: `K = −P/ρ`, `P = I − N Nᵀ` (2D: `−(1/ρ) t tᵀ`).
/// Independent of the sign of N. @pre ρ > 0 and finite; otherwise every entry is NaN, which
/// `make_contact` reports as `non_finite_input`. Always inlined: it is called per contact
/// beside `Contact::unchecked`, and out of line it cost ~49 instructions a call (double 3D).
template <class Derived>
ROLLKIN_INLINE Mat<typename Derived::Scalar, Derived::RowsAtCompileTime> sphere_curvature(
    const typename Derived::Scalar& radius, const Eigen::MatrixBase<Derived>& N) {
  using S = typename Derived::Scalar;
  constexpr int D = Derived::RowsAtCompileTime;
  detail::check_dim<D>();
  using M = Mat<S, D>;
  if (!(radius > S(0)) || !detail::is_finite(radius))
    return M::Constant(S(std::numeric_limits<double>::quiet_NaN()));
  const Vec<S, D> n = N;  // a local copy: N may be a Map, which the result could alias
  return (n * n.transpose() - M::Identity()) * (S(1) / radius);
}

/// @brief Concave spherical cup (or circular hole) of radius ρ: `K = +P/ρ`. @pre as
/// `sphere_curvature`.
template <class Derived>
Mat<typename Derived::Scalar, Derived::RowsAtCompileTime> cup_curvature(
    const typename Derived::Scalar& radius, const Eigen::MatrixBase<Derived>& N) {
  return -sphere_curvature(radius, N);
}

/// @brief A plane (or straight edge): `K = 0`.
template <class Scalar, int Dim>
Mat<Scalar, Dim> plane_curvature() {
  detail::check_dim<Dim>();
  return Mat<Scalar, Dim>::Zero();
}

/// @brief General implicit body `F(x) ≤ 0` inside, F increasing outward (theory §1):
/// `N = ∇F/|∇F|`, `K = −P_N ∇²F P_N / |∇F|`.
/// @return `invalid_size` for a zero gradient, `non_finite_input` for NaN/Inf, or
/// `non_finite_result` when finite input overflows (K = 0 for all three).
template <class E1, class E2>
Checked<Mat<typename E1::Scalar, E1::RowsAtCompileTime>> implicit_surface_curvature(
    const Eigen::MatrixBase<E1>& gradient, const Eigen::MatrixBase<E2>& hessian) {
  using S = typename E1::Scalar;
  constexpr int D = E1::RowsAtCompileTime;
  detail::check_dim<D>();
  using std::sqrt;
  using M = Mat<S, D>;
  if (!detail::all_finite(gradient) || !detail::all_finite(hessian))
    return {M::Zero(), Status::non_finite_input};
  const S g2 = gradient.squaredNorm();
  if (!(g2 > S(0))) return {M::Zero(), Status::invalid_size};
  const S g = sqrt(g2);
  const Vec<S, D> N = gradient / g;
  const M P = M::Identity() - N * N.transpose();
  const M H = (hessian + hessian.transpose()) / S(2);
  const M K = -P * H * P / g;
  if (!detail::all_finite(K)) return {M::Zero(), Status::non_finite_result};
  return {K, Status::ok};
}

namespace detail {
template <class S, int D>
Status check_semi_axes(const Vec<S, D>& A) {
  if (!all_finite(A)) return Status::non_finite_input;
  for (int i = 0; i < D; ++i)
    if (!(A(i) > S(0))) return Status::invalid_size;
  return Status::ok;
}
/// Ellipsoid `Xᵀ M X = 1`, M = diag(A⁻²), at a body-frame surface point X.
template <class S, int D>
SurfacePoint<S, D> ellipsoid_body_point(const Vec<S, D>& A, const Mat<S, D>& R,
                                        const Vec<S, D>& X) {
  using std::sqrt;
  const Vec<S, D> Minv_diag = A.cwiseProduct(A);
  const Vec<S, D> MX = X.cwiseQuotient(Minv_diag);
  const S g = sqrt(MX.squaredNorm());
  const Vec<S, D> N = MX / g;
  const Mat<S, D> P = Mat<S, D>::Identity() - N * N.transpose();
  const Mat<S, D> Kb = -P * Minv_diag.cwiseInverse().asDiagonal() * P / g;
  return SurfacePoint<S, D>{R * X, R * N, R * Kb * R.transpose()};
}
/// `ellipsoid_body_point` at the body point whose outward unit normal is `normal` (global
/// axes): `X = (A² ∘ m)/√(Σ A_i² m_i²)`, `m = Rᵀ normal` (theory §1), without input checks.
template <class S, int D>
SurfacePoint<S, D> ellipsoid_point_at_normal(const Vec<S, D>& A, const Mat<S, D>& R,
                                             const Vec<S, D>& normal) {
  using std::sqrt;
  const Vec<S, D> m = R.transpose() * normal;
  const Vec<S, D> A2 = A.cwiseProduct(A);
  const Vec<S, D> X = A2.cwiseProduct(m) / sqrt(A2.dot(m.cwiseProduct(m)));
  return ellipsoid_body_point<S, D>(A, R, X);
}
/// Every member finite.
template <class S, int D>
bool all_finite(const SurfacePoint<S, D>& sp) {
  return all_finite(sp.point) && all_finite(sp.normal) && all_finite(sp.K);
}
}  // namespace detail

/// @brief Ellipsoid (3D) or ellipse (2D) with semi-axes A along the columns of the rotation R
/// (body → global), at the body-frame surface point X (theory §1: `K_body = −P M P/|M X|`,
/// `M = diag(A⁻²)`, `K = R K_body Rᵀ`).
/// @return `invalid_size` (A_i ≤ 0), `non_finite_input`, `point_not_on_surface` when
/// `|Xᵀ M X − 1| > Tolerance::unit()`, or `non_finite_result` (finite input overflowed); the
/// fallback is the zero point `{0, e1, 0}`.
template <class E1, class E2, class E3>
Checked<SurfacePoint<typename E1::Scalar, E1::RowsAtCompileTime>> ellipsoid_at_point(
    const Eigen::MatrixBase<E1>& semi_axes, const Eigen::MatrixBase<E2>& R,
    const Eigen::MatrixBase<E3>& X_body) {
  using S = typename E1::Scalar;
  constexpr int D = E1::RowsAtCompileTime;
  detail::check_dim<D>();
  using std::abs;
  using SP = SurfacePoint<S, D>;
  const SP zero{Vec<S, D>::Zero(), Vec<S, D>::Unit(0), Mat<S, D>::Zero()};
  const Vec<S, D> A = semi_axes, X = X_body;
  const Mat<S, D> Rm = R;
  const Status s = detail::check_semi_axes<S, D>(A);
  if (s != Status::ok) return {zero, s};
  if (!detail::all_finite(X) || !detail::all_finite(Rm)) return {zero, Status::non_finite_input};
  const S level = X.cwiseQuotient(A).squaredNorm();
  if (abs(level - S(1)) > S(Tolerance<S>::unit())) return {zero, Status::point_not_on_surface};
  const SP sp = detail::ellipsoid_body_point<S, D>(A, Rm, X);
  if (!detail::all_finite(sp)) return {zero, Status::non_finite_result};
  return {sp, Status::ok};
}

/// @brief Ellipsoid (3D) or ellipse (2D) at the surface point whose outward unit normal is
/// `normal` (global axes): body frame `X = (A² ∘ m)/√(Σ A_i² m_i²)`, `m = Rᵀ normal` (theory §1).
/// For body q of a contact pass its own outward normal, −n.
/// @return `invalid_size`, `non_finite_input`, `zero_normal`, `non_unit_normal`, or
/// `non_finite_result` (finite input overflowed); the fallback is the zero point `{0, e1, 0}`.
template <class E1, class E2, class E3>
Checked<SurfacePoint<typename E1::Scalar, E1::RowsAtCompileTime>> ellipsoid_at_normal(
    const Eigen::MatrixBase<E1>& semi_axes, const Eigen::MatrixBase<E2>& R,
    const Eigen::MatrixBase<E3>& normal) {
  using S = typename E1::Scalar;
  constexpr int D = E1::RowsAtCompileTime;
  detail::check_dim<D>();
  using SP = SurfacePoint<S, D>;
  const SP zero{Vec<S, D>::Zero(), Vec<S, D>::Unit(0), Mat<S, D>::Zero()};
  const Vec<S, D> A = semi_axes, nrm = normal;
  const Mat<S, D> Rm = R;
  const Status s = detail::check_semi_axes<S, D>(A);
  if (s != Status::ok) return {zero, s};
  if (!detail::all_finite(Rm)) return {zero, Status::non_finite_input};
  const Status unit = detail::unit_vector_status(nrm);
  if (unit != Status::ok) return {zero, unit};
  const SP sp = detail::ellipsoid_point_at_normal<S, D>(A, Rm, nrm);
  if (!detail::all_finite(sp)) return {zero, Status::non_finite_result};
  return {sp, Status::ok};
}

/// @brief 2D ellipse `(a cos s, b sin s)` in its body frame, rotated by `angle` (counter-
/// clockwise): point, outward normal and `K = −κ t tᵀ`, `κ = ab/(a² sin²s + b² cos²s)^{3/2}`.
/// @return as `ellipsoid_at_point`.
template <class Scalar>
Checked<SurfacePoint<Scalar, 2>> ellipse_at_parameter(const Scalar& a, const Scalar& b,
                                                      const Scalar& angle, const Scalar& s) {
  using std::cos;
  using std::sin;
  const Vec<Scalar, 2> A(a, b);
  const Scalar ca = cos(angle), sa = sin(angle);
  Mat<Scalar, 2> R;
  R << ca, -sa, sa, ca;
  return ellipsoid_at_point(A, R, Vec<Scalar, 2>(a * cos(s), b * sin(s)));
}

ROLLKIN_END_NAMESPACE

#pragma once
/// @file detail/rotations.hpp
/// @brief The rotation arithmetic of a DEM step (namespace `detail`): quaternions of rotation
/// vectors and back (with series for DEM-size steps), products, the least rotation taking one
/// unit vector to another, and the two bodies' step rotations (theory §10). Used by
/// transport.hpp and springs.hpp; include those.

#include <Eigen/Core>
#include <cmath>

#include "../config.hpp"
#include "../types.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// Quaternion (w, x, y, z) of the rotation vector φ (angle |φ| about φ/|φ|); series near 0.
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> quat_of(const Vec<S, 3>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  S a2 = norm2<S, 3>(phi);
  S w, k;  // q = (cos(a/2), sin(a/2)/a φ)
  // DEM steps (a = |ω| dt < 0.01): series to a⁴, error below a⁶/46080 (< 2.2e-17: a fifth of
  // w's ulp, 0.03 of k's; products with the reciprocals, no division); lanes outside: NaN
  if (in_range(a2 < S(1e-4), a2)) {
    w = S(1) - a2 * S(1.0 / 8) * (S(1) - a2 * S(1.0 / 48));
    k = S(0.5) - a2 * S(1.0 / 48) * (S(1) - a2 * S(1.0 / 80));
  } else {
    const S a = sqrt(a2);
    w = cos(a / S(2));
    k = sin(a / S(2)) / a;
  }
  return vec_of<S>(w, k * phi(0), k * phi(1), k * phi(2));
}
/// The vector part (x, y, z) of a quaternion (w, x, y, z) as a 3-vector. In double with
/// `ROLLKIN_VEC_PACKETS` (types.hpp), (x, y) is shuffled from q's two packets, which g++ otherwise
/// loads at once across them (one load from two packet stores: the stall that `vec_of` avoids).
template <class S>
ROLLKIN_INLINE Vec<S, 3> quat_vec(const Eigen::Matrix<S, 4, 1>& q) {
#if defined(ROLLKIN_VEC_PACKETS)
  if constexpr (std::is_same_v<S, double>) {
    Vec<double, 3> v;
    _mm_storeu_pd(v.data(), _mm_shuffle_pd(_mm_loadu_pd(q.data()), _mm_loadu_pd(q.data() + 2), 1));
    v(2) = q(3);
    return v;
  }
#endif
  return vec_of<S>(q(1), q(2), q(3));
}
/// Rotation vector of a unit quaternion, angle in [0, π] (q and −q give the same).
template <class S>
ROLLKIN_INLINE Vec<S, 3> rotvec_of(Eigen::Matrix<S, 4, 1> q) {
  using std::atan2;
  using std::sqrt;
  const auto negative = q(0) < S(0);
  if (any(negative)) q = select(negative, Eigen::Matrix<S, 4, 1>(-q), q);
  const Vec<S, 3> v = quat_vec<S>(q);
  S s2 = norm2<S, 3>(v);
  // 2 atan(x)/x v/w, x = s/w: the series to x⁶ (relative error below x⁸/9 < 1.2e-17); lanes outside: NaN
  if (in_range(s2 < S(1e-4), s2)) {
    const S w = q(0), x2 = s2 / (w * w);
    return (S(2) / w) * (S(1) - x2 * (S(1.0 / 3) - x2 * (S(1.0 / 5) - x2 * S(1.0 / 7)))) * v;
  }
  const S s = sqrt(s2);
  return (S(2) * atan2(s, q(0)) / s) * v;
}
/// Hamilton product a ⊗ b.
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> quat_mul(const Eigen::Matrix<S, 4, 1>& a, const Eigen::Matrix<S, 4, 1>& b) {
  // per component (Eigen's 3-vector packets cost shuffles here; docs/performance-history.md, contact-law-speed.md before the law in lanes)
  return vec_of<S>(a(0) * b(0) - (a(1) * b(1) + a(2) * b(2) + a(3) * b(3)),
                   a(0) * b(1) + b(0) * a(1) + (a(2) * b(3) - a(3) * b(2)),
                   a(0) * b(2) + b(0) * a(2) + (a(3) * b(1) - a(1) * b(3)),
                   a(0) * b(3) + b(0) * a(3) + (a(1) * b(2) - a(2) * b(1)));
}
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> quat_conj(const Eigen::Matrix<S, 4, 1>& q) {
  return vec_of<S>(q(0), -q(1), -q(2), -q(3));
}
/// Rotation matrix of the quaternion q ≠ 0, that of q/‖q‖ when `s = 2/‖q‖²` (no square root; unit
/// q: s = 2).
template <class S>
ROLLKIN_INLINE Mat<S, 3> quat_matrix(const Eigen::Matrix<S, 4, 1>& q, S s = S(2)) {
  const S w = q(0), x = q(1), y = q(2), z = q(3);
  const S tx = s * x, ty = s * y, tz = s * z;  // the products once (as Eigen's toRotationMatrix)
  const S twx = tx * w, twy = ty * w, twz = tz * w, txx = tx * x, txy = ty * x, txz = tz * x;
  const S tyy = ty * y, tyz = tz * y, tzz = tz * z;
  Mat<S, 3> R;
  R(0, 0) = S(1) - (tyy + tzz);
  R(0, 1) = txy - twz;
  R(0, 2) = txz + twy;
  R(1, 0) = txy + twz;
  R(1, 1) = S(1) - (txx + tzz);
  R(1, 2) = tyz - twx;
  R(2, 0) = txz - twy;
  R(2, 1) = tyz + twx;
  R(2, 2) = S(1) - (txx + tyy);
  return R;
}
/// The least rotation taking unit a to unit b: `I + [v]× + [v]×²/(1 + c)`, v = a × b, c = a·b
/// (rational: no square root or angle; exact for autodiff scalars too). @pre 1 + c > 0.
template <class S>
ROLLKIN_INLINE Mat<S, 3> least_rotation(const Vec<S, 3>& a, const Vec<S, 3>& b) {
  const Vec<S, 3> v = a.cross(b);
  const S c = a.dot(b);
  Mat<S, 3> V;
  V << S(0), -v(2), v(1), v(2), S(0), -v(0), -v(1), v(0), S(0);
  return Mat<S, 3>::Identity() + V + (V * V) * (S(1) / (S(1) + c));
}
template <class S>
ROLLKIN_INLINE Mat<S, 2> least_rotation(const Vec<S, 2>& a, const Vec<S, 2>& b) {
  const S c = a.dot(b), s = a(0) * b(1) - a(1) * b(0);
  Mat<S, 2> R;
  R << c, -s, s, c;  // exact for unit a, b
  return R;
}
/// `q v q*`: v rotated by the unit quaternion q (w, u): `v + 2w (u × v) + 2 u × (u × v)`.
template <class S>
ROLLKIN_INLINE Vec<S, 3> quat_rotate(const Eigen::Matrix<S, 4, 1>& q, const Vec<S, 3>& v) {
  const S w = q(0), x = q(1), y = q(2), z = q(3);
  const S a = y * v(2) - z * v(1), b = z * v(0) - x * v(2), c = x * v(1) - y * v(0);  // u × v
  return vec_of<S>(v(0) + S(2) * (w * a + (y * c - z * b)), v(1) + S(2) * (w * b + (z * a - x * c)),
                   v(2) + S(2) * (w * c + (x * b - y * a)));
}

/// The relative step rotation `ΔR^pᵀ ΔR^q` of the two bodies' step quaternions, with w ≥ 0:
/// its rotation vector `φ = log(ΔR^pᵀ ΔR^q)` (`rotvec_of`) is in the axes of the start of the
/// step (a superposed rigid motion changes φ into Q_k φ; theory §10). Used by
/// `relative_rotation_increment` and the finite increments of springs.hpp.
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> relative_quat(const Eigen::Matrix<S, 4, 1>& qp, const Eigen::Matrix<S, 4, 1>& qq) {
  Eigen::Matrix<S, 4, 1> qr = quat_mul<S>(quat_conj<S>(qp), qq);
  const auto negative = qr(0) < S(0);
  if (any(negative)) qr = select(negative, Eigen::Matrix<S, 4, 1>(-qr), qr);
  return qr;
}
/// The geodesic mean of the two step rotations, `ΔR^p (ΔR^pᵀ ΔR^q)^½` (theory §10), up to its
/// length: the slerp midpoint's direction `qp + s qq`, s = ±1 the sign that makes qp·(s qq) ≥ 0
/// (the same rotation as `qp ⊗ relative_quat(qp, qq)^½`, without the products; its squared
/// length is 2 + 2|qp·qq| ≥ 2). Symmetric in p ↔ q.
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> quat_mean_dir(const Eigen::Matrix<S, 4, 1>& qp, const Eigen::Matrix<S, 4, 1>& qq) {
  const S d = qp(0) * qq(0) + qp(1) * qq(1) + (qp(2) * qq(2) + qp(3) * qq(3));
  const auto negative = d < S(0);
  Eigen::Matrix<S, 4, 1> r = qp + qq;
  if (any(negative)) r = select(negative, Eigen::Matrix<S, 4, 1>(qp - qq), r);
  return r;
}
/// The least rotation from `M a` onto b composed with M, `L ⊗ M`, for any quaternion M ≠ 0 and
/// unit a, b, up to the length: `M − b̂ ⊗ M ⊗ â` (â, b̂ the pure quaternions of a, b; from
/// L ∝ 1 − b̂ ⊗ (M â M*)/‖M‖², and linear in M). Its squared length is `2 ‖M‖² (1 + c)`, c the
/// cosine between M a and b, so it also tells an opposite pair. No square root, two products
/// with pure quaternions (instead of turning a by M, the least rotation and a full product).
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> least_after(const Eigen::Matrix<S, 4, 1>& M, const Vec<S, 3>& a, const Vec<S, 3>& b) {
  // t = b̂ ⊗ M = (−b·u, w b + b × u), M = (w, u)
  const S w = M(0), x = M(1), y = M(2), z = M(3);
  const S t0 = -(b(0) * x + b(1) * y + b(2) * z);
  const S t1 = w * b(0) + (b(1) * z - b(2) * y), t2 = w * b(1) + (b(2) * x - b(0) * z),
          t3 = w * b(2) + (b(0) * y - b(1) * x);
  // M − t ⊗ â, t ⊗ â = (−t_v·a, t0 a + t_v × a)
  return vec_of<S>(w + (t1 * a(0) + t2 * a(1) + t3 * a(2)), x - (t0 * a(0) + (t2 * a(2) - t3 * a(1))),
                   y - (t0 * a(1) + (t3 * a(0) - t1 * a(2))), z - (t0 * a(2) + (t1 * a(1) - t2 * a(0))));
}
/// 2D: sin a and the versine `1 − cos a` of a rotation angle (a DEM step's: series below
/// |a| = 0.01, to a⁷, error below a⁸/40320; the versine without the cancellation of 1 − cos;
/// lanes outside the series: NaN).
template <class S>
ROLLKIN_INLINE void angle_sin_versine(S a, S& s, S& v) {
  using std::sin;
  S a2 = a * a;
  if (in_range(a2 < S(1e-4), a2)) {  // (products with the reciprocals: no division in a step)
    v = a2 * S(0.5) * (S(1) - a2 * S(1.0 / 12) * (S(1) - a2 * S(1.0 / 30)));
    s = a * (S(1) - a2 * S(1.0 / 6) * (S(1) - a2 * S(1.0 / 20) * (S(1) - a2 * S(1.0 / 42))));
  } else {
    const S h = sin(a * S(0.5));
    v = S(2) * h * h;
    s = sin(a);
  }
}
/// 2D: cos a and sin a of a rotation angle (`angle_sin_versine`).
template <class S>
ROLLKIN_INLINE void angle_cos_sin(S a, S& c, S& s) {
  S v;
  angle_sin_versine<S>(a, s, v);
  c = S(1) - v;
}
/// 2D: `(I − R(−a)) r` = `(1 − cos a) r + sin a perp(r)`, the finite-step displacement of the
/// material point at r of a body turned by a, seen from the end of the step.
template <class S>
ROLLKIN_INLINE Vec<S, 2> turned_back_displacement(S a, const Vec<S, 2>& r) {
  S s, v;
  angle_sin_versine<S>(a, s, v);
  return vec_of<S>(v * r(0) - s * r(1), v * r(1) + s * r(0));
}
/// 3D: `(I − ΔRᵀ) r` for the unit quaternion q = (w, u) of ΔR, `2 (w (u × r) − u × (u × r))`:
/// the finite-step displacement of the material point at r of a body turned by ΔR, seen from the
/// end of the step (as the 2D overload; without the cancellation of r − ΔRᵀ r).
template <class S>
ROLLKIN_INLINE Vec<S, 3> turned_back_displacement(const Eigen::Matrix<S, 4, 1>& q, const Vec<S, 3>& r) {
  const S w = q(0), x = q(1), y = q(2), z = q(3);
  const S a = y * r(2) - z * r(1), b = z * r(0) - x * r(2), c = x * r(1) - y * r(0);  // u × r
  return vec_of<S>(S(2) * (w * a - (y * c - z * b)), S(2) * (w * b - (z * a - x * c)),
                   S(2) * (w * c - (x * b - y * a)));
}
/// The quaternion of the least rotation taking unit a to unit b, `(1 + a·b, a × b)` normalised.
/// @pre 1 + a·b > 0.
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> least_quat(const Vec<S, 3>& a, const Vec<S, 3>& b) {
  using std::sqrt;
  const Vec<S, 3> v = cross3<S>(a, b);
  const Eigen::Matrix<S, 4, 1> q = vec_of<S>(S(1) + (a(0) * b(0) + a(1) * b(1) + a(2) * b(2)), v(0), v(1), v(2));
  return q * (S(1) / sqrt(norm2<S, 4>(q)));
}
}  // namespace detail

ROLLKIN_END_NAMESPACE

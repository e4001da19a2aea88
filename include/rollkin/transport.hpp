#pragma once
/// @file transport.hpp
/// @brief Objective transport of contact histories over a finite DEM step (theory §2, §10.1).
///
/// An incremental contact law stores a history: a tangential spring (a vector in the tangent
/// plane), a rolling spring (a tangent vector: a rolling displacement, or a Type 1 bending
/// rotation, eqs. (3), (5), (11)) or a twisting spring (a scalar along n, eq. (6)). When the
/// contact frame turns during a step, the stored vector must be carried into the new frame by a
/// rotation that turns with the pair; otherwise the law produces forces from a change of
/// observer (docs/objectivity-audit.md). This header provides:
///
/// - `frame_rotation(n_old, n_new)`: the rotation of least angle taking n_old to n_new (exactly
///   orthogonal, no projection needed); in 2D the only rotation of the frame.
/// - `frame_rotation(n_old, n_new, spin)` (3D): the same followed by a spin about n_new — pass
///   the pair's mean spin increment about the mid-step normal (`frame_spin`) — objective to
///   second order in the step (the classical scheme; docs/objectivity-audit.md measures it).
/// - `frame_rotation(n_old, n_new, dθ^p, dθ^q)`: the frame carried by the geodesic mean of the
///   two bodies' finite rotation increments and then turned onto n_new: **exactly objective**
///   for any step, when the increments are the log maps of the orientations (theory §10).
/// - `transport_tangential`, `transport_rolling`, `transport_twist`, `transport`: apply it.
/// - `relative_rotation_increment(dθ^p, dθ^q)` and `finite_deformation(c_old, m)`: the finite-step
///   forms of eqs. (2) and (1) that are exactly objective (a superposed rigid motion Q(t) changes
///   them into Q(t_{k+1}) times themselves), for laws that want objectivity at every dt;
///   `finite_deformation_at_end(c, m)`, the same from the end-of-step contact (start-of-step
///   axes), for laws that keep only the current contact (springs.hpp).
///
/// 2D: a tangent-plane vector is a scalar along t = perp(n), which turns with n by itself, so a
/// scalar history needs no transport at all; the functions still accept 2-vectors (the rotation
/// is then the one taking n_old to n_new) and there is no twist.

#include <Eigen/Core>
#include <cmath>

#include "config.hpp"
#include "contact.hpp"
#include "detail/checks.hpp"
#include "detail/rotations.hpp"
#include "motion.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief The rotation that carries a contact's frame over one step: `R n_old = n_new` (to
/// rounding); `R` is exactly orthogonal up to rounding. Apply it with `transport*`.
template <class Scalar, int Dim>
struct FrameRotation {
  Mat<Scalar, Dim> R = Mat<Scalar, Dim>::Identity();  ///< old frame → new frame
  Vec<Scalar, Dim> n_old = Vec<Scalar, Dim>::Unit(0);  ///< normal at the start of the step
  Vec<Scalar, Dim> n_new = Vec<Scalar, Dim>::Unit(0);  ///< normal at the end of the step
};

namespace detail {

/// The rotation taking n_old to n_new is not unique: n_new ≈ −n_old (`Status::opposite_normals`).
template <class S, int D>
ROLLKIN_INLINE lane_mask_t<S> opposite(const Vec<S, D>& n_old, const Vec<S, D>& n_new) {
  return S(1) + dot_of<S, D>(n_old, n_new) <= S(Tolerance<S>::unit());
}
/// The step-rotation frame (theory §10) as a matrix: the geodesic mean `M = ΔR^p exp(φ/2)` of the
/// two step rotations qp, qq (`quat_mean_dir`), then the least rotation from `M n_old` onto
/// `n_new` (`least_after`), normalised once, in the matrix (`quat_matrix`'s scale).
/// @return ok, or `opposite_normals` when M n_old ≈ −n_new (R is then not set).
template <class S>
ROLLKIN_INLINE Status step_frame_matrix(const Vec<S, 3>& n_old, const Vec<S, 3>& n_new, const Eigen::Matrix<S, 4, 1>& qp,
                                        const Eigen::Matrix<S, 4, 1>& qq, Mat<S, 3>& R) {
  const Eigen::Matrix<S, 4, 1> m = quat_mean_dir<S>(qp, qq);
  Eigen::Matrix<S, 4, 1> q = least_after<S>(m, n_old, n_new);
  const S q2 = norm2<S, 4>(q);  // 2 ‖m‖² (1 + c): `opposite` of M n_old and n_new
  if (rare_exit(q2 <= S(2) * S(Tolerance<S>::unit()) * norm2<S, 4>(m), q)) return Status::opposite_normals;
  R = quat_matrix<S>(q, S(2) / q2);
  return Status::ok;
}

template <class S, int D>
Checked<FrameRotation<S, D>> checked_frame(const Vec<S, D>& n_old, const Vec<S, D>& n_new) {
  FrameRotation<S, D> f;
  for (const Vec<S, D>* n : {&n_old, &n_new}) {
    const Status s = unit_vector_status(*n);  // as make_contact checks n
    if (s != Status::ok) return {f, s};
  }
  f.n_old = n_old;
  f.n_new = n_new;
  if (opposite<S, D>(n_old, n_new)) return {f, Status::opposite_normals};
  f.R = least_rotation<S>(n_old, n_new);
  return {f, Status::ok};
}

/// The classical frame as a quaternion: the least rotation n_old → n_new, then `spin` about
/// n_new. @pre 1 + n_old·n_new > 0.
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> spin_frame_quat(const Vec<S, 3>& n_old, const Vec<S, 3>& n_new, const S& spin) {
  return quat_mul<S>(quat_of<S>(Vec<S, 3>(spin * n_new)), least_quat<S>(n_old, n_new));
}

/// `step_frame_matrix` on the checked normals of f and the step quaternions qp, qq.
template <class S>
ROLLKIN_INLINE Checked<FrameRotation<S, 3>> step_frame(FrameRotation<S, 3> f, const Eigen::Matrix<S, 4, 1>& qp,
                                                      const Eigen::Matrix<S, 4, 1>& qq) {
  Mat<S, 3> R;
  const Status st = step_frame_matrix<S>(f.n_old, f.n_new, qp, qq, R);
  if (st != Status::ok) return {f, st};
  f.R = R;
  return {f, Status::ok};
}

}  // namespace detail

/// @brief The rotation of least angle taking the unit normal n_old to n_new (theory §10): the
/// frame turns with the normal and does not spin about it. In 2D this is *the* rotation of the
/// frame (a tangent scalar along perp(n) needs no transport). Exactly orthogonal (rational form
/// `I + [v]× + [v]×²/(1 + n_old·n_new)`, v = n_old × n_new), so a transported vector keeps its
/// length and lands in the new tangent plane without a projection.
/// @return `non_finite_input`, `zero_normal`, `non_unit_normal` (as `make_contact`), or
/// `Status::opposite_normals` when n_new ≈ −n_old; the fallback is the identity.
template <class E1, class E2>
Checked<FrameRotation<typename E1::Scalar, E1::RowsAtCompileTime>> frame_rotation(
    const Eigen::MatrixBase<E1>& n_old, const Eigen::MatrixBase<E2>& n_new) {
  using S = typename E1::Scalar;
  constexpr int D = E1::RowsAtCompileTime;
  detail::check_dim<D>();
  return detail::checked_frame<S, D>(Vec<S, D>(n_old), Vec<S, D>(n_new));
}

/// @brief 3D: the least rotation n_old → n_new followed by a rotation by `spin` (radians) about
/// n_new. With `spin = frame_spin(n_old, n_new, m)` = `½(dθ^p + dθ^q)·n_mid`, the frame follows
/// the pair's normal and its mean spin: a superposed rigid rotation dΩ turns both the normal and
/// the mean spin by dΩ, so the transport is objective in the limit — to second order with the
/// mid-step normal, to first order with the end-of-step one (the example driver's contact law,
/// YADE's `ScGeom::rotate`). The errors are measured in docs/objectivity-audit.md.
/// @return the statuses of `frame_rotation(n_old, n_new)`, or `non_finite_input` for a
/// non-finite spin.
template <class E1, class E2>
Checked<FrameRotation<typename E1::Scalar, 3>> frame_rotation(
    const Eigen::MatrixBase<E1>& n_old, const Eigen::MatrixBase<E2>& n_new,
    const typename E1::Scalar& spin) {
  using S = typename E1::Scalar;
  static_assert(E1::RowsAtCompileTime == 3,
                "rollkin::frame_rotation: a spin about n exists only in 3D (in 2D use "
                "frame_rotation(n_old, n_new))");
  auto f = detail::checked_frame<S, 3>(Vec<S, 3>(n_old), Vec<S, 3>(n_new));
  if (!f.ok()) return f;
  if (!detail::is_finite(spin)) return {f.value_or_fallback(), Status::non_finite_input};
  FrameRotation<S, 3> r = f.value_or_fallback();
  r.R = detail::quat_matrix<S>(detail::spin_frame_quat<S>(r.n_old, r.n_new, spin));
  return {r, Status::ok};
}

/// @brief The spin increment of the contact frame about the mid-step normal:
/// `½(dθ^p + dθ^q)·n_mid`, `n_mid = unit(n_old + n_new)` — the normal part of the Option C rigid
/// rotation (theory §5) — to pass to `frame_rotation(n_old, n_new, spin)`. With the mid-step
/// normal the frame is objective to second order in the step (global error O(dt²)); with the
/// end-of-step normal only to first order (docs/objectivity-audit.md). @pre n_old·n_new > −1.
template <class S>
S frame_spin(const Vec<S, 3>& n_old, const Vec<S, 3>& n_new, const PairMotion<S, 3>& m) {
  using std::sqrt;
  const Vec<S, 3> mid = n_old + n_new;
  // dot_of, norm2: Eigen's sums in double (types.hpp), also for lanes of doubles
  return detail::dot_of<S, 3>(Vec<S, 3>(m.dth_p + m.dth_q), mid) / (S(2) * sqrt(detail::norm2<S, 3>(mid)));
}

/// @brief The rotation matrix `exp([φ]×)` of a rotation vector φ (3D; 2D: the rotation by the
/// angle φ(0)). The inverse of `rotation_increment` (increments.hpp).
template <class S, int D>
Mat<S, D> rotation_matrix(const Rot<S, D>& phi) {
  if constexpr (D == 2) {
    S c, s;
    detail::angle_cos_sin<S>(phi(0), c, s);
    Mat<S, 2> R;
    R << c, -s, s, c;
    return R;
  } else {
    return detail::quat_matrix<S>(detail::quat_of<S>(phi));
  }
}

/// @brief The frame carried by the two bodies' finite rotation increments (theory §10): first by
/// their geodesic mean `M = ΔR^p (ΔR^pᵀ ΔR^q)^½` (ΔR = exp(dθ), dθ the log-map increments of
/// `rotation_increment`), then by the least rotation from `M n_old` onto `n_new`. For any step
/// size a superposed rigid motion with rotations Q_k, Q_{k+1} changes M into Q_{k+1} M Q_kᵀ and
/// the least rotation into its conjugate by Q_{k+1}, so a history carried this way is **exactly
/// objective** (to rounding). To first order it is the same as `frame_rotation(n_old, n_new,
/// frame_spin(n_old, n_new, m))`; M is symmetric in p ↔ q. 2D: all rotations taking n_old to n_new
/// coincide, so this equals `frame_rotation(n_old, n_new)`.
/// @return the statuses of `frame_rotation(n_old, n_new)` (`Status::opposite_normals` when M n_old
/// ≈ −n_new; the fallback is then the least rotation n_old → n_new), or `non_finite_input` for a
/// non-finite rotation increment.
template <class E1, class E2, class E3, class E4>
Checked<FrameRotation<typename E1::Scalar, E1::RowsAtCompileTime>> frame_rotation(
    const Eigen::MatrixBase<E1>& n_old, const Eigen::MatrixBase<E2>& n_new,
    const Eigen::MatrixBase<E3>& dth_p, const Eigen::MatrixBase<E4>& dth_q) {
  using S = typename E1::Scalar;
  constexpr int D = E1::RowsAtCompileTime;
  detail::check_dim<D>();
  auto f = detail::checked_frame<S, D>(Vec<S, D>(n_old), Vec<S, D>(n_new));
  if constexpr (D == 2) {
    (void)dth_p;
    (void)dth_q;
    return f;
  } else {
    if (!f.ok()) return f;
    const Vec<S, 3> ap = dth_p, aq = dth_q;
    if (!detail::all_finite(ap) || !detail::all_finite(aq))
      return {f.value_or_fallback(), Status::non_finite_input};
    return detail::step_frame<S>(f.value_or_fallback(), detail::quat_of<S>(ap), detail::quat_of<S>(aq));
  }
}

/// @brief Carries any vector with the frame: `R v` (a history with tangential and normal parts,
/// or an accumulated rotation vector). Unchecked.
template <class S, int D, class Derived>
Vec<S, D> transport(const FrameRotation<S, D>& f, const Eigen::MatrixBase<Derived>& v) {
  return f.R * Vec<S, D>(v);
}

/// @brief Carries a tangent-plane history (a tangential spring ξ ⟂ n_old) into the new tangent
/// plane: `R ξ`, which is ⟂ n_new and has the length of ξ (to rounding); no projection, no
/// rescaling. 2D: `R ξ` too (a scalar history along perp(n) needs no call).
/// @return `non_finite_input`, or `not_tangent` when `|ξ·n_old| > Tolerance::unit()·‖ξ‖` (the
/// value is then `R` applied to ξ's tangential part).
template <class S, int D, class Derived>
Checked<Vec<S, D>> transport_tangential(const FrameRotation<S, D>& f,
                                        const Eigen::MatrixBase<Derived>& xi) {
  using std::abs;
  using std::sqrt;
  const Vec<S, D> x = xi;
  if (!detail::all_finite(x)) return {Vec<S, D>::Zero(), Status::non_finite_input};
  const S xn = x.dot(f.n_old);
  if (abs(xn) > S(Tolerance<S>::unit()) * sqrt(x.squaredNorm()))
    return {f.R * (x - xn * f.n_old), Status::not_tangent};
  return {f.R * x, Status::ok};
}

/// @brief Carries a rolling history — a tangent vector: a rolling displacement (Type 3 or the
/// LAMMPS/Luding rolling velocity integrated), or a Type 1 bending rotation — exactly as
/// `transport_tangential` does (the same statuses).
template <class S, int D, class Derived>
Checked<Vec<S, D>> transport_rolling(const FrameRotation<S, D>& f,
                                     const Eigen::MatrixBase<Derived>& h) {
  return transport_tangential(f, h);
}

/// @brief Carries a twisting history stored as a vector along the normal, `h = θ n_old`, to
/// `θ n_new` (3D only). A scalar twist history (LAMMPS `twisting marshall`, eq. (6)) is
/// objective as it stands and needs no transport.
/// @return `non_finite_input`, or `not_tangent` when h has a tangential part larger than
/// `Tolerance::unit()·‖h‖` (the value is then `(h·n_old) n_new`).
template <class S, class Derived>
Checked<Vec<S, 3>> transport_twist(const FrameRotation<S, 3>& f, const Eigen::MatrixBase<Derived>& h) {
  using std::sqrt;
  const Vec<S, 3> x = h;
  if (!detail::all_finite(x)) return {Vec<S, 3>::Zero(), Status::non_finite_input};
  const S t = x.dot(f.n_old);
  const Vec<S, 3> v = t * f.n_new;
  if ((x - t * f.n_old).squaredNorm() > S(Tolerance<S>::unit() * Tolerance<S>::unit()) * x.squaredNorm())
    return {v, Status::not_tangent};
  return {v, Status::ok};
}

/// @brief The finite relative rotation of a step, in the axes of the end of the step:
/// `ΔR^p log(ΔR^pᵀ ΔR^q)` (= `ΔR^q log(ΔR^pᵀ ΔR^q)`), ΔR = exp(dθ) from the log-map increments
/// (theory §10). To first order it is eq. (2), `dθ^q − dθ^p`; unlike that difference it is
/// exactly objective for a finite step (a superposed rigid rotation changes it into Q_{k+1}
/// times itself), because `ΔR^pᵀ ΔR^q` only changes by a conjugation with Q_k. 2D: dθ^q − dθ^p.
template <class S, int D>
Rot<S, D> relative_rotation_increment(const Rot<S, D>& dth_p, const Rot<S, D>& dth_q) {
  if constexpr (D == 2) {
    return dth_q - dth_p;
  } else {
    const Eigen::Matrix<S, 4, 1> qp = detail::quat_of<S>(dth_p);
    return detail::quat_rotate<S>(qp, detail::rotvec_of<S>(detail::relative_quat<S>(qp, detail::quat_of<S>(dth_q))));
  }
}

/// @brief Eq. (1) for a finite step: how far q's material point that was at the contact at the
/// start of the step has moved relative to p's, `du^q − du^p + (ΔR^q − I) r^q − (ΔR^p − I) r^p`,
/// with the lever arms of the **start-of-step** contact `c_old` and ΔR = exp(dθ) of the step's
/// motion m (translations x_{k+1} − x_k, log-map rotations). Exactly objective for any step (a
/// superposed rigid motion changes it into Q_{k+1} times itself); to first order it is
/// `deformation(c, m)`. Its part tangent to the new normal is the increment of a tangential
/// spring.
template <class S, int D>
Vec<S, D> finite_deformation(const Contact<S, D>& c_old, const PairMotion<S, D>& m) {
  const Mat<S, D> I = Mat<S, D>::Identity();
  return m.du_q - m.du_p + (rotation_matrix<S, D>(m.dth_q) - I) * c_old.r_q() -
         (rotation_matrix<S, D>(m.dth_p) - I) * c_old.r_p();
}

namespace detail {
/// `finite_deformation_at_end` from the lever arms and the step rotations' quaternions (3D):
/// `(I − ΔRᵀ) r` by `turned_back_displacement`.
template <class S>
ROLLKIN_INLINE Vec<S, 3> end_deformation(const PairMotion<S, 3>& m, const Vec<S, 3>& r_p, const Vec<S, 3>& r_q,
                                         const Eigen::Matrix<S, 4, 1>& qp, const Eigen::Matrix<S, 4, 1>& qq) {
  return m.du_q - m.du_p + turned_back_displacement<S>(qq, r_q) - turned_back_displacement<S>(qp, r_p);
}
/// The same in 2D (ΔRᵀ: the rotation by −dθ).
template <class S>
ROLLKIN_INLINE Vec<S, 2> end_deformation(const PairMotion<S, 2>& m, const Vec<S, 2>& r_p, const Vec<S, 2>& r_q) {
  return m.du_q - m.du_p + turned_back_displacement<S>(m.dth_q(0), r_q) - turned_back_displacement<S>(m.dth_p(0), r_p);
}
}  // namespace detail

/// @brief Eq. (1) for a finite step from the **end-of-step** contact `c`: how far q's material
/// point that is at the contact at the end of the step has moved relative to p's,
/// `du^q − du^p + (I − ΔR^qᵀ) r^q − (I − ΔR^pᵀ) r^p`, in the axes of the **start** of the step
/// (ΔR = exp(dθ) of the step's motion m). Exactly objective for any step (a superposed rigid
/// motion changes it into Q_k times itself), so a frame rotation that is objective exactly
/// (`frame_rotation(n_old, n_new, dθ^p, dθ^q)`) carries it into the end-of-step axes exactly
/// (springs.hpp does so); to first order it is `deformation(c, m)`. For laws that keep only the
/// current contact (no start-of-step lever arms, which `finite_deformation` needs).
template <class S, int D>
Vec<S, D> finite_deformation_at_end(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  if constexpr (D == 2) {
    return detail::end_deformation<S>(m, c.r_p(), c.r_q());
  } else {
    return detail::end_deformation<S>(m, c.r_p(), c.r_q(), detail::quat_of<S>(m.dth_p),
                                      detail::quat_of<S>(m.dth_q));
  }
}

ROLLKIN_END_NAMESPACE

#pragma once
/// @file decomposition.hpp
/// @brief The 12-mode (6 in 2D) decomposition of a pair motion and its closed-form inverse
/// (theory §6, §8).

#include "contact.hpp"
#include "deformation.hpp"
#include "modes.hpp"
#include "motion.hpp"
#include "rigid.hpp"
#include "rolling_coordinates.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {
/// `decompose` on the given basis, or (Own) on the contact's own basis tangent_basis(n), whose
/// Type 3 rolling the contact holds in tangent form (`Contact`).
template <bool Own, class S, int D>
ROLLKIN_INLINE Checked<Modes<S, D>> decompose(const Contact<S, D>& c, const PairMotion<S, D>& m,
                                              const TangentBasis<S, D>* basis,
                                              const DecompositionOptions& options) {
  using M = Modes<S, D>;
  using Tangential = Eigen::Matrix<S, D - 1, 1>;
  M modes;
  modes.options = options;
  if constexpr (Own) {
    (void)basis;
    modes.basis.matrix = ContactAccess::basis_transpose(c).transpose();
  } else {
    modes.basis = *basis;
  }
  // The contact-point velocities serve both the core (their difference) and the Option C rigid
  // coordinates (their mean): computed once. A non-finite motion gives a non-finite y
  // (`non_finite_status`), so it is checked only then.
  const CoreAndVelocities<S, D> cv = core_and_velocities(c, m);
  const ObjectiveCore<S, D>& core = cv.core;
  Tangential y_t;
  if constexpr (Own)
    y_t = ContactAccess::basis_transpose(c) * core.du_def;
  else
    y_t = basis->matrix.transpose() * core.du_def;
  modes.y(M::i_normal) = c.n().dot(core.du_def);
  modes.y.template segment<D - 1>(M::i_tangential) = y_t;
  const Status rolling_status = visit_rolling(options.rolling, [&](auto R) {
    if constexpr (Own)
      modes.y.template segment<D - 1>(M::i_rolling) = R.own_components(c, core, y_t);
    else
      modes.y.template segment<D - 1>(M::i_rolling) = basis->matrix.transpose() * R.measure(c, core);
    return R.status(c);
  });
  if constexpr (D == 3) modes.y(M::i_twist) = core.dth_rel.dot(c.n());
  const RigidMotion<S, D> r = rigid_coordinates(c, m, cv.dv_p, cv.dv_q, options.rigid);
  modes.y.template segment<D>(M::i_translation) = r.dw_c;
  modes.y.template segment<rot_dim(D)>(M::i_rotation) = r.dOmega;
  if (!all_finite(modes.y)) {
    modes.y.setZero();
    return {modes, non_finite_status(m)};
  }
  return {modes, rolling_status};
}
}  // namespace detail

/// @brief Splits a pair motion into mode coordinates `y = T m` (theory §6) on a given tangent
/// basis: deformation (n, t_i), rolling (Type 3 or Type 1) along t_i, twist (3D), and the rigid
/// coordinates (Option C or B).
///
/// A superposed rigid motion changes only the rigid coordinates, by exactly that motion
/// (weakened objectivity, theory §5); `reconstruct` inverts it.
/// @return `ok`; `non_finite_input` (y = 0); for Type 3 coordinates,
/// `singular_curvature_sum` with the pseudo-inverse rolling as fallback (the map is then
/// rank-deficient: flat–flat rank 10, parallel cylinders rank 11); or `non_finite_result`:
/// y = 0 when finite inputs overflow, and for Type 3 coordinates on a contact whose
/// `type3_status()` is `non_finite_result` the zero fallback inverse (rolling coordinates 0).
template <class S, int D>
Checked<Modes<S, D>> decompose(const Contact<S, D>& c, const PairMotion<S, D>& m,
                               const TangentBasis<S, D>& basis,
                               const DecompositionOptions& options = {}) {
  return detail::decompose<false>(c, m, &basis, options);
}

/// @brief `decompose` on the robust basis `tangent_basis(c.n())` (theory §6.1), which the
/// contact holds (the same coordinates as passing that basis, to rounding; faster).
template <class S, int D>
Checked<Modes<S, D>> decompose(const Contact<S, D>& c, const PairMotion<S, D>& m,
                               const DecompositionOptions& options = {}) {
  return detail::decompose<true>(c, m, static_cast<const TangentBasis<S, D>*>(nullptr), options);
}

namespace detail {
/// The motion of `reconstruct` (unchecked) with the status of its rolling coordinates, and
/// whether it is finite (if not, `motion` is meaningless). `reconstruct` and
/// `reconstruction_matrix` both use it.
template <class S, int D>
struct Reconstruction {
  PairMotion<S, D> motion;
  Status rolling_status;
  bool finite;
};

/// @pre modes.y finite
template <class S, int D>
ROLLKIN_INLINE Reconstruction<S, D> reconstruct(const Contact<S, D>& c, const Modes<S, D>& modes) {
  using M = Modes<S, D>;
  const auto& y = modes.y;
  const auto& T = modes.basis.matrix;
  const Vec<S, D> n = c.n();
  const Vec<S, D> d = y(M::i_normal) * n + T * y.template segment<D - 1>(M::i_tangential);
  const Vec<S, D> u = T * y.template segment<D - 1>(M::i_rolling);
  const RollingValue<S, D> rolling = visit_rolling(modes.options.rolling, [&](auto R) {
    return RollingValue<S, D>{R.rotation_cross_n(c, u, d), R.status(c)};
  });
  const Vec<S, D>& wxn = rolling.value;  // dθ^rel × n
  Rot<S, D> w = vec_cross<S, D>(n, wxn);  // n × (w × n) = P w
  if constexpr (D == 3) w += y(M::i_twist) * n;
  RigidMotion<S, D> r{y.template segment<D>(M::i_translation),
                      y.template segment<rot_dim(D)>(M::i_rotation)};
  const bool option_b = modes.options.rigid == RigidCoordinates::branch;
  if (option_b) r = RigidMotion<S, D>{};  // first build with zero Option C rigid part
  PairMotion<S, D> m;
  m.dth_p = r.dOmega - w / S(2);
  m.dth_q = r.dOmega + w / S(2);
  m.du_p = r.dw_c - d / S(2) - rot_cross<S, D>(m.dth_p, c.r_p());
  m.du_q = r.dw_c + d / S(2) - rot_cross<S, D>(m.dth_q, c.r_q());
  if (option_b) {
    // Option B's correction needs a finite motion (rigid_coordinates asserts it in debug builds)
    if (!m.finite()) return {m, rolling.status, false};
    const RigidMotion<S, D> have = rollkin::rigid_coordinates(c, m, RigidCoordinates::branch);
    const RigidMotion<S, D> add{Vec<S, D>(y.template segment<D>(M::i_translation) - have.dw_c),
                                Rot<S, D>(y.template segment<rot_dim(D)>(M::i_rotation) - have.dOmega)};
    const PairMotion<S, D> rigid = rigid_pair_motion(c, add);
    m = PairMotion<S, D>{m.du_p + rigid.du_p, m.du_q + rigid.du_q, m.dth_p + rigid.dth_p,
                         m.dth_q + rigid.dth_q};
  }
  return {m, rolling.status, m.finite()};
}
}  // namespace detail

/// @brief The closed-form inverse of `decompose` (theory §6): the pair motion whose mode
/// coordinates are `modes.y` on `modes.basis` with `modes.options`.
///
/// Option C: `dθ^{p,q} = dΩ ∓ ½ dθ^rel`, `du^{p,q} = dw_c ∓ ½ du^def − dθ^{p,q} × r^{p,q}`, with
/// `dθ^rel × n = −(K^p+K^q) u − ½(K^p−K^q) P du^def` (Type 3) or `= u` (Type 1). Option B adds
/// the rigid motion that sets its rigid coordinates (any left inverse P of W works: P W = I).
/// @return `ok`; `non_finite_input` (zero motion); `singular_curvature_sum` (Type 3 on a
/// singular geometry: the returned motion has the given coordinates but is not unique); or
/// `non_finite_result`: the zero motion when finite coordinates overflow, and for Type 3 on a
/// contact whose `type3_status()` is `non_finite_result` the motion computed as for `ok`.
template <class S, int D>
Checked<PairMotion<S, D>> reconstruct(const Contact<S, D>& c, const Modes<S, D>& modes) {
  if (!detail::all_finite(modes.y)) return {PairMotion<S, D>{}, Status::non_finite_input};
  const detail::Reconstruction<S, D> r = detail::reconstruct(c, modes);
  if (!r.finite) return {PairMotion<S, D>{}, Status::non_finite_result};
  return {r.motion, r.rolling_status};
}

ROLLKIN_END_NAMESPACE

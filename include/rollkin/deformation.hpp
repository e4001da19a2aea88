#pragma once
/// @file deformation.hpp
/// @brief The objective core of a pair motion (theory §2, §3.1, §3.2): contact deformation
/// du^def (eq. 1),
/// its normal/tangential split, and the relative rotation dθ^rel (eq. 2).
///
/// All are objective and independent of the choice of reference points (theory §2). They change
/// sign under p ↔ q relabelling, except the scalar `normal_deformation` (theory §7).
/// @pre (all functions) the motion is finite (`make_motion` checks it; debug builds assert).

#include "contact.hpp"
#include "motion.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief The objective core `(du^def, dθ^rel) = B m` (theory §2): every objective linear measure
/// is a linear combination of these 6 (3 in 2D) numbers.
template <class Scalar, int Dim>
struct ObjectiveCore {
  Vec<Scalar, Dim> du_def;   ///< contact deformation, eq. (1)
  Rot<Scalar, Dim> dth_rel;  ///< relative rotation, eq. (2)
};

/// @brief Velocity (increment) of the material point of p at the contact point:
/// `dv^p = du^p + dθ^p × r^p` (theory §1).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> contact_velocity_p(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return m.du_p + detail::rot_cross<S, D>(m.dth_p, c.r_p());
}

/// @brief Velocity (increment) of the material point of q at the contact point:
/// `dv^q = du^q + dθ^q × r^q` (theory §1).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> contact_velocity_q(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return m.du_q + detail::rot_cross<S, D>(m.dth_q, c.r_q());
}

/// @brief Contact deformation `du^def = dv^q − dv^p` (eq. 1): the motion of q's material at the
/// contact relative to p's. `n·du^def > 0`: the surfaces separate; `< 0`: they approach.
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> deformation(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  return contact_velocity_q(c, m) - contact_velocity_p(c, m);
}

/// @brief Relative rotation `dθ^rel = dθ^q − dθ^p` (eq. 2).
template <class S, int D>
ROLLKIN_INLINE Rot<S, D> relative_rotation(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  (void)c;
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return m.dth_q - m.dth_p;
}

/// @brief Both objective core quantities at once (theory §2).
template <class S, int D>
ROLLKIN_INLINE ObjectiveCore<S, D> objective_core(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  return {deformation(c, m), relative_rotation(c, m)};
}

namespace detail {
/// `objective_core` without the debug-build assertion of a finite motion: for the checked
/// measures, which detect a non-finite motion from their non-finite result
/// (`non_finite_status`). Also returns the contact-point velocities dv^p, dv^q.
template <class S, int D>
struct CoreAndVelocities {
  ObjectiveCore<S, D> core;
  Vec<S, D> dv_p, dv_q;
};
template <class S, int D>
ROLLKIN_INLINE CoreAndVelocities<S, D> core_and_velocities(const Contact<S, D>& c,
                                                          const PairMotion<S, D>& m) {
  const Vec<S, D> dv_p = m.du_p + rot_cross<S, D>(m.dth_p, c.r_p());
  const Vec<S, D> dv_q = m.du_q + rot_cross<S, D>(m.dth_q, c.r_q());
  return {{dv_q - dv_p, m.dth_q - m.dth_p}, dv_p, dv_q};
}
template <class S, int D>
ROLLKIN_INLINE ObjectiveCore<S, D> objective_core_of(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  return core_and_velocities(c, m).core;
}
/// The status of a checked measure whose value v came out non-finite: `non_finite_input` if the
/// motion is not finite, else `non_finite_result`. NaN and Inf propagate through +, − and ×,
/// and every measure here combines all motion components that way, so a non-finite motion
/// always gives a non-finite value: the motion is checked only then (saving the check on the
/// hot path), with the same statuses as checking it first.
template <class S, int D>
ROLLKIN_INLINE Status non_finite_status(const PairMotion<S, D>& m) {
  return m.finite() ? Status::non_finite_result : Status::non_finite_input;
}
}  // namespace detail

/// @brief Normal deformation `n·du^def` (theory §3.1): > 0 separation, < 0 approach (overlap
/// grows).
template <class S, int D>
S normal_deformation(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  return c.n().dot(deformation(c, m));
}

/// @brief Tangential deformation (sliding) `dū^def = P du^def` (theory §3.1).
template <class S, int D>
Vec<S, D> tangential_deformation(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  return c.projector() * deformation(c, m);
}

ROLLKIN_END_NAMESPACE

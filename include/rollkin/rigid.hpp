#pragma once
/// @file rigid.hpp
/// @brief Rigid-body motions of a pair (theory §2, §5): superposing a rigid motion, building
/// one, and the two choices of six rigid coordinates (Option C, contact mean — the default;
/// Option B, branch vector).
///
/// Rigid coordinates are not objective but have the weakened objectivity of theory §5: a
/// superposed rigid motion changes them by exactly that motion.

#include "contact.hpp"
#include "deformation.hpp"
#include "motion.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief A rigid motion of the pair referred to the contact point: translation `dw_c` of the
/// material point at x^c and rotation `dΩ` (a scalar in 2D).
template <class Scalar, int Dim>
struct RigidMotion {
  Vec<Scalar, Dim> dw_c = Vec<Scalar, Dim>::Zero();
  Rot<Scalar, Dim> dOmega = Rot<Scalar, Dim>::Zero();
};

/// @brief Which six (three in 2D) rigid coordinates to use (theory §5).
enum class RigidCoordinates {
  /// Option C (default): `dΩ = ½(dθ^p+dθ^q)`, `dw_c = ½(dv^p+dv^q)`; independent of the
  /// reference points, symmetric in p ↔ q, closed-form inverse without divisions.
  contact_mean,
  /// Option B: `dΩ = l × (du^q−du^p)/ℓ² + (½(dθ^p+dθ^q)·e)e`, `e = l/ℓ`,
  /// `dw_c = ½(du^p+du^q) + dΩ × (x^c − x^m)`; 2D `dΩ = (l × (du^q−du^p))·e3/ℓ²`. Zero for
  /// gears with fixed axes; depends on the reference points.
  branch,
};

namespace detail {
/// The rigid coordinates of a motion whose contact velocities dv^p, dv^q (`contact_velocity_p/q`)
/// are known: the one implementation behind `rigid_coordinates` and `decompose`, which computes
/// the velocities once for both the objective core and Option C.
template <class S, int D>
ROLLKIN_INLINE RigidMotion<S, D> rigid_coordinates(const Contact<S, D>& c, const PairMotion<S, D>& m,
                                                   const Vec<S, D>& dv_p, const Vec<S, D>& dv_q,
                                                   RigidCoordinates which) {
  RigidMotion<S, D> r;
  if (which == RigidCoordinates::contact_mean) {
    r.dOmega = (m.dth_p + m.dth_q) / S(2);
    r.dw_c = (dv_p + dv_q) / S(2);
  } else {
    const Vec<S, D> l = c.l();
    const S ell2 = l.squaredNorm();
    r.dOmega = detail::vec_cross<S, D>(l, Vec<S, D>(m.du_q - m.du_p)) / ell2;
    if constexpr (D == 3) r.dOmega += ((m.dth_p + m.dth_q).dot(l) / (S(2) * ell2)) * l;
    const Vec<S, D> x_m = (c.x_p() + c.x_q()) / S(2);
    r.dw_c = (m.du_p + m.du_q) / S(2) + detail::rot_cross<S, D>(r.dOmega, Vec<S, D>(c.x_c() - x_m));
  }
  return r;
}
}  // namespace detail

/// @brief The rigid coordinates of a motion (theory §5).
template <class S, int D>
ROLLKIN_INLINE RigidMotion<S, D> rigid_coordinates(const Contact<S, D>& c, const PairMotion<S, D>& m,
                                    RigidCoordinates which = RigidCoordinates::contact_mean) {
  return detail::rigid_coordinates(c, m, contact_velocity_p(c, m), contact_velocity_q(c, m), which);
}

/// @brief The rigid pair motion `W [dw_c; dΩ]` (theory §2): both bodies translate with dw_c at
/// the contact point and rotate by dΩ about it.
template <class S, int D>
PairMotion<S, D> rigid_pair_motion(const Contact<S, D>& c, const RigidMotion<S, D>& r) {
  return PairMotion<S, D>{r.dw_c - detail::rot_cross<S, D>(r.dOmega, c.r_p()),
                          r.dw_c - detail::rot_cross<S, D>(r.dOmega, c.r_q()), r.dOmega, r.dOmega};
}

/// @brief Superposes a rigid motion of the observer (theory §2): `du^{p,q} += dw + dΩ × x^{p,q}`,
/// `dθ^{p,q} += dΩ`, with `dw` the velocity of the global origin; the geometry is unchanged.
/// Every objective measure is invariant under it.
template <class S, int D, class E1, class E2>
PairMotion<S, D> superpose_rigid(const Contact<S, D>& c, const PairMotion<S, D>& m,
                                 const Eigen::MatrixBase<E1>& dw,
                                 const Eigen::MatrixBase<E2>& dOmega) {
  const Vec<S, D> w = dw;
  const Rot<S, D> W = dOmega;
  return PairMotion<S, D>{m.du_p + w + detail::rot_cross<S, D>(W, c.x_p()),
                          m.du_q + w + detail::rot_cross<S, D>(W, c.x_q()), m.dth_p + W,
                          m.dth_q + W};
}

ROLLKIN_END_NAMESPACE

#pragma once
/// @file reference_measures.hpp
/// @brief Rolling-type measures from the literature, kept for comparison with the objective
/// ones. **Not objective**: the tangential average of eq. (7) and Iwashita–Oda rolling.
/// **Objective but not the contact travel**: the Luding/LAMMPS-style rolling velocity.
///
/// Use `testing.hpp`'s `objectivity_defect` to see the difference: the first two change under
/// a superposed rigid motion exactly as documented below (theory §3.8).

#include "contact.hpp"
#include "deformation.hpp"
#include "motion.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief NOT OBJECTIVE. Tangential average of eq. (7), `du^{t-avr} = ½(dv^p + dv^q)·t`, a
/// signed component. A superposed rigid motion (dw, dΩ) changes it by `(dw + dΩ × x^c)·t`: it
/// is the t-component of the rigid translation at the contact, `dw_c` (theory §3.8, §5).
/// @pre t is a unit vector.
template <class S, int D, class Derived>
S tangential_average(const Contact<S, D>& c, const PairMotion<S, D>& m,
                     const Eigen::MatrixBase<Derived>& t) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, D);
  return (contact_velocity_p(c, m) + contact_velocity_q(c, m)).dot(t) / S(2);
}

/// @brief NOT OBJECTIVE. Iwashita–Oda-type rolling, the rotation-only mean contact velocity
/// `½ P (dθ^p × r^p + dθ^q × r^q)` (theory §3.8; 2D disks: `½(ρp dθ^p − ρq dθ^q)` along
/// perp(n)). Under a superposed rigid rotation dΩ it changes by `½ P (dΩ × (r^p + r^q))`, i.e.
/// `½(ρp − ρq) dΩ × n` for spheres: objective only for equal radii.
template <class S, int D>
Vec<S, D> iwashita_oda_rolling(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return c.projector() *
         (detail::rot_cross<S, D>(m.dth_p, c.r_p()) + detail::rot_cross<S, D>(m.dth_q, c.r_q())) /
         S(2);
}

/// @brief Luding/LAMMPS-style rolling velocity `R_eff (dθ^rel × n)` (theory §3.9), with the
/// sign and normal conventions of this library. It depends on dθ^rel only, so it IS objective,
/// but it is not the contact travel: for spheres it equals Type 3 minus the sliding coupling
/// `½ (ρp − ρq)/(ρp + ρq) dū^def`, so the two agree only for equal radii or no slip.
/// @param R_eff effective radius, usually ρpρq/(ρp+ρq)
template <class S, int D>
Vec<S, D> rolling_velocity_luding(const Contact<S, D>& c, const PairMotion<S, D>& m,
                                  const detail::NonDeduced<S>& R_eff) {
  return R_eff * detail::rot_cross<S, D>(relative_rotation(c, m), c.n());
}

ROLLKIN_END_NAMESPACE

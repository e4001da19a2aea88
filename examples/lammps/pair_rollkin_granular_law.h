// pair_style rollkin/granular (pair_rollkin_granular.h): the law's parameters from pair_coeff's
// coefficients and the law's call, inlined into the pair style's loop (pair_rollkin_granular.cpp).
#pragma once

#include <rollkin/springs.hpp>
#include <rollkin/springs_lanes.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <vector>

#include "pair_rollkin_granular.h"

namespace rollkin_lammps {
namespace pair_law {

using Map3 = Eigen::Map<const Eigen::Vector3d>;

/// The law's parameters for one contact from pair granular's coefficients (docs/pair-style.md).
/// The law's dashpots are γ m_eff v, so pair granular's damping prefactor η_n d (d = m_eff for
/// `mass_velocity`, 1 for `velocity`, a m_eff for `viscoelastic`) becomes γ_n = η_n d / m_eff;
/// `hertz` scales the normal spring by a = √(R_eff δ) (F_n = kn a δ). The dashpots of `rolling
/// sds` and `twisting sds` are per velocity (no m_eff), `twisting sds`'s limit has no arm, and
/// `twisting marshall` takes kt a²/2, γ_t a²/2, 2μ/3. `l` holds the coefficients that do not
/// depend on the contact (base_law, once per type pair); this overwrites the others in place.
/// reff and δ enter only through a (`c.needs_arm()`; otherwise any values give the same law).
ROLLKIN_INLINE void law_of(rollkin::SpringLaw<double> &l, const GranularCoeffs &c, double meff, double reff,
                           double delta) {
  const double a2 = reff * delta, a = c.needs_arm() ? std::sqrt(a2) : 0.0;
  if (c.normal == 1) l.kn = c.kn * a;
  l.gamma_n = c.damping == 0 ? c.eta_n : c.damping == 1 ? c.eta_n / meff : c.eta_n * a;
  l.gamma_t = c.xt * l.gamma_n;
  if (c.rolling) l.gamma_r = c.gr / meff;
  if (c.twisting == 1) {
    l.gamma_tw = c.gtw / meff;
    l.mu_tw = a > 0 ? c.mutw / a : 0.0;
  } else if (c.twisting == 2) {
    l.ktw = 0.5 * c.kt * a2;
    l.gamma_tw = 0.5 * l.gamma_t * a2;
  }
}

/// law_of's coefficients that are the same for every contact of a type pair.
inline rollkin::SpringLaw<double> base_law(const GranularCoeffs &c) {
  rollkin::SpringLaw<double> l;
  l.kn = c.kn;  // hooke; hertz's kn a is per contact
  l.kt = c.kt;
  l.mu = c.mu;
  if (c.rolling) {
    l.kr = c.kr;
    l.mu_r = c.mur;
  }
  if (c.twisting == 1) l.ktw = c.ktw;
  if (c.twisting == 2) l.mu_tw = 2.0 / 3.0 * c.mu;
  l.twist_arm = rollkin::TwistArm::contact_radius;
  l.rolling = c.measure == 1 ? rollkin::RollingSpringMeasure::type1 : rollkin::RollingSpringMeasure::type3;
  l.transport = static_cast<rollkin::HistoryTransport>(c.transport);
  // the compatible mode caps the twist as pair granular does (the moment takes -sign(rate))
  if (l.transport == rollkin::HistoryTransport::project) l.twist_cap = rollkin::TwistCap::rate_sign;
  return l;
}

/// law_of's coefficients are >= 0 by construction (pair_coeff's, m_eff > 0, a >= 0) and finite
/// unless a product or quotient of them overflowed: one sum of those tells (validate() would
/// test all of them; docs/pair-style.md "Cost").
ROLLKIN_INLINE bool derived_finite(const rollkin::SpringLaw<double> &l) {
  const double s = l.kn + l.gamma_n + l.gamma_t + l.gamma_r + l.ktw + l.gamma_tw + l.mu_tw;
  return s - s == 0.0;
}

/// The law's call on one contact (single()), without the step rotations; `Off`: the law's
/// rolling and twisting are off (kr = ktw = 0), their arithmetic compiled out
/// (rollkin::sliding_only: the same results bitwise). compute() runs the law in lanes
/// (law_step_lanes below).
template <bool Off>
ROLLKIN_INLINE
rollkin::Status law_step(const rollkin::SpringLaw<double> &law, const rollkin::SphereContact<double, 3> &c,
                         const rollkin::PairMotion<double, 3> &step, double dt, double meff,
                         rollkin::SpringHistory<double, 3> &h, rollkin::SpringResponse<double, 3> &out) {
  return rollkin::spring_update_unchecked(rollkin::SpringModes<Off>{}, law, c, step, dt, meff, h, out);
}

/// The law on the block k[0 .. n) of contacts in lanes (rollkin::spring_update_lanes, each
/// contact with its own law from law_of, or where no coefficient depends on the contact its type
/// pair's, shared; `block` the first's): every result bitwise law_step's
/// with the step rotations given. A function of its own: one instance per `Off` for every loop
/// (compile time), called once per block (bench/lammps/pair_cost.sh --split counts it as the law).
template <bool Off>
[[gnu::noinline]] inline void law_step_lanes(const rollkin::SpringLaw<double> &block,
                                             const rollkin::SpringLaneContact<double> *k, std::size_t n, double dt,
                                             rollkin::Status *status) {
  rollkin::spring_update_lanes(rollkin::SpringModes<Off>{}, block, k, n, dt, status);
}

/// The step rotation rollkin::step_rotation(omega dt) of each of the atoms 0 .. nall - 1 (owned
/// and ghost) into rot (grown to nmax atoms, so not reallocated once grown), once per compute()
/// instead of twice per contact; returns rot's data. In pairs(), compiled as the law's scalar
/// call (no contraction; the same product omega dt as Atoms::step): the law's results bitwise.
ROLLKIN_INLINE const rollkin::StepRotation<double, 3> *step_rotations(std::vector<rollkin::StepRotation<double, 3>> &rot,
                                                                     int nmax, double *const *omega, int nall,
                                                                     double dt) {
  if (rot.size() < static_cast<std::size_t>(nmax)) rot.resize(static_cast<std::size_t>(nmax));
  for (int k = 0; k < nall; k++) rot[static_cast<std::size_t>(k)] = rollkin::step_rotation(Map3(omega[k]) * dt);
  return rot.data();
}

/// The stored springs, read in full (every member of h is overwritten).
ROLLKIN_INLINE void read_history(const double *hist, rollkin::SpringHistory<double, 3> &h) {
  h.tangential = Map3(hist);
  h.rolling = Map3(hist + 3);
  h.twist = hist[6];
  h.n = Map3(hist + 7);
}

}  // namespace pair_law
}  // namespace rollkin_lammps

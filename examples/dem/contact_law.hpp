#pragma once
// The contact law of the driver: rollkin's spring-dashpot law with Coulomb-type limits
// (rollkin/springs.hpp: sliding, and optionally rolling and twisting springs, carried over
// each step by the objective transport), evaluated once per touching pair and step. This file
// only maps the driver's pair (i, j) to the library's (p, q) = (i, j) and back; the law itself
// has its one home in the library.
//
// Conventions: for a pair (i, j) with branch l = x_j(image) - x_i, the normal n = l / |l| points
// from i to j and the contact point sits at mid-overlap (pair_geometry.hpp; the library's
// SphereContact uses the same point); the force returned is the force on j from i (normal part
// >= 0 along n: no cohesion).
#include "types.hpp"

#include <rollkin/spheres.hpp>
#include <rollkin/springs.hpp>

#include <cstdint>

namespace dem {

/// Contact law parameters: LAMMPS gran/hooke/history-like normal and tangential springs, and
/// the optional rolling and twisting resistance (all off when mu_r = mu_tw = 0). Plain data:
/// checkpoints store it as it is (protocol.hpp).
struct ContactLaw {
  double kn = 1e5;       ///< normal stiffness
  double kt = 1e5;       ///< tangential stiffness
  double mu = 0.5;       ///< Coulomb friction coefficient
  double gamma_n = 200;  ///< normal viscous damping, force = gamma_n * m_eff * v_n (LAMMPS meaning)
  double gamma_t = 100;  ///< tangential viscous damping (not applied while sliding)
  double kr = 0, gamma_r = 0, mu_r = 0;     ///< rolling spring, dashpot, limit mu_r F_n R*
  double ktw = 0, gamma_tw = 0, mu_tw = 0;  ///< twisting spring, dashpot, limit mu_tw F_n a
  rollkin::HistoryTransport transport = rollkin::HistoryTransport::exact;
  rollkin::RollingSpringMeasure rolling = rollkin::RollingSpringMeasure::type3;
  rollkin::TwistArm twist_arm = rollkin::TwistArm::contact_radius;

  /// The library's law with these parameters.
  rollkin::SpringLaw<double> spring() const {
    rollkin::SpringLaw<double> s{kn, gamma_n, kt, gamma_t, mu};
    s.kr = kr;
    s.gamma_r = gamma_r;
    s.mu_r = mu_r;
    s.ktw = ktw;
    s.gamma_tw = gamma_tw;
    s.mu_tw = mu_tw;
    s.transport = transport;
    s.rolling = rolling;
    s.twist_arm = twist_arm;
    return s;
  }
};

/// Per-contact history carried by a neighbour-list entry.
template <int Dim>
struct History {
  /// The library's springs (tangential, rolling, twist) and the normal they were last
  /// carried to; all zero for a new contact (reset when `touching` is 0).
  rollkin::SpringHistory<double, Dim> s;
  std::int32_t touching = 0;  ///< 1 if in contact at the last force evaluation
  std::int32_t sliding = 0;   ///< bits: 1 at the sliding limit, 2 rolling, 4 twisting
};

/// Result of one contact evaluation.
template <int Dim>
struct ContactForce {
  Vec<Dim> f = Vec<Dim>::Zero();  ///< force on j from i
  Rot<Dim> ti = Rot<Dim>::Zero(); ///< torque on i
  Rot<Dim> tj = Rot<Dim>::Zero(); ///< torque on j
  double fn = 0;                  ///< normal force magnitude
};

/// Takes the library's response of one pair into the driver's force and history (one home for
/// the sphere and the ellipse paths): the force on j, the torques, and the limit bits.
template <int Dim>
DEM_INLINE void take_response(const rollkin::SpringResponse<double, Dim>& o, History<Dim>& h,
                              ContactForce<Dim>& out) {
  out.f = o.force;
  out.ti = o.torque_p;
  out.tj = o.torque_q;
  out.fn = o.fn;
  h.sliding = (o.sliding ? 1 : 0) | (o.rolling_limited ? 2 : 0) | (o.twisting_limited ? 4 : 0);
  h.touching = 1;
}

/// One contact evaluation (rollkin::spring_update), updating the history in place. The law
/// takes the step's finite motion and the contact at the end of the step (the current
/// positions): i's centre fixed (only relative motion enters), j's moved by dv dt, the
/// rotations w dt, with the mid-step velocities of velocity Verlet. dv dt is the step's change
/// of the branch exactly (to rounding): the drift x <- A (x + dt v) with A = I + dt L makes
/// l_{k+1} - l_k = dt (v_j - v_i) + (I - A^-1) l_{k+1}, and I - A^-1 = dt L (system.hpp). Returns the library's status (ok, or why it refused:
/// the force is then zero and the springs unchanged; System::compute_forces stops the run).
/// @param l   branch vector x_j(image) - x_i, with |l| < ri + rj (caller checks)
/// @param dv  v_j + L x_j(image) - (v_i + L x_i): relative velocity of the centres
/// @param wi, wj angular velocities
/// @param meff m_i m_j / (m_i + m_j)
template <int Dim>
DEM_INLINE rollkin::Status contact_force(const Vec<Dim>& l, double ri, double rj,
                                         const Vec<Dim>& dv, const Rot<Dim>& wi,
                                         const Rot<Dim>& wj, double meff,
                                         const rollkin::SpringLaw<double>& law, double dt,
                                         History<Dim>& h, ContactForce<Dim>& out) {
  if (!h.touching) h.s = rollkin::SpringHistory<double, Dim>{};
  const auto c = rollkin::SphereContact<double, Dim>::unchecked(Vec<Dim>::Zero(), l, ri, rj);
  const rollkin::PairMotion<double, Dim> step{Vec<Dim>::Zero(), dv * dt, wi * dt, wj * dt};
  const auto r = rollkin::spring_update<double, Dim>(law, c, step, dt, meff, h.s);
  if (!r.ok()) {
    out = ContactForce<Dim>{};
    return r.status();
  }
  take_response<Dim>(r.value_or_fallback(), h, out);
  return rollkin::Status::ok;
}

}  // namespace dem

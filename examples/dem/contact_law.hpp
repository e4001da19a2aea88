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
#include <rollkin/springs_lanes.hpp>

#include <cstdint>

namespace dem {

/// Contact law parameters: the library's law itself (rollkin::SpringLaw holds every field, one
/// home) with the driver's defaults, LAMMPS gran/hooke/history-like normal and tangential
/// springs; rolling and twisting resistance off (kr = ktw = 0, mu_r = mu_tw = 0). Checkpoints
/// store its fields one by one (system_checkpoint.hpp's law_fields).
struct ContactLaw : rollkin::SpringLaw<double> {
  ContactLaw() : ContactLaw(1e5, 1e5, 0.5, 200, 100) {}
  /// Normal and tangential stiffness, Coulomb friction, normal and tangential viscous damping
  /// (force = gamma m_eff v, the LAMMPS meaning; the tangential dashpot is off while sliding).
  ContactLaw(double kn_, double kt_, double mu_, double gamma_n_, double gamma_t_) {
    kn = kn_;
    kt = kt_;
    mu = mu_;
    gamma_n = gamma_n_;
    gamma_t = gamma_t_;
  }
  /// The library's law: this object, no copy.
  const rollkin::SpringLaw<double>& spring() const { return *this; }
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

/// The step's finite motion of the pair as the law takes it: i's centre fixed (only relative
/// motion enters), j's moved by dv dt, the rotations w dt (contact_force below).
template <int Dim>
DEM_INLINE rollkin::PairMotion<double, Dim> pair_step(const Vec<Dim>& dv, const Rot<Dim>& wi, const Rot<Dim>& wj,
                                                      double dt) {
  return {Vec<Dim>::Zero(), dv * dt, wi * dt, wj * dt};
}

namespace detail {
/// The body of both `contact_force`s: the pair as the library's contact and step, the law's
/// call `update(c, step, r)`, its response taken into the driver's force and history.
template <int Dim, class Update>
DEM_INLINE rollkin::Status contact_force_by(const Vec<Dim>& l, double ri, double rj,
                                            const Vec<Dim>& dv, const Rot<Dim>& wi,
                                            const Rot<Dim>& wj, double dt, History<Dim>& h,
                                            ContactForce<Dim>& out, const Update& update) {
  if (!h.touching) h.s = rollkin::SpringHistory<double, Dim>{};
  const auto c = rollkin::SphereContact<double, Dim>::unchecked(Vec<Dim>::Zero(), l, ri, rj);
  const rollkin::PairMotion<double, Dim> step = pair_step<Dim>(dv, wi, wj, dt);
  rollkin::SpringResponse<double, Dim> r;
  const rollkin::Status st = update(c, step, r);
  if (st != rollkin::Status::ok) {
    out = ContactForce<Dim>{};
    return st;
  }
  take_response<Dim>(r, h, out);
  return rollkin::Status::ok;
}
}  // namespace detail

/// One contact evaluation (rollkin::spring_update_unchecked), updating the history in place;
/// `Off`: the law's rolling and twisting are off (kr = ktw = 0) and compiled out (the library's
/// `sliding_only` tag: the same results bitwise). The
/// law takes the step's finite motion and the contact at the end of the step (the current
/// positions): i's centre fixed (only relative motion enters), j's moved by dv dt, the
/// rotations w dt, with the mid-step velocities of velocity Verlet. dv dt is the step's change
/// of the branch exactly (to rounding): the drift x <- A (x + dt v) with A = I + dt L makes
/// l_{k+1} - l_k = dt (v_j - v_i) + (I - A^-1) l_{k+1}, and I - A^-1 = dt L (system.hpp). Returns the library's status (ok, or why it refused:
/// the force is then zero and the springs unchanged; System::compute_forces stops the run).
/// @param l   branch vector x_j(image) - x_i, with |l| < ri + rj (caller checks)
/// @param dv  v_j + L x_j(image) - (v_i + L x_i): relative velocity of the centres
/// @param wi, wj angular velocities
/// @param meff m_i m_j / (m_i + m_j)
template <int Dim, bool Off = false>
DEM_INLINE rollkin::Status contact_force(const Vec<Dim>& l, double ri, double rj,
                                         const Vec<Dim>& dv, const Rot<Dim>& wi,
                                         const Rot<Dim>& wj, double meff,
                                         const rollkin::SpringLaw<double>& law, double dt,
                                         History<Dim>& h, ContactForce<Dim>& out) {
  // unchecked: the law is validated before any work (params_validate.hpp), dt and meff are positive, and
  // a non-finite step or history comes back as non_finite_result
  return detail::contact_force_by<Dim>(
      l, ri, rj, dv, wi, wj, dt, h, out, [&](const auto& c, const auto& step, auto& r) DEM_LAMBDA_INLINE {
        return rollkin::spring_update_unchecked<double, Dim>(rollkin::SpringModes<Off>{}, law, c, step, dt, meff,
                                                             h.s, r);
      });
}

/// `contact_force` with the two bodies' step rotations given: `qi = rollkin::step_rotation(wi *
/// dt)`, `qj` likewise, computed once per particle and step for all of its contacts
/// (System::compute_forces) instead of both per contact; the same results bitwise (the
/// library's overload of spring_update_unchecked, theory §10); `Off` as above.
template <int Dim, bool Off = false>
DEM_INLINE rollkin::Status contact_force(const Vec<Dim>& l, double ri, double rj,
                                         const Vec<Dim>& dv, const Rot<Dim>& wi,
                                         const Rot<Dim>& wj,
                                         const rollkin::StepRotation<double, Dim>& qi,
                                         const rollkin::StepRotation<double, Dim>& qj, double meff,
                                         const rollkin::SpringLaw<double>& law, double dt,
                                         History<Dim>& h, ContactForce<Dim>& out) {
  return detail::contact_force_by<Dim>(
      l, ri, rj, dv, wi, wj, dt, h, out, [&](const auto& c, const auto& step, auto& r) DEM_LAMBDA_INLINE {
        return rollkin::spring_update_unchecked<double, Dim>(rollkin::SpringModes<Off>{}, law, c, step, qi, qj, dt,
                                                             meff, h.s, r);
      });
}

/// The pair as one contact of a block for rollkin::spring_update_lanes (the driver's force
/// pass queues its touching disk or sphere pairs and evaluates them in lanes): the arguments of
/// the `contact_force` above, p = i at the origin and q = j at l, the history reset for a new
/// contact, the response to `r`; after the call, `take_response(r, h, out)` when the status is ok
/// (as `contact_force`: the same bits, springs_lanes.hpp). `qi`, `qj`: 3D, the two bodies' step
/// rotations; 2D, null (the 2D law takes none).
template <int Dim>
DEM_INLINE void lane_contact(const Vec<Dim>& l, double ri, double rj, const Vec<Dim>& dv, const Rot<Dim>& wi,
                             const Rot<Dim>& wj, const rollkin::StepRotation<double, Dim>* qi,
                             const rollkin::StepRotation<double, Dim>* qj, double meff, double dt, History<Dim>& h,
                             rollkin::SpringResponse<double, Dim>& r, rollkin::SpringLaneContact<double, Dim>& k) {
  if (!h.touching) h.s = rollkin::SpringHistory<double, Dim>{};
  k.x_p = Vec<Dim>::Zero();
  k.x_q = l;
  k.rho_p = ri;
  k.rho_q = rj;
  k.step = pair_step<Dim>(dv, wi, wj, dt);
  k.rot_p = qi;
  k.rot_q = qj;
  k.m_eff = meff;
  k.h = &h.s;
  k.out = &r;
}

}  // namespace dem

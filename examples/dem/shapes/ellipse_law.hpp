#pragma once
// The contact law of the driver for a pair of ellipses or ellipsoids (--shape ellipse, ellipsoid;
// docs/shapes.md): the
// common normal, overlap, contact point and curvature tensors from the contact solver
// (ellipsoid_contact.hpp, warm-started from the stored normal), the contact built by
// rollkin::make_contact, and the library's general-path spring_update (rollkin/springs.hpp,
// theory §13). The disk and sphere law is contact_law.hpp's; this file only adds the shape.
#include "../contact_law.hpp"
#include "../pair_geometry.hpp"
#include "../types.hpp"
#include "ellipsoid_contact.hpp"

#include <rollkin/contact.hpp>
#include <rollkin/springs.hpp>

#include <cmath>

namespace dem::shapes {

/// An ellipse of semi-major axis a (its bounding radius) and aspect ratio A = a/b, its major
/// axis at angle `theta` (counter-clockwise from x), centred at c.
inline Ellipsoid<2> ellipse(const Vec<2>& c, double a, double aspect, double theta) {
  Ellipsoid<2> e;
  e.centre = c;
  const double co = std::cos(theta), si = std::sin(theta);
  e.R(0, 0) = co;
  e.R(0, 1) = -si;
  e.R(1, 0) = si;
  e.R(1, 1) = co;
  e.semi_axes = Vec<2>(a, a / aspect);
  return e;
}

/// What one ellipse pair gave: the solver's status (`touching` or `separated` are normal; any
/// other stops the run) and, when touching, the law's status.
struct EllipsePairStatus {
  ContactStatus solver = ContactStatus::separated;
  rollkin::Status law = rollkin::Status::ok;
  bool touching() const { return solver == ContactStatus::touching && law == rollkin::Status::ok; }
};

/// The force of one curved pair (i, j) = (p, q) from its solved contact `ec` (p centred at 0,
/// q at l), updating the history in place as dem::contact_force does for disks and spheres
/// (same step motion, same conventions: force on j, torques about the centres from the force at
/// the contact point x^c and the law's couples). R_eff = effective_radius(K^p, K^q) at the
/// solver's points (the disks' and spheres' R* at aspect 1). A pair that is not touching leaves
/// `out` zero and `h` unchanged. Ellipses and ellipsoids: `ellipsoid_contact_force`; ovals:
/// `oval_contact_force` (oval_law.hpp).
/// @param l    branch x_j(image) − x_i (bounding circles or spheres overlap: the caller checks)
template <int Dim>
EllipsePairStatus solved_contact_force(const EllipsoidContact<Dim>& ec, const Vec<Dim>& l,
                                       const Vec<Dim>& dv, const Rot<Dim>& wi, const Rot<Dim>& wj,
                                       double meff, const rollkin::SpringLaw<double>& law,
                                       double dt, History<Dim>& h, ContactForce<Dim>& out) {
  out = ContactForce<Dim>{};
  EllipsePairStatus st;
  st.solver = ec.status;
  if (!ec.touching()) return st;
  const auto c = rollkin::make_contact(Vec<Dim>(Vec<Dim>::Zero()), l, ec.x_c, ec.n, ec.K_p, ec.K_q);
  if (!c.ok()) {
    st.law = c.status();
    return st;
  }
  if (!h.touching) h.s = rollkin::SpringHistory<double, Dim>{};
  const double r_eff = effective_radius<Dim>(ec.K_p, ec.K_q);
  const rollkin::PairMotion<double, Dim> step{Vec<Dim>::Zero(), dv * dt, wi * dt, wj * dt};
  const auto r = rollkin::spring_update<double, Dim>(law, c.value(), ec.overlap, r_eff, step, dt,
                                                     meff, h.s);
  if (!r.ok()) {
    st.law = r.status();
    return st;
  }
  take_response<Dim>(r.value_or_fallback(), h, out);
  return st;
}

/// The force of one ellipse or ellipsoid pair (i, j) = (p, q): the solver warm-started from the
/// stored normal (stopping at the first normal that proves the pair apart), then
/// `solved_contact_force`.
/// @param p, q the shapes (orientation and semi-axes; their centres are not read): p centred
///             at 0, q at l
template <int Dim>
EllipsePairStatus ellipsoid_contact_force(Ellipsoid<Dim> p, Ellipsoid<Dim> q, const Vec<Dim>& l,
                                          const Vec<Dim>& dv, const Rot<Dim>& wi,
                                          const Rot<Dim>& wj, double meff,
                                          const rollkin::SpringLaw<double>& law, double dt,
                                          History<Dim>& h, ContactForce<Dim>& out) {
  p.centre = Vec<Dim>::Zero();
  q.centre = l;
  const Vec<Dim> warm = h.touching ? h.s.n : Vec<Dim>::Zero();  // the last step's normal
  ContactSolverOptions opt;
  opt.stop_when_separated = true;  // a pair proved apart is released: its gap is not needed
  return solved_contact_force<Dim>(ellipsoid_contact<Dim>(p, q, warm, opt), l, dv, wi, wj, meff,
                                   law, dt, h, out);
}

}  // namespace dem::shapes

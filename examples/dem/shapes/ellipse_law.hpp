#pragma once
// The contact law of the driver for a pair of ellipses (--shape ellipse, docs/shapes.md): the
// common normal, overlap, contact point and curvature tensors from the contact solver
// (ellipsoid_contact.hpp, warm-started from the stored normal), the contact built by
// rollkin::make_contact, and the library's general-path spring_update (rollkin/springs.hpp,
// theory §13). The disk law is contact_law.hpp's; this file only adds the shape.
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

/// The force of one ellipse pair (i, j) = (p, q), updating the history in place as
/// dem::contact_force does for disks (same step motion, same conventions: force on j, torques
/// about the centres from the force at the contact point x^c and the law's couples). R_eff =
/// 1/(κ^p + κ^q), the curvatures of the two surfaces at their solver points x^p, x^q (the
/// disks' R* = ρ^p ρ^q/(ρ^p + ρ^q) at aspect 1). A pair that is not touching leaves `out` zero
/// and `h` unchanged.
/// @param l   branch x_j(image) − x_i (bounding circles overlap: the caller checks)
/// @param ai, aj semi-major axes; theta_i, theta_j orientations
inline EllipsePairStatus ellipse_contact_force(const Vec<2>& l, double ai, double aj,
                                               double aspect, double theta_i, double theta_j,
                                               const Vec<2>& dv, const Rot<2>& wi,
                                               const Rot<2>& wj, double meff,
                                               const rollkin::SpringLaw<double>& law, double dt,
                                               History<2>& h, ContactForce<2>& out) {
  out = ContactForce<2>{};
  const Ellipsoid<2> p = ellipse(Vec<2>::Zero(), ai, aspect, theta_i);
  const Ellipsoid<2> q = ellipse(l, aj, aspect, theta_j);
  const Vec<2> warm = h.touching ? h.s.n : Vec<2>::Zero();  // the last step's normal
  const EllipsoidContact<2> ec = ellipsoid_contact<2>(p, q, warm);
  EllipsePairStatus st;
  st.solver = ec.status;
  if (!ec.touching()) return st;
  const auto c = rollkin::make_contact(p.centre, q.centre, ec.x_c, ec.n, ec.K_p, ec.K_q);
  if (!c.ok()) {
    st.law = c.status();
    return st;
  }
  if (!h.touching) h.s = rollkin::SpringHistory<double, 2>{};
  const double r_eff = effective_radius<2>(ec.K_p, ec.K_q);  // 1/(κ^p + κ^q)
  const rollkin::PairMotion<double, 2> step{Vec<2>::Zero(), dv * dt, wi * dt, wj * dt};
  const auto r = rollkin::spring_update<double, 2>(law, c.value(), ec.overlap, r_eff, step, dt,
                                                   meff, h.s);
  if (!r.ok()) {
    st.law = r.status();
    return st;
  }
  take_response<2>(r.value_or_fallback(), h, out);
  return st;
}

}  // namespace dem::shapes

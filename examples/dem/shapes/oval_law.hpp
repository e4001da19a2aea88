#pragma once
// The contact law of the driver for a pair of four-arc ovals (--shape oval, 2D; docs/ovals.md):
// the closed-form contact (oval.hpp: normal, overlap, contact point, K^p = −P/r_i, K^q = −P/r_j
// of the arcs that carry it), then the ellipses' path (ellipse_law.hpp: rollkin::make_contact
// and the general-path spring_update).
#include "../contact_law.hpp"
#include "../types.hpp"
#include "ellipse_law.hpp"
#include "oval.hpp"

namespace dem::shapes {

/// The force of one oval pair (i, j) = (p, q), as `ellipsoid_contact_force` (no warm start: the
/// contact is closed form).
/// @param p, q the ovals (angle and shape; their centres are not read): p centred at 0, q at l
inline EllipsePairStatus oval_contact_force(OvalBody p, OvalBody q, const Vec<2>& l,
                                            const Vec<2>& dv, const Rot<2>& wi, const Rot<2>& wj,
                                            double meff, const rollkin::SpringLaw<double>& law,
                                            double dt, History<2>& h, ContactForce<2>& out) {
  p.centre = Vec<2>::Zero();
  q.centre = l;
  return solved_contact_force<2>(oval_contact(p, q), l, dv, wi, wj, meff, law, dt, h, out);
}

}  // namespace dem::shapes

#pragma once
/// @file shaped_contact.hpp
/// @brief The contact of two shaped particles as the measures' input (a curved ContactInput of
/// measure_contact.hpp): ellipses and ellipsoids from the contact solver
/// (shapes/ellipsoid_contact.hpp), four-arc ovals from their closed-form contact (shapes/oval.hpp).
/// The one rule of the measured states (analysis.hpp, from the centre line) and of the in-situ
/// probe (insitu.hpp, from the force loop's normal; docs/shapes.md).
#include "measure_contact.hpp"
#include "shapes/ellipsoid_contact.hpp"
#include "shapes/oval.hpp"
#include "types.hpp"

#include <cmath>

namespace dem {

/// One shaped particle as the measures see it: semi-axes (ovals: half-lengths) and rotation
/// body → global; `oval` for a four-arc oval (2D), null for an ellipse or ellipsoid, with
/// `angle` its major axis' angle (System::angle, the state R is built from: the force loop's
/// pose, not one rebuilt from R).
template <int Dim>
struct ShapeOf {
  const Vec<Dim>& semi_axes;
  const Mat<Dim>& R;
  const shapes::Oval* oval = nullptr;
  double angle = 0;
};

/// Fills the curved part of `in` (n, x^c, δ, K^p, K^q, or `failure`) for p centred at in.x_p and
/// q at in.x_q. Ellipses and ellipsoids: the solver started from `warm` (zero: the centre
/// line); ovals: the closed form (no start). Both particles must be ovals or neither.
template <int Dim>
void set_shaped_contact(ContactInput<Dim>& in, const ShapeOf<Dim>& p, const ShapeOf<Dim>& q,
                        const Vec<Dim>& warm = Vec<Dim>::Zero()) {
  shapes::EllipsoidContact<Dim> ec;
  bool done = false;
  if constexpr (Dim == 2) {
    if (p.oval && q.oval) {  // ovals: the closed-form contact of their arcs
      const auto pose = [](const ShapeOf<2>& s, const Vec<2>& at) {
        shapes::OvalBody o;
        o.centre = at;
        o.angle = s.angle;
        o.shape = *s.oval;
        return o;
      };
      ec = shapes::oval_contact(pose(p, in.x_p), pose(q, in.x_q));
      done = true;
    }
  }
  if (!done) {
    shapes::Ellipsoid<Dim> bp, bq;
    bp.centre = in.x_p;
    bp.R = p.R;
    bp.semi_axes = p.semi_axes;
    bq.centre = in.x_q;
    bq.R = q.R;
    bq.semi_axes = q.semi_axes;
    ec = shapes::ellipsoid_contact<Dim>(bp, bq, warm);
  }
  in.curved = true;
  in.n = ec.n;
  in.x_c = ec.x_c;
  in.overlap = ec.overlap;
  in.K_p = ec.K_p;
  in.K_q = ec.K_q;
  if (!ec.touching()) in.failure = shapes::status_name(ec.status);
}

}  // namespace dem

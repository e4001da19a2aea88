#pragma once
// Kuhn's four-arc ovals (2D; docs/ovals.md): a convex, tangent-continuous
// outline of two end arcs of radius r1 and two side arcs of radius r2 ≥ r1, symmetric about both
// body axes, with a piecewise-constant curvature (1/r1, 1/r2). The outline in body coordinates
// (arc centres, radii, the ranges of their outward normals), the support point and curvature at
// a normal, area and polar moment in closed form, and the contact of two ovals in closed form:
// normal n out of p into q, overlap, contact point, K^p and K^q (theory §1), in the contact
// solver's result type (ellipsoid_contact.hpp).
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <rollkin/curvature.hpp>

#include "../types.hpp"
#include "ellipsoid_contact.hpp"

namespace dem::shapes {

/// One circular arc of an outline: centre (body frame) and radius; its outward normals have the
/// angles [from, to] (radians, from < to).
struct OvalArc {
  Vec<2> centre;
  double radius;
  double from, to;
};

/// A four-arc oval in body coordinates, its major axis along e1. Arc 0 is the end arc at +e1
/// (centre (e, 0), radius r1, normals in [−φ0, φ0]), arc 1 the side arc at +e2 (centre (0, −f),
/// r2, [φ0, π − φ0]), arcs 2 and 3 their mirror images (normals [π − φ0, π + φ0] and
/// [π + φ0, 2π − φ0]). Tangent continuity puts each junction on the line of the two arcs'
/// centres: e = (r2 − r1) cos φ0, f = (r2 − r1) sin φ0, so a = r1 + e, b = r2 − f.
/// r1 = r2 is a disk (e = f = 0; φ0 is then immaterial).
struct Oval {
  double r1 = 1, r2 = 1;  ///< end and side radii, 0 < r1 ≤ r2
  double phi0 = 0.25 * 3.14159265358979323846;  ///< the junctions' normal angle, in (0, π/2)

  double e() const { return (r2 - r1) * std::cos(phi0); }  ///< the end arcs' centres: (±e, 0)
  double f() const { return (r2 - r1) * std::sin(phi0); }  ///< the side arcs' centres: (0, ∓f)
  double a() const { return r1 + e(); }                    ///< half-length, major axis
  double b() const { return r2 - f(); }                    ///< half-length, minor axis
  /// The farthest outline point from the centre is an end of the major axis: a.
  double bounding_radius() const { return a(); }

  OvalArc arc(int k) const {
    constexpr double pi = 3.14159265358979323846;
    const double ee = e(), ff = f();
    switch (k & 3) {
      case 0:
        return {Vec<2>(ee, 0), r1, -phi0, phi0};
      case 1:
        return {Vec<2>(0, -ff), r2, phi0, pi - phi0};
      case 2:
        return {Vec<2>(-ee, 0), r1, pi - phi0, pi + phi0};
      default:
        return {Vec<2>(0, ff), r2, pi + phi0, 2 * pi - phi0};
    }
  }
  /// The arc whose normal range holds the body-frame normal angle phi (a junction: the arc
  /// after it, counter-clockwise).
  int arc_of(double phi) const {
    constexpr double two_pi = 2 * 3.14159265358979323846;
    double psi = std::fmod(phi + phi0, two_pi);
    if (psi < 0) psi += two_pi;
    if (psi < 2 * phi0) return 0;
    if (psi < 0.5 * two_pi) return 1;
    if (psi < 0.5 * two_pi + 2 * phi0) return 2;
    return 3;
  }

  /// Area: per quadrant, the side arc's sector (apex (0, −f), normals φ0..π/2) less its part
  /// below e1, the triangle (0, −f), (e, 0), 0, plus the end arc's sector (apex (e, 0), normals
  /// 0..φ0): `2 r1² φ0 + 2 r2² (π/2 − φ0) − 2 e f`.
  double area() const {
    constexpr double half_pi = 0.5 * 3.14159265358979323846;
    return 2 * r1 * r1 * phi0 + 2 * r2 * r2 * (half_pi - phi0) - 2 * e() * f();
  }
  /// Polar moment of area about the centre, ∫|x|² dA, from the pieces of `area()`: a sector of
  /// apex c, radius r and angle Δ gives `|c|² r²Δ/2 + 2 c·S + r⁴Δ/4`, S = ∫(x − c) dA its first
  /// moment about the apex; the right triangle of legs e, f at the centre `e f (e² + f²)/12`.
  double polar_moment() const {
    constexpr double half_pi = 0.5 * 3.14159265358979323846;
    const double ee = e(), ff = f(), ds = half_pi - phi0;
    const double side = ff * ff * r2 * r2 * ds / 2 - 2 * ff * r2 * r2 * r2 * std::cos(phi0) / 3 +
                        r2 * r2 * r2 * r2 * ds / 4;
    const double end = ee * ee * r1 * r1 * phi0 / 2 + 2 * ee * r1 * r1 * r1 * std::sin(phi0) / 3 +
                       r1 * r1 * r1 * r1 * phi0 / 4;
    return 4 * (side + end - ee * ff * (ee * ee + ff * ff) / 12);
  }
};

/// The oval of half-lengths a ≥ b and end radius r1 (0 < r1 < b, or r1 = b = a: the disk):
/// tangent continuity gives `r2 = (a² − 2 a r1 + b²) / (2 (b − r1))`. Anything else gives an
/// oval of NaN radii, which `valid` rejects.
inline Oval oval_from_axes(double a, double b, double r1) {
  Oval o;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(a > 0 && b > 0 && r1 > 0 && b <= a && r1 <= b && std::isfinite(a))) {
    o.r1 = o.r2 = o.phi0 = nan;
  } else if (r1 == b) {  // a stadium (r2 = ∞) unless a = b
    if (a == b) {
      o.r1 = o.r2 = a;
    } else {
      o.r1 = o.r2 = o.phi0 = nan;
    }
  } else {
    o.r1 = r1;
    o.r2 = (a * a - 2 * a * r1 + b * b) / (2 * (b - r1));
    o.phi0 = std::atan2(o.r2 - b, a - r1);
  }
  return o;
}

/// The driver's oval of half-length a and aspect ratio A = a/b ≥ 1: the end arcs of the
/// ellipse of the same half-lengths (its radius of curvature there, r1 = b²/a = a/A²), so
/// `r2 = a (1 + A)/2` and `tan φ0 = f/e = A (A + 2) / (2 (A + 1))` (docs/ovals.md says why this
/// choice); in this form, well-conditioned as A → 1, the disk of radius a.
inline Oval oval_of_aspect(double a, double aspect) {
  if (!(a > 0 && aspect >= 1 && std::isfinite(a) && std::isfinite(aspect)))
    return oval_from_axes(-1, -1, -1);  // NaN radii
  Oval o;
  o.r1 = a / (aspect * aspect);
  o.r2 = 0.5 * a * (1 + aspect);
  o.phi0 = std::atan2(aspect * (aspect + 2), 2 * (aspect + 1));
  return o;
}

/// Radii finite, 0 < r1 ≤ r2, 0 < φ0 < π/2.
inline bool valid(const Oval& o) {
  return std::isfinite(o.r1) && std::isfinite(o.r2) && o.r1 > 0 && o.r2 >= o.r1 && o.phi0 > 0 &&
         o.phi0 < 0.5 * 3.14159265358979323846;
}

/// An oval with its pose: centre and the counter-clockwise angle of its major axis.
struct OvalBody {
  Vec<2> centre = Vec<2>::Zero();
  double angle = 0;
  Oval shape;
  Mat<2> rotation() const {
    const double c = std::cos(angle), s = std::sin(angle);
    return (Mat<2>() << c, -s, s, c).finished();
  }
};

/// The outline point of a posed oval whose outward normal is the global unit vector n, the arc
/// that owns it and that arc's radius (the curvature there is 1/radius).
struct OvalSupport {
  Vec<2> point;  ///< global
  int arc;
  double radius;
};
inline OvalSupport oval_support(const OvalBody& o, const Vec<2>& n) {
  const int k = o.shape.arc_of(std::atan2(n(1), n(0)) - o.angle);
  const OvalArc arc = o.shape.arc(k);
  return {Vec<2>(o.centre + o.rotation() * arc.centre + arc.radius * n), k, arc.radius};
}

/// The contact of two ovals, as the ellipse solver's (the fields and statuses of
/// EllipsoidContact), with the arcs that carry it.
struct OvalContact : EllipsoidContact<2> {
  int arc_p = -1, arc_q = -1;  ///< the arcs of p and q that hold x^p and x^q
};

namespace detail {
/// `a × b` of planar vectors.
inline double cross2(const Vec<2>& a, const Vec<2>& b) { return a(0) * b(1) - a(1) * b(0); }

/// A posed oval's arcs in global axes, with one sine and cosine each of the angle and of φ0:
/// centres, radii, and the junctions' unit normals; arc k's normals run from junction[k + 3]
/// to junction[k] (mod 4), counter-clockwise, less than π apart.
struct PosedArcs {
  Vec<2> centre[4], junction[4];
  double radius[4];
};
inline PosedArcs posed_arcs(const OvalBody& o) {
  const Mat<2> R = o.rotation();
  const double c = std::cos(o.shape.phi0), s = std::sin(o.shape.phi0), d = o.shape.r2 - o.shape.r1;
  const double e = d * c, f = d * s;  // Oval::e(), Oval::f()
  PosedArcs a;
  const Vec<2> body[4] = {Vec<2>(e, 0), Vec<2>(0, -f), Vec<2>(-e, 0), Vec<2>(0, f)};
  const Vec<2> junction[4] = {Vec<2>(c, s), Vec<2>(-c, s), Vec<2>(-c, -s), Vec<2>(c, -s)};
  for (int k = 0; k < 4; ++k) {
    a.centre[k] = o.centre + R * body[k];
    a.junction[k] = R * junction[k];
    a.radius[k] = k % 2 == 0 ? o.shape.r1 : o.shape.r2;
  }
  return a;
}
/// n in arc k's normal range, to `tol` (a cross product: the ranges are narrower than π).
inline bool holds(const PosedArcs& a, int k, const Vec<2>& n, double tol) {
  return cross2(a.junction[(k + 3) & 3], n) >= -tol && cross2(n, a.junction[k]) >= -tol;
}
}  // namespace detail

/// The contact of ovals p and q in closed form (docs/ovals.md). For arcs i of p and j of q, of
/// global centres C_i, C_j, the common normal is n = (C_j − C_i)/|C_j − C_i|, valid when n is in
/// arc i's normal range and −n in arc j's; the overlap is δ = r_i + r_j − |C_j − C_i|. The
/// support-function overlap `o(n) = h^p(n) + h^q(−n) − n·(x_q − x_p)` is C¹ for G1 outlines and
/// equals `r_i + r_j − n·(C_j − C_i)` where arcs i, j own n, −n, so its minimum over directions
/// (the contact of two convex bodies: minus their distance, or the penetration depth) is at a
/// valid pair's normal, and it is the valid pair of the *smallest* δ; the others are local
/// minima of o (crossed ovals) or its maxima. Statuses as the ellipse solver's: `touching`
/// (0 ≤ δ ≤ depth_limit (r_i + r_j)), `separated` (overlap = minus the gap), `too_deep`,
/// `invalid_shape`, and `no_common_normal` if no pair is valid (not reached for G1 outlines:
/// tested by sampling).
inline OvalContact oval_contact(const OvalBody& p, const OvalBody& q,
                                const ContactSolverOptions& opt = {}) {
  OvalContact c;
  const auto finite = [](const OvalBody& o) {
    return std::isfinite(o.centre(0)) && std::isfinite(o.centre(1)) && std::isfinite(o.angle);
  };
  if (!valid(p.shape) || !valid(q.shape) || !finite(p) || !finite(q)) return c;  // invalid_shape
  const detail::PosedArcs ap = detail::posed_arcs(p), aq = detail::posed_arcs(q);
  const double tol = 1e-12;  // on the cross products with the junctions' normals
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec<2> d = aq.centre[j] - ap.centre[i];
      const double dist = d.norm();
      if (!(dist > 0)) continue;  // concentric arcs: no normal (δ = r_i + r_j, too deep anyway)
      const Vec<2> n = d / dist;
      const double delta = ap.radius[i] + aq.radius[j] - dist;
      if (delta >= best || !detail::holds(ap, i, n, tol) || !detail::holds(aq, j, Vec<2>(-n), tol))
        continue;
      best = delta;
      c.n = n;
      c.overlap = delta;
      c.arc_p = i;
      c.arc_q = j;
      c.x_p = ap.centre[i] + ap.radius[i] * n;
      c.x_q = aq.centre[j] - aq.radius[j] * n;
    }
  if (c.arc_p < 0) {
    c.status = ContactStatus::no_common_normal;
    return c;
  }
  c.x_c = 0.5 * (c.x_p + c.x_q);
  const double rp = ap.radius[c.arc_p], rq = aq.radius[c.arc_q];
  if (c.overlap < 0) {
    c.status = ContactStatus::separated;
    return c;
  }
  if (c.overlap > opt.depth_limit * (rp + rq)) {
    c.status = ContactStatus::too_deep;
    return c;
  }
  c.K_p = rollkin::sphere_curvature(rp, c.n);
  c.K_q = rollkin::sphere_curvature(rq, c.n);
  c.status = ContactStatus::touching;
  return c;
}

}  // namespace dem::shapes

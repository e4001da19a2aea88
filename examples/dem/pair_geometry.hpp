#pragma once
// The geometry of two touching disks or spheres, the one rule shared by the contact law
// (the contact law's touching test) and the measures (measure.hpp).
//
// For particle i at x_i and the image of j at x_j (the branch l = x_j - x_i, of length r):
// the normal n = l / r points from i to j, the overlap is delta = R_i + R_j - r, and the contact
// point sits at mid-overlap on the branch, at the lever lengths a_i = R_i - delta/2 from i and
// a_j = R_j - delta/2 from j: x^c = x_i + a_i n. Since a_i + a_j = r, a rigid motion of the pair
// moves both particles' material points at x^c alike (zero sliding velocity).
//
// The caller normalises l: the force loop multiplies by 1/r (one division per pair), the
// analysis divides each component by r. The two agree to the last bit or so; each keeps its own
// so that the driver's results stay bitwise what they were.
#include "types.hpp"

namespace dem {

/// Overlap of two spheres of radii ri, rj whose centres are r apart (> 0: they overlap); T is a
/// double.
template <class T>
DEM_INLINE T overlap(T ri, T rj, T r) {
  return ri + rj - r;
}

/// Normal, overlap and lever lengths of a touching pair (see the file comment).
template <int Dim>
struct PairGeometry {
  Vec<Dim> n;     ///< unit normal, from i to j
  double delta;   ///< overlap R_i + R_j - r
  double a_i;     ///< distance from x_i to the contact point along n
  double a_j;     ///< distance from x_j to the contact point along -n

  /// The contact point, given the centre of i.
  Vec<Dim> contact_point(const Vec<Dim>& x_i) const { return x_i + a_i * n; }
};

/// Pair geometry from the unit normal n = l / r (from i to j) and the centre distance r > 0.
template <int Dim>
DEM_INLINE PairGeometry<Dim> pair_geometry(const Vec<Dim>& n, double r, double ri, double rj) {
  PairGeometry<Dim> g;
  g.n = n;
  g.delta = overlap(ri, rj, r);
  g.a_i = ri - 0.5 * g.delta;
  g.a_j = rj - 0.5 * g.delta;
  return g;
}

/// The effective radius of a curved contact from its curvature tensors (theory §1),
/// `R_eff = −(D−1)/tr(K^p + K^q)`: for disks and spheres R* = ρ^p ρ^q/(ρ^p + ρ^q); in 2D it is
/// `−(K^p + K^q)⁺` on the tangent exactly (theory §3.6), so there Type 3 = R_eff (Type 1 × n)
/// plus the sliding coupling. The ellipse law's R_eff and the measures' (measure_contact.hpp).
template <int Dim>
double effective_radius(const Mat<Dim>& K_p, const Mat<Dim>& K_q) {
  return -double(Dim - 1) / (K_p + K_q).trace();
}

}  // namespace dem

#pragma once
// Contact detection between two ellipses (2D) or ellipsoids (3D): the common normal found by
// maximising the separating-axis gap over the unit normal, by safeguarded Newton steps on the
// circle/sphere (docs/shapes-details.md has the formulation, why it was chosen and the tolerance;
// docs/shapes.md the statuses and the caveats). The result gives what rollkin::make_contact takes: normal n out of p into q,
// contact point, and K^p, K^q from the library's curvature helper (theory §1).
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "../types.hpp"
#include "ellipsoid.hpp"

namespace dem::shapes {

/// What the solver found. Only `touching` is a contact; every other status comes with no
/// contact to use (the fields are the last iterate, for diagnostics).
enum class ContactStatus {
  touching,   ///< converged, overlap δ ≥ 0 within the depth limit: a contact
  separated,  ///< the bodies do not touch (overlap < 0 is minus their gap, or minus a lower bound
              ///< of it: bounding spheres apart, `stop_when_separated`)
  too_deep,   ///< converged, but δ > depth_limit · (smallest principal radius of Ρ^p + Ρ^q):
              ///< the common normal is ill-conditioned or not unique
  not_converged,  ///< the iteration limit was reached before the tolerance
  invalid_shape,  ///< a semi-axis ≤ 0, a NaN/Inf, a rotation that is not proper, or a warm-start
                  ///< normal that is not a unit vector
  no_common_normal,  ///< ovals (oval.hpp): no pair of arcs has a valid common normal
};

inline const char* status_name(ContactStatus s) {
  switch (s) {
    case ContactStatus::touching:
      return "touching";
    case ContactStatus::separated:
      return "separated";
    case ContactStatus::too_deep:
      return "too_deep";
    case ContactStatus::not_converged:
      return "not_converged";
    case ContactStatus::invalid_shape:
      return "invalid_shape";
    case ContactStatus::no_common_normal:
      return "no_common_normal";
  }
  return "?";
}

struct ContactSolverOptions {
  /// Convergence: `|P (x^q − x^p)| ≤ tolerance · L`, L the larger bounding radius: the two
  /// surface points lie on one common normal to that relative distance.
  double tolerance = 1e-11;
  int max_iterations = 40;  ///< Newton steps (each with at most 30 halvings of its length)
  /// `too_deep` when δ > depth_limit · λ_min(Ρ^p + Ρ^q) (principal radii of curvature summed):
  /// there the gap's Hessian on the sphere, −(Ρ^p + Ρ^q − δ P), loses definiteness.
  double depth_limit = 0.5;
  /// Stop with `separated` at the first normal n where g(n) exceeds its rounding bound: any
  /// such n proves the bodies apart (separating-axis theorem), so a pair is never rejected that
  /// touches. `overlap` is then minus a lower bound of the gap, −g(n), not the exact gap. The
  /// driver's force law sets it (it only needs to know that the pair is apart).
  bool stop_when_separated = false;
};

/// The contact of two bodies p and q.
template <int Dim>
struct EllipsoidContact {
  ContactStatus status = ContactStatus::invalid_shape;
  Vec<Dim> n = Vec<Dim>::Unit(0);  ///< common unit normal, out of p into q
  double overlap = 0;              ///< δ = n·(x^p − x^q): > 0 overlapping, < 0 minus the gap
  Vec<Dim> x_p = Vec<Dim>::Zero(), x_q = Vec<Dim>::Zero();  ///< the surface points (global)
  Vec<Dim> x_c = Vec<Dim>::Zero();                          ///< contact point: their midpoint
  Mat<Dim> K_p = Mat<Dim>::Zero(), K_q = Mat<Dim>::Zero();  ///< curvature tensors at x^p, x^q
  int iterations = 0;
  double residual = 0;  ///< |P (x^q − x^p)| / L at the last iterate
  bool touching() const { return status == ContactStatus::touching; }
};

namespace detail {

/// An orthonormal basis of the tangent space of the unit circle/sphere at n (columns).
template <int Dim>
Eigen::Matrix<double, Dim, Dim - 1> tangent_basis(const Vec<Dim>& n) {
  Eigen::Matrix<double, Dim, Dim - 1> T;
  if constexpr (Dim == 2) {
    T.col(0) = Vec<2>(-n(1), n(0));
  } else {
    Eigen::Index k = 0;
    n.cwiseAbs().minCoeff(&k);
    const Vec<3> t1 = Vec<3>::Unit(k).cross(n).normalized();
    T.col(0) = t1;
    T.col(1) = n.cross(t1);
  }
  return T;
}

/// Smallest eigenvalue of a symmetric 1×1 or 2×2 matrix.
template <int N>
double min_eigenvalue(const Eigen::Matrix<double, N, N>& M) {
  if constexpr (N == 1) {
    return M(0, 0);
  } else {
    const double m = 0.5 * (M(0, 0) + M(1, 1)), d = 0.5 * (M(0, 0) - M(1, 1));
    return m - std::sqrt(d * d + M(0, 1) * M(1, 0));
  }
}

/// The exponential map of the unit circle/sphere: n moved along the tangent t by |t| radians.
template <int Dim>
Vec<Dim> move_on_sphere(const Vec<Dim>& n, const Vec<Dim>& t) {
  const double a = t.norm();
  if (!(a > 0)) return n;
  return (std::cos(a) * n + (std::sin(a) / a) * t).normalized();
}

/// The gap along a trial normal n and its gradient on the sphere (docs/shapes-details.md):
/// `g(n) = n·(c^q − c^p) − h^p(n) − h^q(−n) = n·(x^q − x^p)`, `∇g = P (x^q − x^p)`.
template <int Dim>
struct GapAt {
  Vec<Dim> x_p, x_q, grad;
  double g;
  Mat<Dim> radii;  ///< Ρ^p + Ρ^q
};

template <int Dim>
GapAt<Dim> gap_at(const Ellipsoid<Dim>& p, const Mat<Dim>& Bp, const Ellipsoid<Dim>& q,
                  const Mat<Dim>& Bq, const Vec<Dim>& n) {
  const Support<Dim> sp = support<Dim>(Bp, n), sq = support<Dim>(Bq, -n);
  GapAt<Dim> e;
  e.x_p = p.centre + sp.offset;
  e.x_q = q.centre + sq.offset;
  const Vec<Dim> r = e.x_q - e.x_p;
  e.g = n.dot(r);
  e.grad = r - e.g * n;
  e.radii = sp.radii + sq.radii;
  return e;
}

}  // namespace detail

/// The contact of ellipsoids p and q (docs/shapes-details.md): maximise the gap g(n) over unit n by
/// Newton steps on the sphere (the modified step `(Ρ^p + Ρ^q)⁻¹ ∇g` where the Hessian is not
/// safely definite), with a backtracking line search that never lets g decrease, from `warm`
/// (the last step's normal; zero: the centre line). A pair whose bounding spheres do not
/// overlap is `separated` without iterating (overlap: minus a lower bound of the gap).
template <int Dim>
EllipsoidContact<Dim> ellipsoid_contact(
    const Ellipsoid<Dim>& p, const Ellipsoid<Dim>& q,
    const typename Ellipsoid<Dim>::Point& warm = Ellipsoid<Dim>::Point::Zero(),
    const ContactSolverOptions& opt = {}) {
  using Tangent = Eigen::Matrix<double, Dim - 1, 1>;
  using TangentMat = Eigen::Matrix<double, Dim - 1, Dim - 1>;
  EllipsoidContact<Dim> c;
  const bool warm_given = warm.squaredNorm() > 0;
  if (!valid(p) || !valid(q) || !((warm - warm).array() == 0.0).all() ||
      (warm_given && std::abs(warm.norm() - 1.0) > 1e-6))
    return c;  // invalid_shape
  const double L = std::max(p.bounding_radius(), q.bounding_radius());
  const Vec<Dim> d = q.centre - p.centre;
  const double dist = d.norm();
  Vec<Dim> n = warm_given ? Vec<Dim>(warm.normalized())
                          : (dist > 0 ? Vec<Dim>(d / dist) : Vec<Dim>(Vec<Dim>::Unit(0)));
  if (dist > p.bounding_radius() + q.bounding_radius()) {
    c.status = ContactStatus::separated;
    c.n = d / dist;
    c.overlap = p.bounding_radius() + q.bounding_radius() - dist;
    return c;
  }
  const Mat<Dim> Bp = p.support_matrix(), Bq = q.support_matrix();
  detail::GapAt<Dim> e = detail::gap_at(p, Bp, q, Bq, n);
  const double slack = 64 * std::numeric_limits<double>::epsilon() * (dist + 2 * L);
  int it = 0;
  for (; it < opt.max_iterations && e.grad.norm() > opt.tolerance * L; ++it) {
    if (opt.stop_when_separated && e.g > slack) break;  // proved apart: separated below
    const auto T = detail::tangent_basis<Dim>(n);
    const TangentMat radii = T.transpose() * e.radii * T;  // positive definite for ellipsoids
    const TangentMat hessian = radii + e.g * TangentMat::Identity();  // −Hess g
    const bool newton = detail::min_eigenvalue(hessian) > 0.25 * detail::min_eigenvalue(radii);
    const Tangent b = T.transpose() * e.grad;
    const Tangent s = (newton ? hessian : radii).inverse() * b;
    Vec<Dim> t = T * s;
    if (t.norm() > 0.5) t *= 0.5 / t.norm();  // at most half a radian per step
    const double slope = t.dot(e.grad);       // > 0: an ascent direction
    detail::GapAt<Dim> trial = e;
    Vec<Dim> n_trial = n;
    double alpha = 1;
    for (int halvings = 0; halvings < 30; ++halvings, alpha *= 0.5) {
      n_trial = detail::move_on_sphere<Dim>(n, alpha * t);
      trial = detail::gap_at(p, Bp, q, Bq, n_trial);
      if (trial.g >= e.g + 1e-4 * alpha * slope - slack) break;
    }
    n = n_trial;
    e = trial;
  }
  c.n = n;
  c.overlap = -e.g;
  c.x_p = e.x_p;
  c.x_q = e.x_q;
  c.x_c = 0.5 * (e.x_p + e.x_q);
  c.iterations = it;
  c.residual = e.grad.norm() / L;
  if (opt.stop_when_separated && e.g > slack) {
    c.status = ContactStatus::separated;
    return c;
  }
  if (!(c.residual <= opt.tolerance)) {
    c.status = ContactStatus::not_converged;
    return c;
  }
  if (e.g > 0) {
    c.status = ContactStatus::separated;
    return c;
  }
  const auto T = detail::tangent_basis<Dim>(n);
  const double radius_min = detail::min_eigenvalue(TangentMat(T.transpose() * e.radii * T));
  if (c.overlap > opt.depth_limit * radius_min) {
    c.status = ContactStatus::too_deep;
    return c;
  }
  c.K_p = curvature_at_normal(p, n);
  c.K_q = curvature_at_normal(q, Vec<Dim>(-n));
  if (!((c.K_p - c.K_p).array() == 0.0).all() || !((c.K_q - c.K_q).array() == 0.0).all())
    return c;  // invalid_shape: finite semi-axes whose curvature overflows
  c.status = ContactStatus::touching;
  return c;
}

}  // namespace dem::shapes

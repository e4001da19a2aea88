#pragma once
// The contact law of the driver: a linear spring-dashpot (LAMMPS gran/hooke/history-like) with
// Coulomb friction and an objective tangential history, evaluated once per touching pair and
// step. Changing the law means changing this file (and the parameters that fill ContactLaw).
//
// Conventions: for a pair (i, j) with branch l = x_j(image) - x_i, the normal, overlap and lever
// lengths are those of pair_geometry.hpp; the force returned is the force on j from i (normal
// part >= 0 along n: no cohesion).
#include "pair_geometry.hpp"
#include "types.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dem {

/// Tangential spring state: a scalar along t = perp(n) in 2D (frame-attached, hence objective),
/// a vector in the tangent plane in 3D.
template <int Dim>
using Tan = Eigen::Matrix<double, Dim == 2 ? 1 : 3, 1>;

/// Contact law parameters (LAMMPS gran/hooke/history-like).
struct ContactLaw {
  double kn = 1e5;       ///< normal stiffness
  double kt = 1e5;       ///< tangential stiffness
  double mu = 0.5;       ///< Coulomb friction coefficient
  double gamma_n = 200;  ///< normal viscous damping, force = gamma_n * m_eff * v_n (LAMMPS meaning)
  double gamma_t = 100;  ///< tangential viscous damping (not applied while sliding)
};

/// Per-contact history carried by a neighbour-list entry.
template <int Dim>
struct History {
  Tan<Dim> xi = Tan<Dim>::Zero();     ///< tangential spring displacement
  Vec<Dim> n_old = Vec<Dim>::Zero();  ///< normal at the previous step (3D objective update)
  std::int32_t touching = 0;          ///< 1 if in contact at the last force evaluation
  std::int32_t sliding = 0;           ///< 1 if at the Coulomb limit
};

/// Result of one contact evaluation.
template <int Dim>
struct ContactForce {
  Vec<Dim> f = Vec<Dim>::Zero();  ///< force on j from i
  Rot<Dim> ti = Rot<Dim>::Zero(); ///< torque on i
  Rot<Dim> tj = Rot<Dim>::Zero(); ///< torque on j
  double fn = 0;                  ///< normal force magnitude
};

namespace detail {
/// e3 x a: the 2D vector a turned by +90 degrees.
inline Vec<2> perp(const Vec<2>& a) { return Vec<2>(-a.y(), a.x()); }
}  // namespace detail

/// One contact evaluation, updating the history in place.
/// @param l   branch vector x_j(image) - x_i, with |l| < ri + rj (caller checks)
/// @param r   |l|
/// @param dv  v_j + L x_j(image) - (v_i + L x_i): relative velocity of the centres
/// @param wi, wj angular velocities
/// @param meff m_i m_j / (m_i + m_j)
template <int Dim>
DEM_INLINE void contact_force(const Vec<Dim>& l, double r, double ri, double rj, const Vec<Dim>& dv,
                              const Rot<Dim>& wi, const Rot<Dim>& wj, double meff,
                              const ContactLaw& law, double dt, History<Dim>& h,
                              ContactForce<Dim>& out) {
  const PairGeometry<Dim> g = pair_geometry<Dim>(l * (1.0 / r), r, ri, rj);
  const Vec<Dim>& n = g.n;
  const double delta = g.delta, ai = g.a_i, aj = g.a_j;
  double fn_mag;
  if constexpr (Dim == 2) {
    const Vec<2> t = detail::perp(n);
    const double arm_w = ai * wi(0) + aj * wj(0);
    // contact-point relative velocity: dv + wj x (-aj n) - wi x (ai n) = dv - (ai wi + aj wj) t
    const double vn = dv.dot(n);
    const double vt = dv.dot(t) - arm_w;
    fn_mag = std::max(0.0, law.kn * delta - law.gamma_n * meff * vn);
    if (!h.touching) h.xi(0) = 0;
    h.xi(0) += vt * dt;
    double ft = -law.kt * h.xi(0);
    const double fmax = law.mu * fn_mag;
    h.sliding = 0;
    if (std::abs(ft) > fmax) {
      ft = std::copysign(fmax, ft);
      h.xi(0) = -ft / law.kt;
      h.sliding = 1;
    } else {
      ft -= law.gamma_t * meff * vt;
      if (std::abs(ft) > fmax) ft = std::copysign(fmax, ft);
    }
    out.f = fn_mag * n + ft * t;
    out.ti(0) = -ai * ft;
    out.tj(0) = -aj * ft;
  } else {
    const Vec<3> arm_w = ai * wi + aj * wj;
    const Vec<3> vc = dv - arm_w.cross(n);
    const double vn = vc.dot(n);
    const Vec<3> vt = vc - vn * n;
    fn_mag = std::max(0.0, law.kn * delta - law.gamma_n * meff * vn);
    if (h.touching) {
      // Objective update: rotate the stored spring with the contact frame, by the rotation
      // vector dphi = (rotation of the normal) + (mean spin about it) dt, using the Cayley
      // form R x = x + 2/(1+|a|^2) (a x x + a x (a x x)), a = dphi/2, which is exactly
      // orthogonal (|xi| kept to round-off, no sqrt); then drop the O(dphi^3) normal
      // component left because the Cayley angle differs from |dphi| at third order (this
      // changes |xi| only at O(dphi^6)). A rigidly rotating pair keeps |xi| and turns it with
      // the pair.
      const Vec<3> a = 0.5 * (h.n_old.cross(n) + (0.5 * dt * (wi + wj).dot(n)) * n);
      const Vec<3> ax = a.cross(h.xi);
      Vec<3> x = h.xi + (2.0 / (1.0 + a.squaredNorm())) * (ax + a.cross(ax));
      h.xi = x - x.dot(n) * n;
    } else {
      h.xi.setZero();
    }
    h.n_old = n;
    h.xi += vt * dt;
    Vec<3> ft = -law.kt * h.xi;
    const double fmax = law.mu * fn_mag;
    const double fs2 = ft.squaredNorm();
    h.sliding = 0;
    if (fs2 > fmax * fmax) {
      const double s = fmax / std::sqrt(fs2);
      ft *= s;
      h.xi *= s;
      h.sliding = 1;
    } else {
      ft -= law.gamma_t * meff * vt;
      const double f2 = ft.squaredNorm();
      if (f2 > fmax * fmax) ft *= fmax / std::sqrt(f2);
    }
    out.f = fn_mag * n + ft;
    const Vec<3> nft = n.cross(ft);
    out.ti = -ai * nft;
    out.tj = -aj * nft;
  }
  out.fn = fn_mag;
  h.touching = 1;
}

}  // namespace dem

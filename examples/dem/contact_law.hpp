#pragma once
// The contact law of the driver: a linear spring-dashpot (LAMMPS gran/hooke/history-like) with
// Coulomb friction and an objective tangential history, evaluated once per touching pair and
// step. Changing the law means changing this file (and the parameters that fill ContactLaw).
//
// Conventions: for a pair (i, j) with branch l = x_j(image) - x_i, the normal, overlap and lever
// lengths are those of pair_geometry.hpp; the force returned is the force on j from i (normal
// part >= 0 along n: no cohesion).
#include "lanes.hpp"
#include "pair_geometry.hpp"
#include "types.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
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

/// A touching pair's inputs to the 3D law, for one pair (T = double) or several side by side
/// (T = lanes::Pack, one lane per pair).
template <class T>
struct PairIn {
  T l[3];         ///< branch x_j(image) - x_i, |l| < ri + rj
  T r;            ///< |l|
  T dv[3];        ///< relative centre velocity v_j + L x_j(image) - (v_i + L x_i)
  T wi[3], wj[3]; ///< angular velocities
  T ri, rj;       ///< radii
  T meff;         ///< m_i m_j / (m_i + m_j)
  T xi[3];        ///< tangential spring (History::xi)
  T n_old[3];     ///< previous normal (History::n_old)
  T touching;     ///< 1 if in contact at the previous evaluation, else 0
};

/// The 3D law's results for the pairs of a PairIn: force, torques and the new history.
template <class T>
struct PairOut {
  T f[3];          ///< force on j from i
  T ti[3], tj[3];  ///< torques on i and j
  T fn;            ///< normal force magnitude
  T xi[3];         ///< new tangential spring
  T n[3];          ///< the normal (the next n_old)
  T sliding;       ///< 1 if at the Coulomb limit, else 0
};

/// The 3D contact law, for one pair (T = double) or side by side (T = lanes::Pack). Both
/// sides of each choice are computed and one is selected per lane (the rare sliding side only
/// if a lane needs it); the selected side is exactly what the branchy form computes, and a lane
/// of a Pack exactly what a double computes. (The 2D law is contact_force's.)
template <class T>
DEM_INLINE void contact_lanes(const PairIn<T>& in, const ContactLaw& law, double dt,
                              PairOut<T>& out) {
  using lanes::select;
  const double kn = law.kn, kt = law.kt, mu = law.mu, gn = law.gamma_n, gt = law.gamma_t;
  const T inv_r = 1.0 / in.r;
  // pair_geometry (pair_geometry.hpp), lane by lane
  const T delta = overlap(in.ri, in.rj, in.r);
  const T ai = in.ri - 0.5 * delta, aj = in.rj - 0.5 * delta;
  const auto touched = in.touching != 0.0;
  const T one = lanes::splat(1.0, in.r), zero = lanes::splat(0.0, in.r);
  const T* n = out.n;
  T ws[3], arm[3];
  for (int d = 0; d < 3; ++d) {
    out.n[d] = in.l[d] * inv_r;
    ws[d] = in.wi[d] + in.wj[d];
    arm[d] = ai * in.wi[d] + aj * in.wj[d];
  }
  // contact-point relative velocity vc = dv - (ai wi + aj wj) x n, normal and tangential
  const T vc[3] = {in.dv[0] - (arm[1] * n[2] - arm[2] * n[1]),
                   in.dv[1] - (arm[2] * n[0] - arm[0] * n[2]),
                   in.dv[2] - (arm[0] * n[1] - arm[1] * n[0])};
  const T vn = (vc[0] * n[0] + vc[1] * n[1]) + vc[2] * n[2];
  const T fn = lanes::max0(kn * delta - gn * in.meff * vn);
  // Objective update: rotate the stored spring with the contact frame, by the rotation
  // vector dphi = (rotation of the normal) + (mean spin about it) dt, using the Cayley form
  // R x = x + 2/(1+|a|^2) (a x x + a x (a x x)), a = dphi/2, which is exactly orthogonal
  // (|xi| kept to round-off, no sqrt); then drop the O(dphi^3) normal component left because
  // the Cayley angle differs from |dphi| at third order (this changes |xi| only at
  // O(dphi^6)). A rigidly rotating pair keeps |xi| and turns it with the pair. A new contact
  // starts from zero.
  const T* no = in.n_old;
  const T* x0 = in.xi;
  const T spin = 0.5 * dt * ((ws[0] * n[0] + ws[1] * n[1]) + ws[2] * n[2]);
  const T a[3] = {0.5 * ((no[1] * n[2] - no[2] * n[1]) + spin * n[0]),
                  0.5 * ((no[2] * n[0] - no[0] * n[2]) + spin * n[1]),
                  0.5 * ((no[0] * n[1] - no[1] * n[0]) + spin * n[2])};
  const T ax[3] = {a[1] * x0[2] - a[2] * x0[1], a[2] * x0[0] - a[0] * x0[2],
                   a[0] * x0[1] - a[1] * x0[0]};
  const T c = 2.0 / (1.0 + ((a[0] * a[0] + a[1] * a[1]) + a[2] * a[2]));
  const T x[3] = {x0[0] + c * (ax[0] + (a[1] * ax[2] - a[2] * ax[1])),
                  x0[1] + c * (ax[1] + (a[2] * ax[0] - a[0] * ax[2])),
                  x0[2] + c * (ax[2] + (a[0] * ax[1] - a[1] * ax[0]))};
  const T xn = (x[0] * n[0] + x[1] * n[1]) + x[2] * n[2];
  T xi[3], fe[3], fd[3];
  for (int d = 0; d < 3; ++d) {
    const T vt = vc[d] - vn * n[d];
    xi[d] = select(touched, x[d] - xn * n[d], zero) + vt * dt;
    fe[d] = -kt * xi[d];               // elastic
    fd[d] = fe[d] - gt * in.meff * vt;  // sticking: plus the dashpot
  }
  const T fmax = mu * fn;
  const T fs2 = (fe[0] * fe[0] + fe[1] * fe[1]) + fe[2] * fe[2];
  const T f2 = (fd[0] * fd[0] + fd[1] * fd[1]) + fd[2] * fd[2];
  const auto slide = fs2 > fmax * fmax;  // sliding: spring and force scaled to the limit
  const auto capped = f2 > fmax * fmax;  // sticking, but the dashpot passes the limit
  T ft[3];
  if (lanes::any(slide) || lanes::any(capped)) {  // rare: only then the roots and divisions
    const T s = fmax / lanes::sqrt(fs2), cap = fmax / lanes::sqrt(f2);
    for (int d = 0; d < 3; ++d) {
      ft[d] = select(slide, fe[d] * s, select(capped, fd[d] * cap, fd[d]));
      out.xi[d] = select(slide, xi[d] * s, xi[d]);
    }
  } else {
    for (int d = 0; d < 3; ++d) {
      ft[d] = fd[d];
      out.xi[d] = xi[d];
    }
  }
  for (int d = 0; d < 3; ++d) out.f[d] = fn * n[d] + ft[d];
  const T nft[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2],
                    n[0] * ft[1] - n[1] * ft[0]};
  for (int d = 0; d < 3; ++d) {
    out.ti[d] = -ai * nft[d];
    out.tj[d] = -aj * nft[d];
  }
  out.sliding = select(slide, one, zero);
  out.fn = fn;
}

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
  if constexpr (Dim == 2) {
    const PairGeometry<Dim> g = pair_geometry<Dim>(l * (1.0 / r), r, ri, rj);
    const Vec<Dim>& n = g.n;
    const double delta = g.delta, ai = g.a_i, aj = g.a_j;
    double fn_mag;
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
    out.fn = fn_mag;
  } else {  // the lane law for one lane
    PairIn<double> in;
    for (int d = 0; d < 3; ++d) {
      in.l[d] = l(d);
      in.dv[d] = dv(d);
      in.n_old[d] = h.n_old(d);
      in.wi[d] = wi(d);
      in.wj[d] = wj(d);
      in.xi[d] = h.xi(d);
    }
    in.r = r;
    in.ri = ri;
    in.rj = rj;
    in.meff = meff;
    in.touching = h.touching ? 1.0 : 0.0;
    PairOut<double> o;
    contact_lanes<double>(in, law, dt, o);
    for (int d = 0; d < 3; ++d) {
      out.f(d) = o.f[d];
      out.ti(d) = o.ti[d];
      out.tj(d) = o.tj[d];
      h.xi(d) = o.xi[d];
      h.n_old(d) = o.n[d];
    }
    out.fn = o.fn;
    h.sliding = o.sliding != 0.0;
  }
  h.touching = 1;
}

}  // namespace dem

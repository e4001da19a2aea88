#pragma once
// The driver's velocity-Verlet step (System<Dim>'s first_half, second_half, declared in
// system.hpp): the kicks with the drag, the drift with the cell update, the shapes' angles and
// ellipsoids' free rotors, and the list check's movement bound (ListDrift).
#include "shapes/rigid_body.hpp"
#include "system.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace dem {

template <int Dim>
inline double System<Dim>::first_half() {
  const std::size_t n = size();
  const double h = 0.5 * dt;
  const double damp = 1.0 - h * drag;
  const M Hn = H + dt * Hdot;
  const M A = Hn * H.inverse();
  const bool built = list.built_for(n);
  const M F = built ? M(Hn * list.H_build.inverse()) : M::Identity();
  const bool known = built && bound_list_check && ld_.valid && ld_.builds == list.builds && ld_.cell == H;
  // the exact max in this pass unless the bound sufficed at the last step with room left
  const bool check = built && !(known && ld_.ratio < 0.8);
  double blk_d2[kBlocks] = {}, blk_v2[kBlocks] = {};
#pragma omp parallel for schedule(static) if (parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    // locals: the packet stores below may alias anything reached through `this`
    V* const xs = x.data();
    V* const vs = v.data();
    R* const ws = w.data();
    const V* const fs = f.data();
    const R* const ts = t.data();
    const double* const im = inv_m.data();
    const double* const iI = inv_I.data();
    const V* const xb = check ? list.x_build.data() : nullptr;
    V* const du = acc_du ? acc_du->data() : nullptr;
    R* const rot = acc_rot && !(Dim == 3 && ellipses) ? acc_rot->data() : nullptr;  // ellipsoids: drift_bodies
    const double step = dt;
    const M A_ = A, F_ = F;
    double d2 = 0, v2 = 0;
    const std::size_t i1 = n * (b + 1) / kBlocks;
    for (std::size_t i = n * b / kBlocks; i < i1; ++i) {
      const V vi = damp * vs[i] + (h * im[i]) * fs[i];
      vs[i] = vi;
      v2 = std::max(v2, vi.squaredNorm());
      const R wi = damp * ws[i] + (h * iI[i]) * ts[i];
      ws[i] = wi;
      const V xi = xs[i];
      const V xn = A_ * (xi + step * vi);
      if (du) du[i] += xn - xi;
      if (rot) rot[i] += step * wi;
      xs[i] = xn;
      if (xb) {
        const V d = xn - F_ * xb[i];  // as in NeighbourList::stale()
        d2 = std::max(d2, d.squaredNorm());
      }
    }
    blk_d2[b] = d2;
    blk_v2[b] = v2;
  }
  double dmax2 = 0, vmax2 = 0;  // maxima: the same for any blocking (as in stale())
  for (std::size_t b = 0; b < kBlocks; ++b) {
    dmax2 = std::max(dmax2, blk_d2[b]);
    vmax2 = std::max(vmax2, blk_v2[b]);
  }
  if constexpr (Dim == 2)  // ellipses: the angle by the mid-step spin (rotate_free in 2D, exact)
    if (ellipses)
      for (std::size_t i = 0; i < n; ++i) angle[i] += dt * w[i](0);
  if constexpr (Dim == 3)
    if (ellipses) drift_bodies(h, damp);
  cand.drifted(H, Hn, vmax2, dt);
  if (built) {  // ListDrift: bound, or the exact max (in the pass above or in one more)
    const double eps = (F - M::Identity()).norm();  // as in NeighbourList::stale_from
    const double cut = ld_.diameter + skin;
    bool bounded = false;
    if (!check) {
      const double d = (1 + (A - M::Identity()).norm()) * (ld_.d + dt * std::sqrt(vmax2));
      ld_.ratio = (2 * d + eps * cut) / skin;
      if (ld_.ratio < 0.9) {
        dmax2 = d * d;
        ld_.d = d;
        bounded = true;
        ++bounded_list_checks;
      } else {
        dmax2 = list_check_max(F);
      }
    }
    if (!bounded) {
      ld_.d = std::sqrt(dmax2);
      ld_.diameter = 2 * max_radius();
      ld_.ratio = (2 * ld_.d + eps * (ld_.diameter + skin)) / skin;
    }
    ld_.valid = true;
    ld_.builds = list.builds;
    ld_.cell = Hn;
  }
  H = Hn;
  return dmax2;
}

template <int Dim>
inline void System<Dim>::second_half() {
  const std::size_t n = size();
  const double h = 0.5 * dt;
  const double damp = 1.0 / (1.0 + h * drag);
#pragma omp parallel for schedule(static) if (parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    V* const vs = v.data();  // locals, as in first_half()
    R* const ws = w.data();
    const V* const fs = f.data();
    const R* const ts = t.data();
    const double* const im = inv_m.data();
    const double* const iI = inv_I.data();
    const std::size_t i1 = n * (b + 1) / kBlocks;
    for (std::size_t i = n * b / kBlocks; i < i1; ++i) {
      vs[i] = damp * (vs[i] + (h * im[i]) * fs[i]);
      ws[i] = damp * (ws[i] + (h * iI[i]) * ts[i]);
    }
  }
  if constexpr (Dim == 3)  // ellipsoids: L kicked, the spin ω = R I⁻¹ Rᵀ L
    if (ellipses)
      for (std::size_t i = 0; i < n; ++i) {
        Lmom[i] = damp * (Lmom[i] + h * t[i]);
        w[i] = rigid_body(i).omega();
      }
}

template <int Dim>
inline void System<Dim>::drift_bodies(double h, double damp) {
  for (std::size_t i = 0; i < size(); ++i) {
    shapes::RigidBody<3> b = rigid_body(i);
    b.L = damp * b.L + h * t[i];
    shapes::rotate_free(b, dt);
    const Eigen::AngleAxisd turn(b.orientation * orient[i].conjugate());
    const Vec<3> theta = turn.angle() * turn.axis();
    w[i] = theta / dt;
    if (acc_rot) (*acc_rot)[i] += theta;
    orient[i] = b.orientation;
    Lmom[i] = b.L;
  }
}

template <int Dim>
inline double System<Dim>::list_check_max(const M& F) const {
  const std::size_t n = size();
  double blk[kBlocks] = {};
#pragma omp parallel for schedule(static) if (parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const V* const xs = x.data();
    const V* const xb = list.x_build.data();
    const M F_ = F;
    double d2 = 0;
    const std::size_t i1 = n * (b + 1) / kBlocks;
    for (std::size_t i = n * b / kBlocks; i < i1; ++i) {
      const V d = xs[i] - F_ * xb[i];  // as in NeighbourList::stale()
      d2 = std::max(d2, d.squaredNorm());
    }
    blk[b] = d2;
  }
  double dmax2 = 0;
  for (double d2 : blk) dmax2 = std::max(dmax2, d2);
  return dmax2;
}

}  // namespace dem

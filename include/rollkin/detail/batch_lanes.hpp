#pragma once
/// @file detail/batch_lanes.hpp
/// @brief Internal (`detail`): the lanes of a gathered block of the batched kernels
/// (batch_runner.hpp): a lane's inputs; the block's two square roots (ℓ and, in 3D, the basis
/// seed's norm), each for all lanes at once on the vector path (`sqrt_lanes`, batch_simd.hpp);
/// a lane's sphere geometry (theory §3.6) and robust basis (theory §6.1) on the per-component
/// arithmetic of sphere_kernels.hpp; and its cheap checks (a lane that fails them is redone by
/// the per-contact checked path, which gives the theory §9 status).

#include <cstddef>

#include "../config.hpp"
#include "batch_gather.hpp"
#include "batch_simd.hpp"
#include "sphere_checks.hpp"
#include "sphere_kernels.hpp"
#include "../types.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// A lane's inputs, roots, geometry and checks (part of BlockOps, batch_runner.hpp).
template <class S, int D>
struct BlockLanes {
  static constexpr std::size_t uD = D, uR = rot_dim(D);
  using Block = InputBlock<S, D>;

  static ROLLKIN_INLINE void lane_inputs(const Block& bl, std::ptrdiff_t b, Arr<S, D>& xp, Arr<S, D>& xq,
                                         MotionArrays<S, D>& m) {
    for (std::size_t c = 0; c < uD; ++c) {
      xp[c] = bl.xp[c][b];
      xq[c] = bl.xq[c][b];
      m.du_p[c] = bl.vp[c][b];
      m.du_q[c] = bl.vq[c][b];
    }
    for (std::size_t c = 0; c < uR; ++c) {
      m.dth_p[c] = bl.wp[c][b];
      m.dth_q[c] = bl.wq[c][b];
    }
  }

  /// ℓ of every lane and, with `basis` (3D), the norm of its basis seed: the two square roots of
  /// the per-contact path, each for the whole block at once. Each pass repeats the cheap
  /// arithmetic before it rather than storing it. P: the vector path (`sqrt_lanes`).
  template <SimdPath P>
  static ROLLKIN_INLINE void block_roots(std::ptrdiff_t nb, Block& bl, bool basis, SimdTag<P> path) {
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      Arr<S, D> xp, xq;
      MotionArrays<S, D> m;
      lane_inputs(bl, b, xp, xq, m);
      bl.ell[b] = centre_distance2<S, D>(xp, xq);
    }
    sqrt_lanes(bl.ell, nb, path);
    if constexpr (D == 3) {
      if (basis) {
        for (std::ptrdiff_t b = 0; b < nb; ++b) {
          Arr<S, D> xp, xq;
          MotionArrays<S, D> m;
          lane_inputs(bl, b, xp, xq, m);
          const SphereGeometry<S, D> g = sphere_geometry<S, D>(xp, xq, bl.rp[b], bl.rq[b], bl.ell[b]);
          bl.norm[b] = basis_seed<S, D>(g.n).tt;
        }
        sqrt_lanes(bl.norm, nb, path);
      }
    }
  }

  /// Lane b's geometry, motion and (with `basis`) robust basis, from the block and its roots.
  static ROLLKIN_INLINE void lane(const Block& bl, std::ptrdiff_t b, bool basis, SphereGeometry<S, D>& g,
                                  MotionArrays<S, D>& m, SphereBasis<S, D>& t) {
    Arr<S, D> xp, xq;
    lane_inputs(bl, b, xp, xq, m);
    g = sphere_geometry<S, D>(xp, xq, bl.rp[b], bl.rq[b], bl.ell[b]);
    t = SphereBasis<S, D>{};
    if (basis) t = basis_from_seed<S, D>(g.n, basis_seed<S, D>(g.n), D == 3 ? bl.norm[b] : S(1));
  }

  /// The cheap checks of a lane: the contact's (radii, ℓ, finite geometry) and a finite result.
  static ROLLKIN_INLINE bool lane_geometry_ok(const SphereGeometry<S, D>& g) {
    const S tol = S(Tolerance<S>::coincident());
    const S gs = g.reff + g.coupling;
    return (g.rho_p > S(0)) & (g.rho_q > S(0)) & (g.ell > tol * (g.rho_p + g.rho_q)) & ((gs - gs) == S(0));
  }
  static ROLLKIN_INLINE bool lane_ok(const SphereGeometry<S, D>& g, const S* y, int count) {
    return (int(lane_geometry_ok(g)) & int(sum_finite(y, count))) != 0;  // no branch
  }
};

}  // namespace detail

ROLLKIN_END_NAMESPACE

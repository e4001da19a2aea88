#pragma once
/// @file batch_runner.hpp
/// @brief Internal (`detail`): the block runner of the batched kernels (batch.hpp): gather a block
/// of 64 contacts from the particle arrays (a fast path for AoS arrays), compute it in
/// vectorisable branch-free loops, redo failed lanes with the per-contact checked path, scatter
/// (a fast path for AoS output); OpenMP over blocks. The kernels it runs are in batch_kernels.hpp.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "batch_views.hpp"
#include "config.hpp"
#include "modes.hpp"
#include "motion.hpp"
#include "sphere_checks.hpp"
#include "sphere_kernels.hpp"
#include "spheres.hpp"
#include "status.hpp"
#include "types.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// Runs Kernel over the batch: per block, gather (scalar), compute (vectorisable, no branch),
/// scatter; contacts whose cheap checks fail are redone by the per-contact checked path.
template <class Kernel, class S, int D, class I>
struct BatchRunner {
  static constexpr int W = Kernel::template width<D>;
  static constexpr int R = rot_dim(D);
  static constexpr std::ptrdiff_t B = kBatchBlock;

  static constexpr std::size_t uD = D, uR = R, uW = W, uB = B;
  struct Block {
    S xp[uD][uB], xq[uD][uB], vp[uD][uB], vq[uD][uB], wp[uR][uB], wq[uR][uB], rp[uB], rq[uB];
    S out[uW][uB];
    unsigned char bad[uB];
  };

  static ROLLKIN_INLINE void gather(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb, Block& bl) {
    if (in.x.component_stride == 1 && in.v.component_stride == 1 && in.omega.component_stride == 1) {
      gather_aos(in, k0, nb, bl);  // AoS particle arrays: a particle's values contiguous
    } else {
      gather_strided(in, k0, nb, bl);
    }
    if (in.shift_x)
      for (std::ptrdiff_t b = 0; b < nb; ++b)
        for (int c = 0; c < D; ++c) bl.xq[c][b] += in.shift_x(c, k0 + b);
    if (in.shift_v)
      for (std::ptrdiff_t b = 0; b < nb; ++b)
        for (int c = 0; c < D; ++c) bl.vq[c][b] += in.shift_v(c, k0 + b);
  }
  static ROLLKIN_INLINE void gather_aos(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb,
                                        Block& bl) {
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      const std::ptrdiff_t k = k0 + b;
      const auto p = static_cast<std::ptrdiff_t>(in.p(0, k)), q = static_cast<std::ptrdiff_t>(in.q(0, k));
      const S *xp = in.x.data + p * in.x.item_stride, *xq = in.x.data + q * in.x.item_stride;
      const S *vp = in.v.data + p * in.v.item_stride, *vq = in.v.data + q * in.v.item_stride;
      const S *wp = in.omega.data + p * in.omega.item_stride, *wq = in.omega.data + q * in.omega.item_stride;
      for (std::size_t c = 0; c < uD; ++c) {
        bl.xp[c][b] = xp[c];
        bl.xq[c][b] = xq[c];
        bl.vp[c][b] = vp[c];
        bl.vq[c][b] = vq[c];
      }
      for (std::size_t c = 0; c < uR; ++c) {
        bl.wp[c][b] = wp[c];
        bl.wq[c][b] = wq[c];
      }
      bl.rp[b] = in.radius(0, p);
      bl.rq[b] = in.radius(0, q);
    }
  }
  static ROLLKIN_INLINE void gather_strided(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb,
                                            Block& bl) {
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      const std::ptrdiff_t k = k0 + b;
      const auto p = static_cast<std::ptrdiff_t>(in.p(0, k)), q = static_cast<std::ptrdiff_t>(in.q(0, k));
      for (int c = 0; c < D; ++c) {
        bl.xp[c][b] = in.x(c, p);
        bl.xq[c][b] = in.x(c, q);
        bl.vp[c][b] = in.v(c, p);
        bl.vq[c][b] = in.v(c, q);
      }
      for (int c = 0; c < R; ++c) {
        bl.wp[c][b] = in.omega(c, p);
        bl.wq[c][b] = in.omega(c, q);
      }
      bl.rp[b] = in.radius(0, p);
      bl.rq[b] = in.radius(0, q);
    }
  }

  static ROLLKIN_INLINE void lane_inputs(const Block& bl, std::ptrdiff_t b, Arr<S, D>& xp, Arr<S, D>& xq,
                                         MotionArrays<S, D>& m) {
    for (std::size_t c = 0; c < static_cast<std::size_t>(D); ++c) {
      xp[c] = bl.xp[c][b];
      xq[c] = bl.xq[c][b];
      m.du_p[c] = bl.vp[c][b];
      m.du_q[c] = bl.vq[c][b];
    }
    for (std::size_t c = 0; c < static_cast<std::size_t>(R); ++c) {
      m.dth_p[c] = bl.wp[c][b];
      m.dth_q[c] = bl.wq[c][b];
    }
  }

  /// Square roots of a block at once, bitwise std::sqrt (correctly rounded). Double: Eigen's
  /// packet sqrt (sqrtpd). Other types: std::sqrt per lane (Eigen's float packet sqrt is an
  /// approximation under its default EIGEN_FAST_MATH, so not bitwise std::sqrt).
  static ROLLKIN_INLINE void sqrt_block(S* a, std::ptrdiff_t nb) {
    if constexpr (std::is_same_v<S, double>) {
      Eigen::Map<Eigen::Array<S, Eigen::Dynamic, 1>> v(a, nb);
      v = v.sqrt();
    } else {
      using std::sqrt;
      for (std::ptrdiff_t b = 0; b < nb; ++b) a[b] = sqrt(a[b]);
    }
  }

  static ROLLKIN_INLINE void compute(std::ptrdiff_t nb, Block& bl) {
    const S tol = S(Tolerance<S>::coincident());
    S ell[uB], norm[uB];
    // Three vectorisable passes around the two square roots of the per-contact path (ℓ and the
    // basis norm): each pass repeats the cheap arithmetic before it rather than storing it.
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      Arr<S, D> xp, xq;
      MotionArrays<S, D> m;
      lane_inputs(bl, b, xp, xq, m);
      ell[b] = centre_distance2<S, D>(xp, xq);
    }
    sqrt_block(ell, nb);
    if constexpr (Kernel::needs_basis && D == 3) {
      for (std::ptrdiff_t b = 0; b < nb; ++b) {
        Arr<S, D> xp, xq;
        MotionArrays<S, D> m;
        lane_inputs(bl, b, xp, xq, m);
        const SphereGeometry<S, D> g = sphere_geometry<S, D>(xp, xq, bl.rp[b], bl.rq[b], ell[b]);
        norm[b] = basis_seed<S, D>(g.n).tt;
      }
      sqrt_block(norm, nb);
    }
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      Arr<S, D> xp, xq;
      MotionArrays<S, D> m;
      lane_inputs(bl, b, xp, xq, m);
      const S rp = bl.rp[b], rq = bl.rq[b];
      const SphereGeometry<S, D> g = sphere_geometry<S, D>(xp, xq, rp, rq, ell[b]);
      SphereBasis<S, D> basis{};
      if constexpr (Kernel::needs_basis)
        basis = basis_from_seed<S, D>(g.n, basis_seed<S, D>(g.n), D == 3 ? norm[b] : S(1));
      S y[uW];
      Kernel::compute(g, m, basis, y);
      const S gs = g.reff + g.coupling;
      const bool ok = (rp > S(0)) & (rq > S(0)) & (g.ell > tol * (rp + rq)) & ((gs - gs) == S(0)) &
                      sum_finite(y, W);
      for (int w = 0; w < W; ++w) bl.out[w][b] = y[w];
      bl.bad[b] = static_cast<unsigned char>(!ok);
    }
  }

  /// The per-contact checked path (make_sphere_contact, then the measure) for one lane.
  static Status reference(const Block& bl, std::ptrdiff_t b, S* y) {
    Arr<S, D> xp, xq;
    MotionArrays<S, D> ma;
    lane_inputs(bl, b, xp, xq, ma);
    const Checked<SphereContact<S, D>> c = make_sphere_contact<S, D>(xp, xq, bl.rp[b], bl.rq[b], nullptr);
    if (!c.ok()) {
      for (int w = 0; w < W; ++w) y[w] = S(0);
      return c.status();
    }
    PairMotion<S, D> m;
    m.du_p = to_vec<S, D>(ma.du_p);
    m.du_q = to_vec<S, D>(ma.du_q);
    m.dth_p = to_vec<S, R>(ma.dth_p);
    m.dth_q = to_vec<S, R>(ma.dth_q);
    return Kernel::reference(c.value_or_fallback(), m, y);
  }

  static void block(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status,
                    std::ptrdiff_t k0, std::ptrdiff_t nb) {
    Block bl;
    gather(in, k0, nb, bl);
    compute(nb, bl);
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      Status s = Status::ok;
      if (bl.bad[b]) {
        S y[uW];
        s = reference(bl, b, y);
        for (int w = 0; w < W; ++w) bl.out[w][b] = y[w];
      }
      if (status) status[k0 + b] = s;
    }
    if (out.component_stride == 1) {  // AoS (a contact's W values contiguous): no stride product
      for (std::ptrdiff_t b = 0; b < nb; ++b) {
        S* o = out.data + (k0 + b) * out.item_stride;
        for (int w = 0; w < W; ++w) o[w] = bl.out[w][b];
      }
    } else {
      for (std::ptrdiff_t b = 0; b < nb; ++b)
        for (int w = 0; w < W; ++w) out(w, k0 + b) = bl.out[w][b];
    }
  }

  static void run(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status,
                  const Execution& ex) {
    const std::ptrdiff_t n = in.count;
    const std::ptrdiff_t nblocks = (n + B - 1) / B;
#ifdef _OPENMP
    if (ex.threads != 1 && nblocks > 1) {
      const int nt = ex.threads > 0 ? ex.threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(nt)
      for (std::ptrdiff_t i = 0; i < nblocks; ++i) block(in, out, status, i * B, std::min(B, n - i * B));
      return;
    }
#else
    (void)ex;
#endif
    for (std::ptrdiff_t i = 0; i < nblocks; ++i) block(in, out, status, i * B, std::min(B, n - i * B));
  }
};

template <class Kernel, class S, int D, class I, class Out>
void run_kernel(const SphereBatch<S, D, I>& in, Out&& out, Status* status, const Execution& ex) {
  constexpr int W = Kernel::template width<D>;
  BatchRunner<Kernel, S, D, I>::run(in, array_span<W>(std::forward<Out>(out)), status, ex);
}

}  // namespace detail

ROLLKIN_END_NAMESPACE

#pragma once
/// @file detail/batch_runner.hpp
/// @brief Internal (`detail`): the block runner of the batched kernels (batch.hpp): per block of
/// 64 contacts, gather (batch_gather.hpp), compute in vectorisable branch-free loops on the
/// lanes (batch_lanes.hpp), redo failed lanes with the per-contact checked path, scatter
/// (batch_scatter.hpp); OpenMP over blocks; the block function once per vector path
/// (batch_simd.hpp). The kernels it runs are in batch_kernels.hpp.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "../batch_views.hpp"
#include "../config.hpp"
#include "batch_gather.hpp"
#include "batch_lanes.hpp"
#include "batch_scatter.hpp"
#include "batch_simd.hpp"
#include "../modes.hpp"
#include "../motion.hpp"
#include "sphere_kernels.hpp"
#include "../spheres.hpp"
#include "../status.hpp"
#include "../types.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// The block's gather, square roots, lane inputs, scatter and per-contact reference, shared by
/// every batched kernel (BatchRunner) and by the multi-output pass (batch_measures.hpp).
template <class S, int D, class I>
struct BlockOps : BlockGather<S, D, I>, BlockLanes<S, D>, BlockScatter<S> {
  static constexpr int R = rot_dim(D);
  using Block = InputBlock<S, D>;
  using Lanes = BlockLanes<S, D>;

  /// The per-contact checked path (make_sphere_contact, then Kernel's measure) for lane b.
  template <class Kernel>
  static Status reference(const Block& bl, std::ptrdiff_t b, S* y) {
    constexpr int W = Kernel::template width<D>;
    Arr<S, D> xp, xq;
    MotionArrays<S, D> ma;
    Lanes::lane_inputs(bl, b, xp, xq, ma);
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

  /// Runs block(k0, nb) over the batch's blocks, on ex.threads OpenMP threads.
  template <class F>
  static void for_blocks(std::ptrdiff_t n, const Execution& ex, F&& block) {
    constexpr std::ptrdiff_t B = kBatchBlock;
    const std::ptrdiff_t nblocks = (n + B - 1) / B;
#ifdef _OPENMP
    if (ex.threads != 1 && nblocks > 1) {
      const int nt = ex.threads > 0 ? ex.threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(nt)
      for (std::ptrdiff_t i = 0; i < nblocks; ++i) block(i * B, std::min(B, n - i * B));
      return;
    }
#else
    (void)ex;
#endif
    for (std::ptrdiff_t i = 0; i < nblocks; ++i) block(i * B, std::min(B, n - i * B));
  }
};

/// Runs Kernel over the batch: per block, gather, compute (vectorisable, no branch),
/// scatter; contacts whose cheap checks fail are redone by the per-contact checked path.
template <class Kernel, class S, int D, class I>
struct BatchRunner {
  using Ops = BlockOps<S, D, I>;
  static constexpr int W = Kernel::template width<D>;
  static constexpr std::size_t uW = W, uB = kBatchBlock;

  static ROLLKIN_INLINE void compute(std::ptrdiff_t nb, const InputBlock<S, D>& bl, typename Ops::template Values<W>& out,
                                     unsigned char* bad) {
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      SphereGeometry<S, D> g;
      MotionArrays<S, D> m;
      SphereBasis<S, D> basis;
      Ops::lane(bl, b, Kernel::needs_basis, g, m, basis);
      S y[uW];
      Kernel::compute(g, m, basis, y);
      const bool ok = Ops::lane_ok(g, y, W);
      for (int w = 0; w < W; ++w) out[w][b] = y[w];
      bad[b] = static_cast<unsigned char>(!ok);
    }
  }

  template <SimdPath P>
  static ROLLKIN_INLINE void block_on(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status,
                                      std::ptrdiff_t k0, std::ptrdiff_t nb, SimdTag<P> path) {
    InputBlock<S, D> bl;
    alignas(64) typename Ops::template Values<W> v;
    unsigned char bad[uB];
    Ops::template prefetch_output<W>(out, k0, nb);
    Ops::gather(in, k0, nb, bl, path);
    Ops::block_roots(nb, bl, Kernel::needs_basis, path);
    compute(nb, bl, v, bad);
    // every status ok at once, then the failed lanes (rare) redone by the per-contact path
    if (status) std::fill(status + k0, status + k0 + nb, Status::ok);
    unsigned any_bad = 0;
    for (std::ptrdiff_t b = 0; b < nb; ++b) any_bad |= bad[b];
    if (any_bad)
      for (std::ptrdiff_t b = 0; b < nb; ++b) {
        if (!bad[b]) continue;
        S y[uW];
        const Status s = Ops::template reference<Kernel>(bl, b, y);
        for (int w = 0; w < W; ++w) v[w][b] = y[w];
        if (status) status[k0 + b] = s;
      }
    Ops::template scatter<W>(v, out, k0, nb, path);
  }
  /// One block on each vector path: block_on compiled for that path's unit (batch_simd.hpp).
  static void block(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status, std::ptrdiff_t k0,
                    std::ptrdiff_t nb, SimdTag<SimdPath::generic> path) {
    block_on(in, out, status, k0, nb, path);
  }
#if ROLLKIN_SIMD_DISPATCH
  ROLLKIN_TARGET_AVX2 static void block(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status,
                                        std::ptrdiff_t k0, std::ptrdiff_t nb, SimdTag<SimdPath::avx2> path) {
    block_on(in, out, status, k0, nb, path);
  }
  ROLLKIN_TARGET_AVX512 static void block(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out,
                                          Status* status, std::ptrdiff_t k0, std::ptrdiff_t nb,
                                          SimdTag<SimdPath::avx512> path) {
    block_on(in, out, status, k0, nb, path);
  }
#endif

  static void run(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status,
                  const Execution& ex) {
    on_simd_path(ex, [&](auto path) {
      Ops::for_blocks(in.count, ex, [&](std::ptrdiff_t k0, std::ptrdiff_t nb) { block(in, out, status, k0, nb, path); });
    });
  }
};

template <class Kernel, class S, int D, class I, class Out>
void run_kernel(const SphereBatch<S, D, I>& in, Out&& out, Status* status, const Execution& ex) {
  constexpr int W = Kernel::template width<D>;
  BatchRunner<Kernel, S, D, I>::run(in, array_span<W>(std::forward<Out>(out)), status, ex);
}

}  // namespace detail

ROLLKIN_END_NAMESPACE

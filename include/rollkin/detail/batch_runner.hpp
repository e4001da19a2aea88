#pragma once
/// @file detail/batch_runner.hpp
/// @brief Internal (`detail`): the block runner of the batched kernels (batch.hpp): gather a block
/// of 64 contacts from the particle arrays (a fast path for AoS arrays), compute it in
/// vectorisable branch-free loops, redo failed lanes with the per-contact checked path, scatter
/// (a fast path for AoS output); OpenMP over blocks; the block function once per vector path
/// (batch_simd.hpp). The kernels it runs are in batch_kernels.hpp.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "../batch_views.hpp"
#include "../config.hpp"
#include "batch_simd.hpp"
#include "batch_transpose.hpp"
#include "../modes.hpp"
#include "../motion.hpp"
#include "sphere_checks.hpp"
#include "sphere_kernels.hpp"
#include "../spheres.hpp"
#include "../status.hpp"
#include "../types.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// A block of up to kBatchBlock contacts gathered from the particle arrays, one array per
/// component (so that the compute loops vectorise across contacts), each aligned to the widest
/// vector unit (64 bytes: an AVX-512 register).
template <class S, int D>
struct alignas(64) InputBlock {
  static constexpr std::size_t uD = D, uR = rot_dim(D), uB = kBatchBlock;
  alignas(64) S xp[uD][uB];
  alignas(64) S xq[uD][uB];
  alignas(64) S vp[uD][uB];
  alignas(64) S vq[uD][uB];
  alignas(64) S wp[uR][uB];
  alignas(64) S wq[uR][uB];
  alignas(64) S rp[uB];
  alignas(64) S rq[uB];
  alignas(64) S ell[uB];   ///< ℓ (`block_roots`)
  alignas(64) S norm[uB];  ///< the basis seed's norm (`block_roots`)
};

/// The block's gather, square roots, lane inputs and per-contact reference, shared by every
/// batched kernel (BatchRunner) and by the multi-output pass (batch_measures.hpp).
template <class S, int D, class I>
struct BlockOps {
  static constexpr int R = rot_dim(D);
  static constexpr std::size_t uD = D, uR = R;
  using Block = InputBlock<S, D>;
  /// W values of each contact of a block, one array per value.
  template <int W>
  using Values = S[static_cast<std::size_t>(W)][static_cast<std::size_t>(kBatchBlock)];

  /// P: the vector path (`gather_columns`: the AoS particle arrays transposed in registers).
  template <SimdPath P = SimdPath::generic>
  static ROLLKIN_INLINE void gather(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb, Block& bl,
                                    SimdTag<P> path = {}) {
    if (in.x.component_stride == 1 && in.v.component_stride == 1 && in.omega.component_stride == 1) {
      gather_aos(in, k0, nb, bl, path);  // AoS particle arrays: a particle's values contiguous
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
  template <SimdPath P>
  static ROLLKIN_INLINE void gather_aos(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb,
                                        Block& bl, SimdTag<P> path) {
    if constexpr (P == SimdPath::generic) {  // one contact at a time: fewer instructions in scalar code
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
      return;
    }
    std::ptrdiff_t ip[kBatchBlock], iq[kBatchBlock];
    indices_and_radii(in, k0, nb, ip, iq, bl);
    gather_columns<S, D>(in.x.data, in.x.item_stride, ip, nb, bl.xp, path);
    gather_columns<S, D>(in.x.data, in.x.item_stride, iq, nb, bl.xq, path);
    gather_columns<S, D>(in.v.data, in.v.item_stride, ip, nb, bl.vp, path);
    gather_columns<S, D>(in.v.data, in.v.item_stride, iq, nb, bl.vq, path);
    gather_columns<S, R>(in.omega.data, in.omega.item_stride, ip, nb, bl.wp, path);
    gather_columns<S, R>(in.omega.data, in.omega.item_stride, iq, nb, bl.wq, path);
  }
  /// The block's particle indices and radii (the vector paths' gathers), and the next block's q
  /// rows asked for (`prefetch_q_rows`; with `only_if_q_rows_apart`, only when they are
  /// `q_rows_apart`), which also keeps this loop scalar (GCC vectorised it into lane extracts and
  /// inserts).
  static ROLLKIN_INLINE void indices_and_radii(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb,
                                               std::ptrdiff_t* ip, std::ptrdiff_t* iq, Block& bl,
                                               bool only_if_q_rows_apart = false) {
    const std::ptrdiff_t k_next = k0 + nb;
    std::ptrdiff_t n_next = std::min(nb, in.count - k_next);
    if (only_if_q_rows_apart && !q_rows_apart(in, k_next, n_next)) n_next = 0;
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      ip[b] = static_cast<std::ptrdiff_t>(in.p(0, k0 + b));
      iq[b] = static_cast<std::ptrdiff_t>(in.q(0, k0 + b));
      bl.rp[b] = in.radius(0, ip[b]);
      bl.rq[b] = in.radius(0, iq[b]);
      if (b < n_next) prefetch_q_rows(in, k_next + b);
    }
  }
  /// Asks for contact k's rows of x, v and ω at q (AoS arrays) for reading, into L2
  /// (`__builtin_prefetch`), during the block before k's, so that their misses overlap that
  /// block's compute rather than stall k's gather. At q only: a contact list from a neighbour
  /// list runs over p in order, which the hardware prefetcher follows, while q jumps (asking for
  /// p's rows too was slower in an interleaved run: float 8.0 → 8.9 ms per 2^20 contacts).
  static ROLLKIN_INLINE void prefetch_q_rows(const SphereBatch<S, D, I>& in, std::ptrdiff_t k) {
    const auto q = static_cast<std::ptrdiff_t>(in.q(0, k));
    __builtin_prefetch(in.x.data + q * in.x.item_stride, 0, 1);
    __builtin_prefetch(in.v.data + q * in.v.item_stride, 0, 1);
    __builtin_prefetch(in.omega.data + q * in.omega.item_stride, 0, 1);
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

  /// The per-contact checked path (make_sphere_contact, then Kernel's measure) for lane b.
  template <class Kernel>
  static Status reference(const Block& bl, std::ptrdiff_t b, S* y) {
    constexpr int W = Kernel::template width<D>;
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

  /// Writes a block's W × nb values (one array per value) to out at contacts k0 ...
  /// Asks for the cache lines of a block's AoS output for writing (`__builtin_prefetch`), so
  /// that their reads for ownership overlap the gather and compute instead of stalling the
  /// scatter's stores (the output of a large batch is not in cache).
  template <int W>
  static ROLLKIN_INLINE void prefetch_output(const ArraySpan<S, W>& out, std::ptrdiff_t k0, std::ptrdiff_t nb) {
    if (out.component_stride != 1 || out.item_stride != W) return;
    const char* first = reinterpret_cast<const char*>(out.data + k0 * W);
    const char* end = reinterpret_cast<const char*>(out.data + (k0 + nb) * W);
    for (const char* c = first; c < end; c += 64) __builtin_prefetch(c, 1, 3);
  }
  /// P: the vector path (`scatter_rows`: AoS output transposed in registers).
  template <int W, SimdPath P = SimdPath::generic>
  static ROLLKIN_INLINE void scatter(const Values<W>& v, const ArraySpan<S, W>& out, std::ptrdiff_t k0,
                                     std::ptrdiff_t nb, SimdTag<P> path = {}) {
    if (out.component_stride == 1) {  // AoS (a contact's W values contiguous): no stride product
      scatter_rows<S, W>(v, out.data + k0 * out.item_stride, out.item_stride, nb, path);
    } else if (out.item_stride == 1) {  // SoA (one array per value): contiguous copies
      for (int w = 0; w < W; ++w) {
        S* o = out.data + k0 + w * out.component_stride;
        for (std::ptrdiff_t b = 0; b < nb; ++b) o[b] = v[w][b];
      }
    } else {
      for (std::ptrdiff_t b = 0; b < nb; ++b)
        for (int w = 0; w < W; ++w) out(w, k0 + b) = v[w][b];
    }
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

  // ---- The gather of batch::measures (batch_measures.hpp) ----

  /// Whether the q rows of contacts k ... k + n − 1 lie more than 4 n rows apart (first to last):
  /// only then are they worth asking for ahead (`prefetch_q_rows`). A contact list whose q runs in
  /// order, as a half neighbour list's i (the LAMMPS compute's q), reads rows that the previous
  /// block brought in or that the hardware prefetcher follows.
  static ROLLKIN_INLINE bool q_rows_apart(const SphereBatch<S, D, I>& in, std::ptrdiff_t k, std::ptrdiff_t n) {
    if (n <= 0) return false;
    const auto a = static_cast<std::ptrdiff_t>(in.q(0, k)), b = static_cast<std::ptrdiff_t>(in.q(0, k + n - 1));
    return (a > b ? a - b : b - a) > 4 * n;
  }

  /// `gather`, with x, v and ω read together (gather_columns_shared) on the vector paths when
  /// the three are AoS with one stride and there are no image shifts (LAMMPS's x, v and omega, 3
  /// values per atom): each row's offset computed once for the three. The same bits as `gather`.
  template <SimdPath P>
  static ROLLKIN_INLINE void gather_rows(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb,
                                         Block& bl, SimdTag<P> path) {
    const std::ptrdiff_t stride = in.x.item_stride;
    const bool shared = P != SimdPath::generic && in.x.component_stride == 1 && in.v.component_stride == 1 &&
                        in.omega.component_stride == 1 && in.v.item_stride == stride &&
                        in.omega.item_stride == stride && !in.shift_x && !in.shift_v;
    if (!shared) {
      gather(in, k0, nb, bl, path);
      return;
    }
    std::ptrdiff_t ip[kBatchBlock], iq[kBatchBlock];
    indices_and_radii(in, k0, nb, ip, iq, bl, true);
    gather_columns_shared<S, D, R>(in.x.data, in.v.data, in.omega.data, stride, ip, nb, bl.xp, bl.vp, bl.wp, path);
    gather_columns_shared<S, D, R>(in.x.data, in.v.data, in.omega.data, stride, iq, nb, bl.xq, bl.vq, bl.wq, path);
    if constexpr (R < 2) {  // 2D: ω_z alone
      gather_columns<S, R>(in.omega.data, stride, ip, nb, bl.wp, path);
      gather_columns<S, R>(in.omega.data, stride, iq, nb, bl.wq, path);
    }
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

#pragma once
/// @file detail/batch_gather.hpp
/// @brief Internal (`detail`): the gather of the batched kernels (batch_runner.hpp): a block of
/// up to 64 contacts (`InputBlock`, one array per component) read from the particle arrays of a
/// `SphereBatch` (batch_views.hpp), with a fast path for AoS arrays on each vector path
/// (`gather_columns`, batch_transpose.hpp), the image shifts added, and the next block's q rows
/// asked for ahead. Data movement only: every path gives the same bits.

#include <algorithm>
#include <cstddef>

#include "../batch_views.hpp"
#include "../config.hpp"
#include "batch_simd.hpp"
#include "batch_transpose.hpp"
#include "../types.hpp"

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
  alignas(64) S ell[uB];   ///< ℓ (`block_roots`, batch_lanes.hpp)
  alignas(64) S norm[uB];  ///< the basis seed's norm (`block_roots`, batch_lanes.hpp)
};

/// The gather of a block from the batch's particle arrays (part of BlockOps, batch_runner.hpp).
template <class S, int D, class I>
struct BlockGather {
  static constexpr int R = rot_dim(D);
  static constexpr std::size_t uD = D, uR = R;
  using Block = InputBlock<S, D>;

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

}  // namespace detail

ROLLKIN_END_NAMESPACE

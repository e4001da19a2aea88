#pragma once
/// @file detail/batch_scatter.hpp
/// @brief Internal (`detail`): the scatter of the batched kernels (batch_runner.hpp): a block's
/// W values per contact (one array per value) written to the output span (batch_views.hpp), with
/// a fast path for AoS output on each vector path (`scatter_rows`, batch_transpose.hpp) and its
/// cache lines asked for ahead. Data movement only: every path gives the same bits.

#include <cstddef>

#include "../batch_views.hpp"
#include "../config.hpp"
#include "batch_simd.hpp"
#include "batch_transpose.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// The scatter of a block to the output (part of BlockOps, batch_runner.hpp).
template <class S>
struct BlockScatter {
  /// W values of each contact of a block, one array per value.
  template <int W>
  using Values = S[static_cast<std::size_t>(W)][static_cast<std::size_t>(kBatchBlock)];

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
  /// Writes a block's W × nb values (one array per value) to out at contacts k0 … k0 + nb − 1.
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
};

}  // namespace detail

ROLLKIN_END_NAMESPACE

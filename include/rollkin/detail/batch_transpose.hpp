#pragma once
/// @file detail/batch_transpose.hpp
/// @brief Internal (`detail`): the gather of a block of the batched kernels from AoS particle
/// arrays (batch_gather.hpp) and the scatter of its AoS output (batch_scatter.hpp), on each
/// vector path (batch_simd.hpp): one value at a time on `generic`, 4 × 4 register transposes of
/// masked vector loads on `avx2`, two such tiles side by side on `avx512`. Data movement only:
/// every path gives the same bits.

#include <cstddef>
#include <type_traits>

#include "../batch_views.hpp"
#include "../config.hpp"
#include "batch_simd.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace detail {

/// The gather of a block (batch_gather.hpp): cols[c][b] = rows[b][c], c < N, b0 ≤ b < nb, where
/// row b is data + idx[b]·stride (N contiguous values of particle idx[b]). `generic`: one value
/// at a time (and the vector paths' last few). Data movement only: every path gives the same bits.
template <class S, int N>
ROLLKIN_INLINE void gather_columns(const S* data, std::ptrdiff_t stride, const std::ptrdiff_t* idx,
                                   std::ptrdiff_t nb, S (*cols)[kBatchBlock], SimdTag<SimdPath::generic>,
                                   std::ptrdiff_t b0 = 0) {
  for (std::ptrdiff_t b = b0; b < nb; ++b) {
    const S* row = data + idx[b] * stride;
    for (std::size_t c = 0; c < std::size_t(N); ++c) cols[c][b] = row[c];
  }
}
/// The scatter of a block: rows[b][w] = cols[w][b], w < W, b0 ≤ b < nb, row b at out + b·stride.
template <class S, int W>
ROLLKIN_INLINE void scatter_rows(const S (*cols)[kBatchBlock], S* out, std::ptrdiff_t stride, std::ptrdiff_t nb,
                                 SimdTag<SimdPath::generic>, std::ptrdiff_t b0 = 0) {
  for (std::ptrdiff_t b = b0; b < nb; ++b) {
    S* o = out + b * stride;
    for (std::size_t w = 0; w < std::size_t(W); ++w) o[w] = cols[w][b];
  }
}

#if ROLLKIN_SIMD_DISPATCH
/// Four lanes of S (32 bytes of double, 16 of float): the unit of the 4 × 4 transposes.
typedef double Lanes4d __attribute__((__vector_size__(32)));
typedef float Lanes4f __attribute__((__vector_size__(16)));
typedef long long Mask4d __attribute__((__vector_size__(32)));
typedef int Mask4f __attribute__((__vector_size__(16)));
/// The same for unaligned loads and stores through a pointer to S (<immintrin.h>'s __m256d_u).
typedef double Lanes4du __attribute__((__vector_size__(32), __may_alias__, __aligned__(8)));
typedef float Lanes4fu __attribute__((__vector_size__(16), __may_alias__, __aligned__(4)));
template <class S>
using Lanes4 = std::conditional_t<std::is_same_v<S, double>, Lanes4d, Lanes4f>;
ROLLKIN_TARGET_AVX2 ROLLKIN_INLINE Lanes4d load4(const double* p) { return *reinterpret_cast<const Lanes4du*>(p); }
ROLLKIN_TARGET_AVX2 ROLLKIN_INLINE Lanes4f load4(const float* p) { return *reinterpret_cast<const Lanes4fu*>(p); }
ROLLKIN_TARGET_AVX2 ROLLKIN_INLINE void store4(double* p, Lanes4d v) { *reinterpret_cast<Lanes4du*>(p) = v; }
ROLLKIN_TARGET_AVX2 ROLLKIN_INLINE void store4(float* p, Lanes4f v) { *reinterpret_cast<Lanes4fu*>(p) = v; }
template <class S>
inline constexpr bool kLanes4 = std::is_same_v<S, double> || std::is_same_v<S, float>;

/// The N ≤ 4 values at p in the first N lanes (the others 0), read by a masked load (vmaskmovpd,
/// vmaskmovps), which reads nothing past p[N − 1].
template <class S, int N>
ROLLKIN_TARGET_AVX2 ROLLKIN_INLINE Lanes4<S> load_lanes(const S* p) {
  Lanes4<S> v;
  if constexpr (N == 4) {
    v = load4(p);
  } else if constexpr (std::is_same_v<S, double>) {
    const Mask4d m = {-1, N > 1 ? -1 : 0, N > 2 ? -1 : 0, 0};
    v = __builtin_ia32_maskloadpd256(reinterpret_cast<const Lanes4d*>(p), m);
  } else {
    const Mask4f m = {-1, N > 1 ? -1 : 0, N > 2 ? -1 : 0, 0};
    v = __builtin_ia32_maskloadps(reinterpret_cast<const Lanes4f*>(p), m);
  }
  return v;
}

/// r[j][i] ← r[i][j] for a 4 × 4 tile in four vectors (the shuffles each type has in one
/// instruction: vunpcklpd/vunpckhpd and vperm2f128 for double, unpcklps/unpckhps and
/// movlhps/movhlps for float).
template <class S>
ROLLKIN_TARGET_AVX2 ROLLKIN_INLINE void transpose4(Lanes4<S>* r) {
  using V = Lanes4<S>;
  if constexpr (std::is_same_v<S, double>) {
    const V t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6), t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
    const V t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6), t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
    r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    r[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    r[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  } else {
    const V t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 1, 5), t1 = __builtin_shufflevector(r[0], r[1], 2, 6, 3, 7);
    const V t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 1, 5), t3 = __builtin_shufflevector(r[2], r[3], 2, 6, 3, 7);
    r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    r[1] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    r[2] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  }
}

/// Rows o[0 .. 4) of d, M values each (2 ≤ M ≤ 4, one masked load per row), into the columns of
/// contacts b .. b + 4: transposed in registers, stored as whole vectors.
template <class S, int M>
ROLLKIN_TARGET_AVX2 ROLLKIN_INLINE void gather_tile4(const S* d, const std::ptrdiff_t* o, S (*cols)[kBatchBlock],
                                                     std::ptrdiff_t b) {
  Lanes4<S> r[4];
  for (int i = 0; i < 4; ++i) r[i] = load_lanes<S, M>(d + o[i]);
  transpose4<S>(r);
  for (std::size_t c = 0; c < std::size_t(M); ++c) store4(&cols[c][b], r[c]);
}
/// The AVX2 gather: four contacts at a time (gather_tile4), each particle's N values (2 ≤ N ≤ 4)
/// in one masked load, transposed in registers and stored as whole vectors of the block's
/// columns; the rest one value at a time. From contact b on.
template <class S, int N>
ROLLKIN_TARGET_AVX2 inline void gather_columns(const S* data, std::ptrdiff_t stride, const std::ptrdiff_t* idx,
                                               std::ptrdiff_t nb, S (*cols)[kBatchBlock], SimdTag<SimdPath::avx2>,
                                               std::ptrdiff_t b = 0) {
  if constexpr (kLanes4<S> && N >= 2 && N <= 4) {
    for (; b + 4 <= nb; b += 4) {
      std::ptrdiff_t o[4];
      for (int i = 0; i < 4; ++i) o[i] = idx[b + i] * stride;
      gather_tile4<S, N>(data, o, cols, b);
    }
  }
  gather_columns<S, N>(data, stride, idx, nb, cols, SimdTag<SimdPath::generic>{}, b);
}
/// Eight lanes of S for the AVX-512 path (64 bytes of double, 32 of float): two 4 × 4 tiles side
/// by side, lanes 0–3 the first, 4–7 the second.
typedef double Lanes8d __attribute__((__vector_size__(64)));
typedef float Lanes8f __attribute__((__vector_size__(32)));
typedef double Lanes8du __attribute__((__vector_size__(64), __may_alias__, __aligned__(8)));
typedef float Lanes8fu __attribute__((__vector_size__(32), __may_alias__, __aligned__(4)));
template <class S>
using Lanes8 = std::conditional_t<std::is_same_v<S, double>, Lanes8d, Lanes8f>;
ROLLKIN_TARGET_AVX512 ROLLKIN_INLINE void store8(double* p, Lanes8d v) { *reinterpret_cast<Lanes8du*>(p) = v; }
ROLLKIN_TARGET_AVX512 ROLLKIN_INLINE void store8(float* p, Lanes8f v) { *reinterpret_cast<Lanes8fu*>(p) = v; }
ROLLKIN_TARGET_AVX512 ROLLKIN_INLINE Lanes8d load8(const double* p) { return *reinterpret_cast<const Lanes8du*>(p); }
ROLLKIN_TARGET_AVX512 ROLLKIN_INLINE Lanes8f load8(const float* p) { return *reinterpret_cast<const Lanes8fu*>(p); }

/// transpose4 on both tiles at once: r[j] lanes 0–3 ← the first tile's column j, 4–7 the second's.
template <class S>
ROLLKIN_TARGET_AVX512 ROLLKIN_INLINE void transpose4x2(Lanes8<S>* r) {
  using V = Lanes8<S>;
  if constexpr (std::is_same_v<S, double>) {
    const V t0 = __builtin_shufflevector(r[0], r[1], 0, 8, 2, 10, 4, 12, 6, 14);
    const V t1 = __builtin_shufflevector(r[0], r[1], 1, 9, 3, 11, 5, 13, 7, 15);
    const V t2 = __builtin_shufflevector(r[2], r[3], 0, 8, 2, 10, 4, 12, 6, 14);
    const V t3 = __builtin_shufflevector(r[2], r[3], 1, 9, 3, 11, 5, 13, 7, 15);
    r[0] = __builtin_shufflevector(t0, t2, 0, 1, 8, 9, 4, 5, 12, 13);
    r[1] = __builtin_shufflevector(t1, t3, 0, 1, 8, 9, 4, 5, 12, 13);
    r[2] = __builtin_shufflevector(t0, t2, 2, 3, 10, 11, 6, 7, 14, 15);
    r[3] = __builtin_shufflevector(t1, t3, 2, 3, 10, 11, 6, 7, 14, 15);
  } else {
    const V t0 = __builtin_shufflevector(r[0], r[1], 0, 8, 1, 9, 4, 12, 5, 13);
    const V t1 = __builtin_shufflevector(r[0], r[1], 2, 10, 3, 11, 6, 14, 7, 15);
    const V t2 = __builtin_shufflevector(r[2], r[3], 0, 8, 1, 9, 4, 12, 5, 13);
    const V t3 = __builtin_shufflevector(r[2], r[3], 2, 10, 3, 11, 6, 14, 7, 15);
    r[0] = __builtin_shufflevector(t0, t2, 0, 1, 8, 9, 4, 5, 12, 13);
    r[1] = __builtin_shufflevector(t0, t2, 2, 3, 10, 11, 6, 7, 14, 15);
    r[2] = __builtin_shufflevector(t1, t3, 0, 1, 8, 9, 4, 5, 12, 13);
    r[3] = __builtin_shufflevector(t1, t3, 2, 3, 10, 11, 6, 7, 14, 15);
  }
}

/// Rows o[0 .. 8) of d, M values each, into the columns of contacts b .. b + 8 (transpose4x2).
template <class S, int M>
ROLLKIN_TARGET_AVX512 ROLLKIN_INLINE void gather_tile8(const S* d, const std::ptrdiff_t* o, S (*cols)[kBatchBlock],
                                                       std::ptrdiff_t b) {
  Lanes8<S> r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = __builtin_shufflevector(load_lanes<S, M>(d + o[i]), load_lanes<S, M>(d + o[4 + i]), 0, 1, 2, 3, 4, 5, 6, 7);
  transpose4x2<S>(r);
  for (std::size_t c = 0; c < std::size_t(M); ++c) store8(&cols[c][b], r[c]);
}
/// The AVX-512 gather: eight contacts at a time (gather_tile8), then the AVX2 gather.
template <class S, int N>
ROLLKIN_TARGET_AVX512 inline void gather_columns(const S* data, std::ptrdiff_t stride, const std::ptrdiff_t* idx,
                                                 std::ptrdiff_t nb, S (*cols)[kBatchBlock], SimdTag<SimdPath::avx512>) {
  std::ptrdiff_t b = 0;
  if constexpr (kLanes4<S> && N >= 2 && N <= 4) {
    for (; b + 8 <= nb; b += 8) {
      std::ptrdiff_t o[8];
      for (int i = 0; i < 8; ++i) o[i] = idx[b + i] * stride;
      gather_tile8<S, N>(data, o, cols, b);
    }
  }
  gather_columns<S, N>(data, stride, idx, nb, cols, SimdTag<SimdPath::avx2>{}, b);
}

/// The AVX2 scatter: four contacts × four values at a time, loaded from the columns
/// as vectors, transposed in registers and stored as each contact's four contiguous values.
template <class S, int W>
ROLLKIN_TARGET_AVX2 inline void scatter_rows(const S (*cols)[kBatchBlock], S* out, std::ptrdiff_t stride,
                                             std::ptrdiff_t nb, SimdTag<SimdPath::avx2>, std::ptrdiff_t b = 0) {
  constexpr std::size_t W4 = std::size_t(W) / 4 * 4;
  if constexpr (kLanes4<S> && W4 > 0) {
    for (; b + 4 <= nb; b += 4) {
      for (std::size_t w = 0; w < W4; w += 4) {
        Lanes4<S> r[4];
        for (std::size_t i = 0; i < 4; ++i) r[i] = load4(&cols[w + i][b]);
        transpose4<S>(r);
        for (std::ptrdiff_t i = 0; i < 4; ++i) store4(out + (b + i) * stride + std::ptrdiff_t(w), r[i]);
      }
      for (std::ptrdiff_t i = 0; i < 4; ++i)
        for (std::size_t w = W4; w < std::size_t(W); ++w) out[(b + i) * stride + std::ptrdiff_t(w)] = cols[w][b + i];
    }
  }
  scatter_rows<S, W>(cols, out, stride, nb, SimdTag<SimdPath::generic>{}, b);
}
/// The AVX-512 scatter: eight contacts × four values at a time (transpose4x2), then the AVX2 one.
template <class S, int W>
ROLLKIN_TARGET_AVX512 inline void scatter_rows(const S (*cols)[kBatchBlock], S* out, std::ptrdiff_t stride,
                                               std::ptrdiff_t nb, SimdTag<SimdPath::avx512>) {
  std::ptrdiff_t b = 0;
  constexpr std::size_t W4 = std::size_t(W) / 4 * 4;
  if constexpr (kLanes4<S> && W4 > 0) {
    for (; b + 8 <= nb; b += 8) {
      for (std::size_t w = 0; w < W4; w += 4) {
        Lanes8<S> r[4];
        for (std::size_t i = 0; i < 4; ++i) r[i] = load8(&cols[w + i][b]);
        transpose4x2<S>(r);
        for (std::ptrdiff_t i = 0; i < 4; ++i) {
          store4(out + (b + i) * stride + std::ptrdiff_t(w), __builtin_shufflevector(r[i], r[i], 0, 1, 2, 3));
          store4(out + (b + 4 + i) * stride + std::ptrdiff_t(w), __builtin_shufflevector(r[i], r[i], 4, 5, 6, 7));
        }
      }
      for (std::ptrdiff_t i = 0; i < 8; ++i)
        for (std::size_t w = W4; w < std::size_t(W); ++w) out[(b + i) * stride + std::ptrdiff_t(w)] = cols[w][b + i];
    }
  }
  scatter_rows<S, W>(cols, out, stride, nb, SimdTag<SimdPath::avx2>{}, b);
}
#endif

// ---- The gather of a particle's three arrays at once (batch::measures, batch_measures.hpp) ----

/// gather_columns of two or three arrays read at the same rows (one stride, one index list: the
/// x, v and ω of LAMMPS, 3 values per atom each): ca[c][b] = a[idx[b]·stride + c], and the same
/// for v into cv and (N_W ≥ 2) w into cw; each row's offset and the loop counted once for all of
/// them. With N_W < 2 (2D's ω) w is not read: gather it with gather_columns. Data movement
/// only: the bits of one gather_columns per array.
template <class S, int N, int NW>
ROLLKIN_INLINE void gather_columns_shared(const S* a, const S* v, const S* w, std::ptrdiff_t stride,
                                          const std::ptrdiff_t* idx, std::ptrdiff_t nb, S (*ca)[kBatchBlock],
                                          S (*cv)[kBatchBlock], S (*cw)[kBatchBlock], SimdTag<SimdPath::generic> g,
                                          std::ptrdiff_t b0 = 0) {
  gather_columns<S, N>(a, stride, idx, nb, ca, g, b0);
  gather_columns<S, N>(v, stride, idx, nb, cv, g, b0);
  if constexpr (NW >= 2) gather_columns<S, NW>(w, stride, idx, nb, cw, g, b0);
}
#if ROLLKIN_SIMD_DISPATCH
/// The AVX2 form: four rows at a time (gather_tile4 per array).
template <class S, int N, int NW>
ROLLKIN_TARGET_AVX2 inline void gather_columns_shared(const S* a, const S* v, const S* w, std::ptrdiff_t stride,
                                                      const std::ptrdiff_t* idx, std::ptrdiff_t nb,
                                                      S (*ca)[kBatchBlock], S (*cv)[kBatchBlock],
                                                      S (*cw)[kBatchBlock], SimdTag<SimdPath::avx2>,
                                                      std::ptrdiff_t b = 0) {
  if constexpr (kLanes4<S> && N >= 2 && N <= 4 && NW <= 4) {
    for (; b + 4 <= nb; b += 4) {
      std::ptrdiff_t o[4];
      for (int i = 0; i < 4; ++i) o[i] = idx[b + i] * stride;
      gather_tile4<S, N>(a, o, ca, b);
      gather_tile4<S, N>(v, o, cv, b);
      if constexpr (NW >= 2) gather_tile4<S, NW>(w, o, cw, b);
    }
  }
  gather_columns_shared<S, N, NW>(a, v, w, stride, idx, nb, ca, cv, cw, SimdTag<SimdPath::generic>{}, b);
}
/// The AVX-512 form: eight rows at a time (gather_tile8), then the AVX2 form.
template <class S, int N, int NW>
ROLLKIN_TARGET_AVX512 inline void gather_columns_shared(const S* a, const S* v, const S* w, std::ptrdiff_t stride,
                                                        const std::ptrdiff_t* idx, std::ptrdiff_t nb,
                                                        S (*ca)[kBatchBlock], S (*cv)[kBatchBlock],
                                                        S (*cw)[kBatchBlock], SimdTag<SimdPath::avx512>) {
  std::ptrdiff_t b = 0;
  if constexpr (kLanes4<S> && N >= 2 && N <= 4 && NW <= 4) {
    for (; b + 8 <= nb; b += 8) {
      std::ptrdiff_t o[8];
      for (int i = 0; i < 8; ++i) o[i] = idx[b + i] * stride;
      gather_tile8<S, N>(a, o, ca, b);
      gather_tile8<S, N>(v, o, cv, b);
      if constexpr (NW >= 2) gather_tile8<S, NW>(w, o, cw, b);
    }
  }
  gather_columns_shared<S, N, NW>(a, v, w, stride, idx, nb, ca, cv, cw, SimdTag<SimdPath::avx2>{}, b);
}
#endif

}  // namespace detail

ROLLKIN_END_NAMESPACE

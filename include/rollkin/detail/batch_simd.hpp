#pragma once
/// @file detail/batch_simd.hpp
/// @brief Internal (`detail`): the vector paths of the batched kernels (`SimdPath`,
/// batch_views.hpp): each path's target attribute, the one run-time choice (the CPU's features
/// checked once, ROLLKIN_SIMD read once) and the square roots of a block on each path.
///
/// The kernels are the same templates on every path: batch_runner.hpp and batch_measures.hpp
/// define their block function once per path, each with its path's `__attribute__((target))`,
/// and everything under it is ROLLKIN_INLINE, so it is compiled for that unit. Not function
/// multiversioning (`target_clones`, ifunc resolvers): its resolver picks by CPU alone, one per
/// function, where here one check chooses the path of a whole batch and a caller can force any
/// path the CPU has (tests, comparisons), with no ifunc support needed from the loader.
/// Without GCC/Clang on x86-64 (or with ROLLKIN_NO_SIMD_DISPATCH) there is only `generic`.

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "../batch_views.hpp"
#include "../config.hpp"

#if !defined(ROLLKIN_NO_SIMD_DISPATCH) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ROLLKIN_SIMD_DISPATCH 1
#define ROLLKIN_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define ROLLKIN_TARGET_AVX512 __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")))
/// A hot loop's clone in the VEX (AVX) encoding of the same SSE2 arithmetic (`vex_encoding()`).
#define ROLLKIN_TARGET_VEX __attribute__((target("avx")))
#else
#define ROLLKIN_SIMD_DISPATCH 0
#define ROLLKIN_TARGET_VEX
#endif
// The vector square roots call the compilers' x86 builtins, not <immintrin.h>: that header
// declares every x86 extension's intrinsics and doubled the umbrella header's parse (+0.6 s of
// +1.1 s at -O2, docs/api.md "A cheap include"). GCC and Clang spell these builtins alike (they
// are what their _mm_sqrt_pd, _mm256_sqrt_pd, ... return).
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define ROLLKIN_X86_BUILTINS 1
#else
#define ROLLKIN_X86_BUILTINS 0
#endif

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// The path a block function is compiled for (an overload tag).
template <SimdPath P>
struct SimdTag {
  static constexpr SimdPath path = P;
};

/// ROLLKIN_SIMD's path (generic, avx2, avx512), automatic if unset or another value.
inline SimdPath simd_path_from_env() {
  const char* e = std::getenv("ROLLKIN_SIMD");
  if (e == nullptr) return SimdPath::automatic;
  if (std::strcmp(e, "generic") == 0) return SimdPath::generic;
  if (std::strcmp(e, "avx2") == 0) return SimdPath::avx2;
  if (std::strcmp(e, "avx512") == 0) return SimdPath::avx512;
  return SimdPath::automatic;
}

/// The CPU's paths and ROLLKIN_SIMD, found once per program.
struct SimdPaths {
  bool avx = false, avx2 = false, avx512 = false;
  SimdPath env = SimdPath::automatic;
  static SimdPaths detect() {
    SimdPaths s;
#if ROLLKIN_SIMD_DISPATCH
    __builtin_cpu_init();
    s.avx = __builtin_cpu_supports("avx");
    s.avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    s.avx512 = s.avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
               __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
#endif
    s.env = simd_path_from_env();
    return s;
  }
  static const SimdPaths& get() {
    static const SimdPaths s = detect();
    return s;
  }
};

/// Whether a hot loop that has a `ROLLKIN_TARGET_VEX` clone runs it: the CPU has AVX and
/// ROLLKIN_SIMD is not `generic`. The clone runs the same operations in the same order, so its
/// results are bitwise those of the SSE2 code: no FMA (target "avx" only: nothing to contract
/// into), and Eigen's packets stay SSE2 (the TU's __AVX__ is unset), only encoded with three
/// operands, which saves the register copies of the two-operand form (a quarter of the contact
/// law's instructions). Used by the LAMMPS pair style's compute() (docs/pair-style.md, "Cost").
inline bool vex_encoding() {
  const SimdPaths& s = SimdPaths::get();
  return s.avx && s.env != SimdPath::generic;
}

/// The path a request runs: automatic is ROLLKIN_SIMD, else the widest the CPU has; a path the
/// CPU lacks falls to the widest one below it.
inline SimdPath resolve_simd_path(SimdPath requested) {
  const SimdPaths& s = SimdPaths::get();
  SimdPath p = requested == SimdPath::automatic ? s.env : requested;
  if (p == SimdPath::automatic) p = SimdPath::avx512;
  if (p == SimdPath::avx512 && !s.avx512) p = SimdPath::avx2;
  if (p == SimdPath::avx2 && !s.avx2) p = SimdPath::generic;
  return p;
}

/// f(SimdTag<P>{}) for the path that ex runs.
template <class F>
void on_simd_path(const Execution& ex, F&& f) {
  switch (resolve_simd_path(ex.simd)) {
#if ROLLKIN_SIMD_DISPATCH
    case SimdPath::avx512:
      f(SimdTag<SimdPath::avx512>{});
      return;
    case SimdPath::avx2:
      f(SimdTag<SimdPath::avx2>{});
      return;
#endif
    default:
      f(SimdTag<SimdPath::generic>{});
      return;
  }
}

#if ROLLKIN_X86_BUILTINS
/// The builtins' vector types (<immintrin.h>'s __v2df, __v4sf, __v4df, __v8sf).
typedef double SqrtPd2 __attribute__((__vector_size__(16)));
typedef float SqrtPs4 __attribute__((__vector_size__(16)));
typedef double SqrtPd4 __attribute__((__vector_size__(32)));
typedef float SqrtPs8 __attribute__((__vector_size__(32)));

// One vector square root of the lanes a[b .. b + N) in place; memcpy: unaligned, no aliasing.
#define ROLLKIN_SQRT_LANES(V, builtin)        \
  for (; b + std::ptrdiff_t(sizeof(V) / sizeof(S)) <= nb; b += std::ptrdiff_t(sizeof(V) / sizeof(S))) { \
    V v;                                       \
    __builtin_memcpy(&v, a + b, sizeof v);     \
    v = builtin(v);                            \
    __builtin_memcpy(a + b, &v, sizeof v);     \
  }
#endif

/// Square roots of a block at once, bitwise std::sqrt (IEEE 754 correctly rounded, as the
/// per-contact path's): the vector square-root instruction of the path (sqrtps/pd, vsqrtps/pd:
/// correctly rounded, as std::sqrt's sqrtss/sd). Not Eigen's packet sqrt: with AVX-512 and
/// Eigen's default EIGEN_FAST_MATH it is an rsqrt14 approximation and two Newton steps, a few
/// ulp off. A plain loop of std::sqrt does not vectorise (errno). `generic`: 256 bits where the
/// TU enables AVX, else 128 (SSE2); other types and targets: std::sqrt per lane. The AVX-512
/// path also takes 256 bits at a time (the same roots; the 512-bit builtins differ between GCC
/// and Clang), two square roots per contact among its hundreds of operations.
template <class S>
ROLLKIN_INLINE void sqrt_lanes(S* a, std::ptrdiff_t nb, SimdTag<SimdPath::generic>) {
  std::ptrdiff_t b = 0;
#if ROLLKIN_X86_BUILTINS && defined(__AVX__)
  if constexpr (std::is_same_v<S, double>) {
    ROLLKIN_SQRT_LANES(SqrtPd4, __builtin_ia32_sqrtpd256)
  } else if constexpr (std::is_same_v<S, float>) {
    ROLLKIN_SQRT_LANES(SqrtPs8, __builtin_ia32_sqrtps256)
  }
#elif ROLLKIN_X86_BUILTINS && defined(__SSE2__)
  if constexpr (std::is_same_v<S, double>) {
    ROLLKIN_SQRT_LANES(SqrtPd2, __builtin_ia32_sqrtpd)
  } else if constexpr (std::is_same_v<S, float>) {
    ROLLKIN_SQRT_LANES(SqrtPs4, __builtin_ia32_sqrtps)
  }
#endif
  using std::sqrt;
  for (; b < nb; ++b) a[b] = sqrt(a[b]);
}

#if ROLLKIN_SIMD_DISPATCH
/// The AVX2 and AVX-512 paths (256-bit roots, see above).
// Not ROLLKIN_INLINE: Clang rejects an always-inline function with target features called from
// one without (the block function's inlined body); a call per block, inlined where it can be.
template <class S>
ROLLKIN_TARGET_AVX2 inline void sqrt_lanes(S* a, std::ptrdiff_t nb, SimdTag<SimdPath::avx2>) {
  std::ptrdiff_t b = 0;
  if constexpr (std::is_same_v<S, double>) {
    ROLLKIN_SQRT_LANES(SqrtPd4, __builtin_ia32_sqrtpd256)
  } else if constexpr (std::is_same_v<S, float>) {
    ROLLKIN_SQRT_LANES(SqrtPs8, __builtin_ia32_sqrtps256)
  }
  using std::sqrt;
  for (; b < nb; ++b) a[b] = sqrt(a[b]);
}
template <class S>
ROLLKIN_TARGET_AVX512 inline void sqrt_lanes(S* a, std::ptrdiff_t nb, SimdTag<SimdPath::avx512>) {
  sqrt_lanes(a, nb, SimdTag<SimdPath::avx2>{});
}
#endif
#if ROLLKIN_X86_BUILTINS
#undef ROLLKIN_SQRT_LANES
#endif

/// The gather of a block (batch_runner.hpp): cols[c][b] = rows[b][c], c < N, b0 ≤ b < nb, where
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

/// The AVX2 gather: four contacts at a time, each particle's N values (2 ≤ N ≤ 4) in one masked
/// load, transposed in registers and stored as whole vectors of the block's columns; the rest
/// one value at a time. From contact b on.
template <class S, int N>
ROLLKIN_TARGET_AVX2 inline void gather_columns(const S* data, std::ptrdiff_t stride, const std::ptrdiff_t* idx,
                                               std::ptrdiff_t nb, S (*cols)[kBatchBlock], SimdTag<SimdPath::avx2>,
                                               std::ptrdiff_t b = 0) {
  if constexpr (kLanes4<S> && N >= 2 && N <= 4) {
    for (; b + 4 <= nb; b += 4) {
      Lanes4<S> r[4];
      for (int i = 0; i < 4; ++i) r[i] = load_lanes<S, N>(data + idx[b + i] * stride);
      transpose4<S>(r);
      for (std::size_t c = 0; c < std::size_t(N); ++c) store4(&cols[c][b], r[c]);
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

/// The AVX-512 gather: eight contacts at a time (transpose4x2), then the AVX2 gather.
template <class S, int N>
ROLLKIN_TARGET_AVX512 inline void gather_columns(const S* data, std::ptrdiff_t stride, const std::ptrdiff_t* idx,
                                                 std::ptrdiff_t nb, S (*cols)[kBatchBlock], SimdTag<SimdPath::avx512>) {
  std::ptrdiff_t b = 0;
  if constexpr (kLanes4<S> && N >= 2 && N <= 4) {
    for (; b + 8 <= nb; b += 8) {
      Lanes8<S> r[4];
      for (int i = 0; i < 4; ++i)
        r[i] = __builtin_shufflevector(load_lanes<S, N>(data + idx[b + i] * stride),
                                       load_lanes<S, N>(data + idx[b + 4 + i] * stride), 0, 1, 2, 3, 4, 5, 6, 7);
      transpose4x2<S>(r);
      for (std::size_t c = 0; c < std::size_t(N); ++c) store8(&cols[c][b], r[c]);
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

}  // namespace detail

ROLLKIN_END_NAMESPACE

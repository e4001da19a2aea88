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
/// TU enables AVX, else 128 (SSE2); other types and targets: std::sqrt per lane. `avx2`: 256
/// bits; `avx512`: 512 bits, then 256 for the last lanes.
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
/// The AVX2 path (256-bit roots, see above).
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
/// The builtins' 512-bit vector types (<immintrin.h>'s __v8df, __v16sf) and their square roots,
/// spelt differently by GCC (a masked form: every lane kept) and Clang; 4: the current rounding
/// mode (_MM_FROUND_CUR_DIRECTION), so the same correctly rounded roots as sqrtpd/sqrtps.
typedef double SqrtPd8 __attribute__((__vector_size__(64)));
typedef float SqrtPs16 __attribute__((__vector_size__(64)));
#if defined(__clang__)
#define ROLLKIN_SQRTPD512(v) __builtin_ia32_sqrtpd512(v, 4)
#define ROLLKIN_SQRTPS512(v) __builtin_ia32_sqrtps512(v, 4)
#else
#define ROLLKIN_SQRTPD512(v) __builtin_ia32_sqrtpd512_mask(v, v, static_cast<char>(-1), 4)
#define ROLLKIN_SQRTPS512(v) __builtin_ia32_sqrtps512_mask(v, v, static_cast<short>(-1), 4)
#endif
template <class S>
ROLLKIN_TARGET_AVX512 inline void sqrt_lanes(S* a, std::ptrdiff_t nb, SimdTag<SimdPath::avx512>) {
  std::ptrdiff_t b = 0;
  if constexpr (std::is_same_v<S, double>) {
    ROLLKIN_SQRT_LANES(SqrtPd8, ROLLKIN_SQRTPD512)
  } else if constexpr (std::is_same_v<S, float>) {
    ROLLKIN_SQRT_LANES(SqrtPs16, ROLLKIN_SQRTPS512)
  }
  sqrt_lanes(a + b, nb - b, SimdTag<SimdPath::avx2>{});  // the last < 8 (16) lanes
}
#undef ROLLKIN_SQRTPD512
#undef ROLLKIN_SQRTPS512
#endif
#if ROLLKIN_X86_BUILTINS
#undef ROLLKIN_SQRT_LANES
#endif

}  // namespace detail

ROLLKIN_END_NAMESPACE

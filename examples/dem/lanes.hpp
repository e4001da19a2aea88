#pragma once
// Lanes for loops over independent contacts: `Pack` holds two doubles side by side (the GCC/Clang
// vector extension: one SSE2 register on x86-64, a NEON one on AArch64), with the few operations
// the contact law needs, each also defined for a plain double. Every operation is the IEEE
// operation of each lane, so code written once for a type T computes, lane by lane, bitwise
// what it computes for T = double (contact_law.hpp relies on this).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if defined(__GNUC__)
#define DEM_LANE_INLINE inline __attribute__((always_inline))
#else
#define DEM_LANE_INLINE inline
#endif

#if defined(__GNUC__) && (defined(__SSE2__) || defined(__ARM_NEON))
#define DEM_HAVE_PACK 1
#else
#define DEM_HAVE_PACK 0
#endif

namespace dem::lanes {

// ---- one lane: a double ----
/// Lanes in a T: 1 for a double.
template <class T>
constexpr std::size_t kLanes = 1;
template <class T>
T load(const double* p);
template <>
inline double load<double>(const double* p) { return *p; }
/// The lanes get(0), get(1), ... as a T.
template <class T, class F>
DEM_LANE_INLINE std::enable_if_t<std::is_same_v<T, double>, T> gather(F get) {
  return get(std::size_t{0});
}
/// Lane u of v.
inline double lane(double v, std::size_t) { return v; }
inline double splat(double v, double) { return v; }
inline double select(bool c, double a, double b) { return c ? a : b; }
/// True if c holds in any lane.
inline bool any(bool c) { return c; }
inline double sqrt(double x) { return std::sqrt(x); }
inline double abs(double x) { return std::abs(x); }
inline double copysign(double mag, double sgn) { return std::copysign(mag, sgn); }
/// std::max(0.0, x), that is (0 < x) ? x : 0.
inline double max0(double x) { return std::max(0.0, x); }
/// Bit u set if lane u of v is not zero.
inline unsigned nonzero_bits(double v) { return v != 0.0 ? 1u : 0u; }

#if DEM_HAVE_PACK
// ---- two lanes ----
using Pack = double __attribute__((vector_size(16)));
using Mask = std::int64_t __attribute__((vector_size(16)));  ///< a lane comparison: 0 or ~0
template <>
constexpr std::size_t kLanes<Pack> = 2;
template <class T, class F>
DEM_LANE_INLINE std::enable_if_t<std::is_same_v<T, Pack>, T> gather(F get) {
  return Pack{get(std::size_t{0}), get(std::size_t{1})};
}
inline double lane(Pack v, std::size_t u) { return v[u]; }

template <>
inline Pack load<Pack>(const double* p) {
  Pack v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, Pack v) { std::memcpy(p, &v, sizeof v); }
inline Pack splat(double v, Pack) { return Pack{v, v}; }
inline Pack select(Mask c, Pack a, Pack b) { return c ? a : b; }
inline bool any(Mask c) { return (c[0] | c[1]) != 0; }
inline Pack sqrt(Pack x) {
#if defined(__SSE2__)
  return __builtin_ia32_sqrtpd(x);
#else
  return Pack{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
inline Mask sign_bits() { return Mask{INT64_MIN, INT64_MIN}; }
inline Pack abs(Pack x) { return reinterpret_cast<Pack>(reinterpret_cast<Mask>(x) & ~sign_bits()); }
inline Pack copysign(Pack mag, Pack sgn) {
  return reinterpret_cast<Pack>((reinterpret_cast<Mask>(mag) & ~sign_bits()) |
                                (reinterpret_cast<Mask>(sgn) & sign_bits()));
}
inline Pack max0(Pack x) {
  const Pack zero = {0.0, 0.0};
  return zero < x ? x : zero;
}
inline unsigned nonzero_bits(Pack v) {
  const Pack zero = {0.0, 0.0};
  const Mask m = v != zero;
#if defined(__SSE2__)
  return static_cast<unsigned>(__builtin_ia32_movmskpd(reinterpret_cast<Pack>(m)));
#else
  return (m[0] != 0 ? 1u : 0u) | (m[1] != 0 ? 2u : 0u);
#endif
}
#endif

// ---- lane u of three T's to and from a 3-vector in memory (the first two as one pack) ----
/// p[d] = lane u of v[d], d < 3.
template <class T>
DEM_LANE_INLINE void put3(double* p, const T* v, std::size_t u) {
#if DEM_HAVE_PACK
  store(p, Pack{lane(v[0], u), lane(v[1], u)});
#else
  p[0] = lane(v[0], u);
  p[1] = lane(v[1], u);
#endif
  p[2] = lane(v[2], u);
}
/// p[d] -= lane u of v[d], d < 3.
template <class T>
DEM_LANE_INLINE void sub3(double* p, const T* v, std::size_t u) {
#if DEM_HAVE_PACK
  store(p, load<Pack>(p) - Pack{lane(v[0], u), lane(v[1], u)});
#else
  p[0] -= lane(v[0], u);
  p[1] -= lane(v[1], u);
#endif
  p[2] -= lane(v[2], u);
}
/// p[d] += lane u of v[d], d < 3.
template <class T>
DEM_LANE_INLINE void add3(double* p, const T* v, std::size_t u) {
#if DEM_HAVE_PACK
  store(p, load<Pack>(p) + Pack{lane(v[0], u), lane(v[1], u)});
#else
  p[0] += lane(v[0], u);
  p[1] += lane(v[1], u);
#endif
  p[2] += lane(v[2], u);
}

}  // namespace dem::lanes

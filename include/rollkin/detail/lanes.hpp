#pragma once
/// @file detail/lanes.hpp
/// @brief Internal (`detail`): `DoubleLanes<N>`, N doubles side by side (the GCC/Clang vector
/// extension: one SSE2 register for N = 2, one AVX register for N = 4 and one AVX-512 register for
/// N = 8 in functions compiled for those, springs_lanes.hpp), a scalar type the contact law's templates
/// (springs.hpp) are instantiated for, so that one source computes N contacts at once. Every
/// operation is the IEEE operation of each lane (no FMA: the lanes' products and sums are
/// rounded as the scalar code's), so lane u computes bitwise what the code computes for a
/// double. Comparisons give a `LaneMask<N>`; where the scalar code branches on data it uses the
/// forms of types.hpp that work for both (`select`, `any`, `rare_exit`, `in_range`).
/// Without the GCC/Clang vector extension on x86-64 (`ROLLKIN_HAVE_LANES` 0) there are no lanes:
/// the block entry (springs_lanes.hpp) runs the scalar law per contact.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "../config.hpp"
#include "../types.hpp"

// g++ warns (-Wpsabi) that the lanes' AVX and AVX-512 vectors, returned by value from these
// always-inline functions, would change the ABI in a translation unit built without -mavx: they
// never cross a function boundary that is not inlined into code compiled for that target
// (springs_lanes.hpp). Silenced here, so that a user's -Werror build of springs_lanes.hpp passes
// (g++'s one-per-TU note on 64-byte parameters is not a warning and not silenceable here).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#if defined(__GNUC__) && defined(__x86_64__) && defined(__SSE2__) && !defined(ROLLKIN_NO_LANES)
#define ROLLKIN_HAVE_LANES 1
#else
#define ROLLKIN_HAVE_LANES 0
#endif

#if ROLLKIN_HAVE_LANES
ROLLKIN_BEGIN_NAMESPACE
namespace detail {

/// The vector-extension types of N lanes (doubles, and 64-bit integers for the masks).
template <int N>
struct LaneVectors;
template <>
struct LaneVectors<2> {
  typedef double D __attribute__((vector_size(16)));
  typedef std::int64_t I __attribute__((vector_size(16)));
};
template <>
struct LaneVectors<4> {
  typedef double D __attribute__((vector_size(32)));
  typedef std::int64_t I __attribute__((vector_size(32)));
};
template <>
struct LaneVectors<8> {
  typedef double D __attribute__((vector_size(64)));
  typedef std::int64_t I __attribute__((vector_size(64)));
};

/// N lanes of a comparison: each all ones (true) or zero.
template <int N>
struct LaneMask {
  using V = typename LaneVectors<N>::I;
  V m;
  LaneMask() = default;
  /// every lane `b` (the scalar code's constant flags: `bool sliding = false`)
  LaneMask(bool b) : m(V{} - V{} + (b ? -1 : 0)) {}  // NOLINT: implicit, as a bool
  explicit LaneMask(const V& v) : m(v) {}
  friend ROLLKIN_INLINE LaneMask operator!(const LaneMask& a) { return LaneMask(~a.m); }
  friend ROLLKIN_INLINE LaneMask operator&(const LaneMask& a, const LaneMask& b) { return LaneMask(a.m & b.m); }
  friend ROLLKIN_INLINE LaneMask operator|(const LaneMask& a, const LaneMask& b) { return LaneMask(a.m | b.m); }
  /// lane u holds
  ROLLKIN_INLINE bool lane(int u) const { return m[u] != 0; }
};

/// N doubles, each operation per lane (see the file comment).
template <int N>
struct DoubleLanes {
  static_assert(N == 2 || N == 4 || N == 8, "rollkin: DoubleLanes has 2 lanes (SSE2), 4 (AVX2) or 8 (AVX-512)");
  using LaneBase = double;     ///< the scalar of each lane (types.hpp's lane_base_t)
  using Mask = LaneMask<N>;    ///< what a comparison gives (types.hpp's lane_mask_t)
  static constexpr int lanes = N;
  using V = typename LaneVectors<N>::D;
  V v;
  DoubleLanes() = default;
  /// every lane x (the scalar code's constants and the law's coefficients)
  DoubleLanes(double x) : v(V{} + x) {}  // NOLINT: implicit, as a double
  explicit DoubleLanes(const V& x) : v(x) {}
  ROLLKIN_INLINE double lane(int u) const { return v[u]; }
  ROLLKIN_INLINE void set_lane(int u, double x) { v[u] = x; }

  friend ROLLKIN_INLINE DoubleLanes operator+(const DoubleLanes& a, const DoubleLanes& b) { return DoubleLanes(a.v + b.v); }
  friend ROLLKIN_INLINE DoubleLanes operator-(const DoubleLanes& a, const DoubleLanes& b) { return DoubleLanes(a.v - b.v); }
  friend ROLLKIN_INLINE DoubleLanes operator*(const DoubleLanes& a, const DoubleLanes& b) { return DoubleLanes(a.v * b.v); }
  friend ROLLKIN_INLINE DoubleLanes operator/(const DoubleLanes& a, const DoubleLanes& b) { return DoubleLanes(a.v / b.v); }
  friend ROLLKIN_INLINE DoubleLanes operator-(const DoubleLanes& a) { return DoubleLanes(-a.v); }
  ROLLKIN_INLINE DoubleLanes& operator+=(const DoubleLanes& b) { v += b.v; return *this; }
  ROLLKIN_INLINE DoubleLanes& operator-=(const DoubleLanes& b) { v -= b.v; return *this; }
  ROLLKIN_INLINE DoubleLanes& operator*=(const DoubleLanes& b) { v *= b.v; return *this; }
  ROLLKIN_INLINE DoubleLanes& operator/=(const DoubleLanes& b) { v /= b.v; return *this; }
  friend ROLLKIN_INLINE Mask operator<(const DoubleLanes& a, const DoubleLanes& b) { return Mask(a.v < b.v); }
  friend ROLLKIN_INLINE Mask operator>(const DoubleLanes& a, const DoubleLanes& b) { return Mask(a.v > b.v); }
  friend ROLLKIN_INLINE Mask operator<=(const DoubleLanes& a, const DoubleLanes& b) { return Mask(a.v <= b.v); }
  friend ROLLKIN_INLINE Mask operator>=(const DoubleLanes& a, const DoubleLanes& b) { return Mask(a.v >= b.v); }
  friend ROLLKIN_INLINE Mask operator==(const DoubleLanes& a, const DoubleLanes& b) { return Mask(a.v == b.v); }
  friend ROLLKIN_INLINE Mask operator!=(const DoubleLanes& a, const DoubleLanes& b) { return Mask(a.v != b.v); }

  /// `c ? a : b` per lane, bit for bit
  friend ROLLKIN_INLINE DoubleLanes select(const Mask& c, const DoubleLanes& a, const DoubleLanes& b) {
    typedef typename Mask::V I;
    return DoubleLanes(reinterpret_cast<V>((c.m & reinterpret_cast<I>(a.v)) | (~c.m & reinterpret_cast<I>(b.v))));
  }
  /// std::max(a, b) = (a < b) ? b : a per lane (the same lane for NaN and ±0)
  friend ROLLKIN_INLINE DoubleLanes max(const DoubleLanes& a, const DoubleLanes& b) { return select(a < b, b, a); }
  /// |x|: the sign bit cleared, as fabs
  friend ROLLKIN_INLINE DoubleLanes abs(const DoubleLanes& x) {
    typedef typename Mask::V I;
    return DoubleLanes(reinterpret_cast<V>(reinterpret_cast<I>(x.v) & (I{} - I{} + INT64_MAX)));
  }
  /// correctly rounded, as std::sqrt: sqrtpd; g++, four and eight lanes: vsqrtpd on the whole
  /// register (they exist only inside springs_lanes.hpp's AVX2 and AVX-512 block functions, into
  /// which this is inlined; the halves through memory cost a store-forwarding stall: 2D law
  /// 0.86 x, 3D 0.91 x the time); Clang, which checks a builtin's target where it is written: on
  /// each half, the SSE2 builtin
  friend ROLLKIN_INLINE DoubleLanes sqrt(const DoubleLanes& x) {
    if constexpr (N == 2) {
      return DoubleLanes(__builtin_ia32_sqrtpd(x.v));
#if defined(__GNUC__) && !defined(__clang__)
    } else if constexpr (N == 4) {
      return DoubleLanes(__builtin_ia32_sqrtpd256(x.v));
    } else if constexpr (N == 8) {
      return DoubleLanes(__builtin_ia32_sqrtpd512_mask(x.v, x.v, char(-1), 4));  // all lanes, current rounding
#endif
    } else {
      typename LaneVectors<2>::D h[std::size_t(N / 2)];
      __builtin_memcpy(h, &x.v, sizeof h);
      for (std::size_t i = 0; i < std::size_t(N / 2); ++i) h[i] = __builtin_ia32_sqrtpd(h[i]);
      DoubleLanes r;
      __builtin_memcpy(&r.v, h, sizeof h);
      return r;
    }
  }
  // The functions of the law's rare paths (outside its series ranges, which send a lane to the
  // scalar law: rotations.hpp): per lane, std's.
  friend DoubleLanes cos(const DoubleLanes& x) { return per_lane(x, [](double a) { return std::cos(a); }); }
  friend DoubleLanes sin(const DoubleLanes& x) { return per_lane(x, [](double a) { return std::sin(a); }); }
  friend DoubleLanes atan2(const DoubleLanes& y, const DoubleLanes& x) {
    DoubleLanes r;
    for (int u = 0; u < N; ++u) r.v[u] = std::atan2(y.v[u], x.v[u]);
    return r;
  }

 private:
  template <class F>
  static DoubleLanes per_lane(const DoubleLanes& x, F f) {
    DoubleLanes r;
    for (int u = 0; u < N; ++u) r.v[u] = f(x.v[u]);
    return r;
  }
};

/// The lanes f(0), f(1), ... as one DoubleLanes.
template <int N, class F>
ROLLKIN_INLINE DoubleLanes<N> gather_lanes(F f) {
  if constexpr (N == 2) {
    return DoubleLanes<N>(typename DoubleLanes<N>::V{f(0), f(1)});
  } else if constexpr (N == 4) {
    return DoubleLanes<N>(typename DoubleLanes<N>::V{f(0), f(1), f(2), f(3)});
  } else {
    return DoubleLanes<N>(typename DoubleLanes<N>::V{f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7)});
  }
}

/// The 4 × 4 transpose of each four lanes of z[0..4) (N = 4: of the vectors; N = 8: of each
/// half; N = 2: of the halves of z[0], z[1] and of z[2], z[3], as 2 × 2 blocks): lane 4h + u of
/// z[i] swapped with lane 4h + i of z[u]. Its own inverse.
template <int N>
ROLLKIN_INLINE void transpose4(typename LaneVectors<N>::D (&z)[4]) {
  typename LaneVectors<N>::D t[4];
  if constexpr (N == 2) {
    for (int i = 0; i < 4; i += 2) {
      t[i] = __builtin_shufflevector(z[i], z[i + 1], 0, 2);
      t[i + 1] = __builtin_shufflevector(z[i], z[i + 1], 1, 3);
    }
    for (int i = 0; i < 4; ++i) z[i] = t[i];
  } else if constexpr (N == 4) {
    t[0] = __builtin_shufflevector(z[0], z[1], 0, 4, 2, 6);
    t[1] = __builtin_shufflevector(z[0], z[1], 1, 5, 3, 7);
    t[2] = __builtin_shufflevector(z[2], z[3], 0, 4, 2, 6);
    t[3] = __builtin_shufflevector(z[2], z[3], 1, 5, 3, 7);
    z[0] = __builtin_shufflevector(t[0], t[2], 0, 1, 4, 5);
    z[1] = __builtin_shufflevector(t[1], t[3], 0, 1, 4, 5);
    z[2] = __builtin_shufflevector(t[0], t[2], 2, 3, 6, 7);
    z[3] = __builtin_shufflevector(t[1], t[3], 2, 3, 6, 7);
  } else {
    t[0] = __builtin_shufflevector(z[0], z[1], 0, 8, 2, 10, 4, 12, 6, 14);
    t[1] = __builtin_shufflevector(z[0], z[1], 1, 9, 3, 11, 5, 13, 7, 15);
    t[2] = __builtin_shufflevector(z[2], z[3], 0, 8, 2, 10, 4, 12, 6, 14);
    t[3] = __builtin_shufflevector(z[2], z[3], 1, 9, 3, 11, 5, 13, 7, 15);
    z[0] = __builtin_shufflevector(t[0], t[2], 0, 1, 8, 9, 4, 5, 12, 13);
    z[1] = __builtin_shufflevector(t[1], t[3], 0, 1, 8, 9, 4, 5, 12, 13);
    z[2] = __builtin_shufflevector(t[0], t[2], 2, 3, 10, 11, 6, 7, 14, 15);
    z[3] = __builtin_shufflevector(t[1], t[3], 2, 3, 10, 11, 6, 7, 14, 15);
  }
}

/// Four doubles at each of N addresses (`row(u)`, 32 bytes each) as four lane vectors: lane u of
/// c[i] is the i-th double at row(u): vector loads and transposes instead of N inserts per
/// double (springs_lanes.hpp's gather of contiguous fields).
template <int N, class F>
ROLLKIN_INLINE void lanes_of_rows(F row, DoubleLanes<N> (&c)[4]) {
  typename LaneVectors<N>::D z[4];
  if constexpr (N == 2) {  // z[u], z[2 + u]: row u's halves
    for (int u = 0; u < 2; ++u) {
      __builtin_memcpy(&z[u], row(u), sizeof z[u]);
      __builtin_memcpy(&z[2 + u], static_cast<const char*>(row(u)) + sizeof z[u], sizeof z[u]);
    }
  } else {
    using V4 = typename LaneVectors<4>::D;
    for (int u = 0; u < 4; ++u) {
      V4 lo;
      __builtin_memcpy(&lo, row(u), sizeof lo);
      if constexpr (N == 4) {
        z[u] = lo;
      } else {
        V4 hi;
        __builtin_memcpy(&hi, row(u + 4), sizeof hi);
        z[u] = __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
      }
    }
  }
  transpose4<N>(z);
  for (int i = 0; i < 4; ++i) c[i] = DoubleLanes<N>(z[i]);
}

/// The inverse of `lanes_of_rows`: four lane vectors transposed once, then each lane's four
/// doubles stored where the caller wants them (`store(u, to)`: lane u of a, b, c, d at to[0..4)).
template <int N>
struct LaneRows {
  typename LaneVectors<N>::D z[4];
  ROLLKIN_INLINE LaneRows(const DoubleLanes<N>& a, const DoubleLanes<N>& b, const DoubleLanes<N>& c,
                          const DoubleLanes<N>& d)
      : z{a.v, b.v, c.v, d.v} {
    transpose4<N>(z);
  }
  ROLLKIN_INLINE void store(int u, void* to) const {
    if constexpr (N == 2) {  // z[0], z[1]: lane u's first two doubles; z[2], z[3]: the next two
      __builtin_memcpy(to, &z[u], sizeof z[u]);
      __builtin_memcpy(static_cast<char*>(to) + sizeof z[u], &z[2 + u], sizeof z[u]);
    } else if constexpr (N == 4) {
      __builtin_memcpy(to, &z[u], sizeof z[u]);
    } else {
      const typename LaneVectors<4>::D r = u < 4 ? __builtin_shufflevector(z[u], z[u], 0, 1, 2, 3)
                                                 : __builtin_shufflevector(z[u - 4], z[u - 4], 4, 5, 6, 7);
      __builtin_memcpy(to, &r, sizeof r);
    }
  }
};

/// any lane holds
template <int N>
ROLLKIN_INLINE bool any(const LaneMask<N>& c) {
  if constexpr (N == 2) {
    return (c.m[0] | c.m[1]) != 0;
  } else if constexpr (N == 4) {
    return ((c.m[0] | c.m[1]) | (c.m[2] | c.m[3])) != 0;
  } else {
    return (((c.m[0] | c.m[1]) | (c.m[2] | c.m[3])) | ((c.m[4] | c.m[5]) | (c.m[6] | c.m[7]))) != 0;
  }
}

/// `c ? a : b` per lane on Eigen vectors of lanes (one mask for every entry).
template <int N, int R>
ROLLKIN_INLINE Eigen::Matrix<DoubleLanes<N>, R, 1> select(const LaneMask<N>& c, const Eigen::Matrix<DoubleLanes<N>, R, 1>& a,
                                                         const Eigen::Matrix<DoubleLanes<N>, R, 1>& b) {
  Eigen::Matrix<DoubleLanes<N>, R, 1> r;
  for (int i = 0; i < R; ++i) r(i) = select(c, a(i), b(i));
  return r;
}

}  // namespace detail
ROLLKIN_END_NAMESPACE

namespace Eigen {
template <int N>
struct NumTraits<rollkin::detail::DoubleLanes<N>> : GenericNumTraits<double> {
  using L = rollkin::detail::DoubleLanes<N>;
  using Real = L;
  using NonInteger = L;
  using Literal = L;
  using Nested = L;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0, ReadCost = 1, AddCost = 1, MulCost = 1 };
  static inline L epsilon() { return L(std::numeric_limits<double>::epsilon()); }
  static inline L dummy_precision() { return L(1e-12); }
  static inline L highest() { return L(std::numeric_limits<double>::max()); }
  static inline L lowest() { return L(std::numeric_limits<double>::lowest()); }
};
namespace internal {
/// Fixed-size vectors of lanes take no alignment of Eigen's: each entry is aligned as its vector
/// type (Eigen's 16 would be below the 32 of four lanes, which Clang rejects).
template <int N, int Size>
struct compute_default_alignment<rollkin::detail::DoubleLanes<N>, Size> {
  enum { value = 0 };
};
}  // namespace internal
}  // namespace Eigen
#endif

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#pragma once
/// @file moment_sums.hpp
/// @brief One-pass partial sums for measure.hpp's VectorStats, for callers that combine many
/// statistics over MPI ranks in one reduction (the in-situ LAMMPS compute): per set of N-vectors
/// the count, Σv, Σ|v| and Σ|v|², as moment_size<N> consecutive doubles of the caller's array,
/// so that every set's sums (and the caller's own) are reduced in one call.
///
/// The result is vector_stats's (the same definitions: |mean vector|, mean magnitude, population
/// standard deviation of the magnitudes) to rounding: the variance is Σ|v|²/n − (Σ|v|/n)², whose
/// relative error is about ε mean²/std² (vector_stats computes it in a second pass).
#include "measure.hpp"

#include <Eigen/Core>
#include <rollkin/detail/batch_simd.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace dem {

/// Doubles of one set's sums: count, Σv (N), Σ|v|, Σ|v|².
template <int N>
inline constexpr int moment_size = N + 3;

/// Adds the N-vector v (N values) to the sums s (moment_size<N> doubles). The magnitude of a
/// 1-vector is |v|: √(v²) bitwise wherever v² is a normal number (IEEE square root
/// and product, correctly rounded), without its square root.
template <int N>
inline void moment_add(double* s, const double* v) {
  double mag2 = 0;
  for (int k = 0; k < N; ++k) {
    s[1 + k] += v[k];
    mag2 += v[k] * v[k];
  }
  s[0] += 1;
  s[N + 1] += N == 1 ? std::abs(v[0]) : std::sqrt(mag2);
  s[N + 2] += mag2;
}

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX__)
#define DEM_MOMENT_AVX 1
/// Four doubles in one AVX register (GCC/Clang vector extension).
typedef double MomentLanes4 __attribute__((__vector_size__(32)));
typedef long long MomentMask4 __attribute__((__vector_size__(32)));

/// moment_add_rows' loop in AVX (256-bit: its square roots four at a time, vsqrtpd, where the
/// SSE2 code takes two): the same operations on the same four lanes in the same order, and the
/// lanes' totals added as Eigen adds an Array4d's (l0 + l2) + (l1 + l3); no FMA (target "avx"),
/// so the same bits. Returns the vectors done (a multiple of 4).
template <int N>
__attribute__((target("avx"))) std::ptrdiff_t moment_add_rows_avx(double* s, const double* a, std::ptrdiff_t stride,
                                                                  std::ptrdiff_t n) {
  using V = MomentLanes4;
  constexpr std::size_t uN = N;
  V sum[uN], mag = {0, 0, 0, 0}, mag2 = {0, 0, 0, 0};
  for (std::size_t c = 0; c < uN; ++c) sum[c] = V{0, 0, 0, 0};
  std::ptrdiff_t k = 0;
  for (; k + 4 <= n; k += 4) {
    V m2 = {0, 0, 0, 0}, x1 = m2;
    for (std::size_t c = 0; c < uN; ++c) {
      V x;
      __builtin_memcpy(&x, a + static_cast<std::ptrdiff_t>(c) * stride + k, sizeof x);
      sum[c] += x;
      m2 += x * x;
      x1 = x;
    }
    if constexpr (N == 1) {
      const MomentMask4 no_sign = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL, 0x7fffffffffffffffLL,
                                   0x7fffffffffffffffLL};
      mag += reinterpret_cast<V>(reinterpret_cast<MomentMask4>(x1) & no_sign);  // |v|
    } else {
      mag += __builtin_ia32_sqrtpd256(m2);
    }
    mag2 += m2;
  }
  for (std::size_t c = 0; c < uN; ++c) s[1 + c] += (sum[c][0] + sum[c][2]) + (sum[c][1] + sum[c][3]);
  s[N + 1] += (mag[0] + mag[2]) + (mag[1] + mag[3]);
  s[N + 2] += (mag2[0] + mag2[2]) + (mag2[1] + mag2[3]);
  s[0] += static_cast<double>(k);
  return k;
}
/// Whether to take moment_add_rows_avx: the CPU has AVX and ROLLKIN_SIMD is not `generic`, as
/// for the force loop's VEX clone (rollkin::detail::vex_encoding, checked once).
inline bool moment_avx() { return rollkin::detail::vex_encoding(); }
#endif

/// moment_add_rows' loop in Eigen packets (two SSE2 packets, or one AVX packet, per four
/// vectors; square roots included). Returns the vectors done (a multiple of 4).
template <int N>
inline std::ptrdiff_t moment_add_rows_packets(double* s, const double* a, std::ptrdiff_t stride, std::ptrdiff_t n) {
  using P = Eigen::Array4d;
  constexpr std::size_t uN = N;
  P sum[uN], mag = P::Zero(), mag2 = P::Zero();
  for (std::size_t c = 0; c < uN; ++c) sum[c].setZero();
  std::ptrdiff_t k = 0;
  for (; k + 4 <= n; k += 4) {
    P m2 = P::Zero(), x1 = P::Zero();
    for (std::size_t c = 0; c < uN; ++c) {
      const P x = P::Map(a + static_cast<std::ptrdiff_t>(c) * stride + k);
      sum[c] += x;
      m2 += x * x;
      x1 = x;
    }
    if constexpr (N == 1)
      mag += x1.abs();  // as moment_add: |v|, not √(v²)
    else
      mag += m2.sqrt();
    mag2 += m2;
  }
  for (std::size_t c = 0; c < uN; ++c) s[1 + c] += sum[c].sum();
  s[N + 1] += mag.sum();
  s[N + 2] += mag2.sum();
  s[0] += static_cast<double>(k);
  return k;
}

/// Adds n N-vectors given as N rows (SoA: component c of vector k at a[c * stride + k]) to the
/// sums s, as n calls of moment_add would: the same terms (|v|² as moment_add's, in the same
/// order), in one pass, four vectors at a time (moment_add_rows_packets), so summed in another
/// order: equal to rounding. On a CPU with AVX (x86-64 builds without -mavx),
/// moment_add_rows_avx: the same bits (`avx = false`: the SSE2 code alone).
template <int N>
inline void moment_add_rows(double* s, const double* a, std::ptrdiff_t stride, std::ptrdiff_t n, bool avx = true) {
#if DEM_MOMENT_AVX
  std::ptrdiff_t k = avx && moment_avx() ? moment_add_rows_avx<N>(s, a, stride, n)
                                         : moment_add_rows_packets<N>(s, a, stride, n);
#else
  (void)avx;
  std::ptrdiff_t k = moment_add_rows_packets<N>(s, a, stride, n);
#endif
  double v[static_cast<std::size_t>(N)];
  for (; k < n; ++k) {  // the last n mod 4
    for (std::size_t c = 0; c < static_cast<std::size_t>(N); ++c) v[c] = a[static_cast<std::ptrdiff_t>(c) * stride + k];
    moment_add<N>(s, v);
  }
}

/// The statistics of the vectors v / scale from their (reduced) sums s.
template <int N>
inline VectorStats moment_stats(const double* s, double scale) {
  VectorStats st;
  st.count = static_cast<long>(s[0]);
  if (st.count == 0) return st;
  const double n = s[0];
  double m2 = 0;
  for (int k = 0; k < N; ++k) m2 += (s[1 + k] / n) * (s[1 + k] / n);
  st.abs_mean = std::sqrt(m2) / scale;
  const double mean = s[N + 1] / n;
  st.mean_mag = mean / scale;
  st.std_mag = std::sqrt(std::max(0.0, s[N + 2] / n - mean * mean)) / scale;
  return st;
}

}  // namespace dem

#pragma once
/// @file detail/vec_packets.hpp
/// @brief A double 3-vector as two SSE2 packets, (x, y) and (z, ·), and the operations of the
/// law's 3-vector helpers on them (types.hpp, rotations.hpp), for g++ with Eigen's SSE2 code
/// (`ROLLKIN_VEC_PACKETS`). Each lane does the scalar code's operations in its order (no FMA,
/// no reassociation), so the results are the same bits; the packets are loaded and stored the
/// way `vec_of` and Eigen's SSE2 code store a 3-vector ((x, y) at once, z alone), which lets g++
/// keep them in registers between inlined helpers (docs/contact-law.md, Speed). Included by
/// types.hpp.

#include <Eigen/Core>

#include "../config.hpp"

/// The packets of the vector helpers and of `vec_of`: g++ with Eigen's SSE2 code. Clang pairs the
/// products and keeps such vectors in registers by itself (with vec_of's packets its pair style
/// was 4 % slower; docs/contact-law.md, Speed).
#if defined(EIGEN_VECTORIZE_SSE2) && !defined(__clang__)
#define ROLLKIN_VEC_PACKETS 1
#endif

#if defined(ROLLKIN_VEC_PACKETS)
#include <emmintrin.h>

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// (x, y) and (z, ·) of a double 3-vector.
struct P3 {
  __m128d xy, z;
};
/// x in both lanes (the 3-vectors' z; `_mm_set_sd`'s zero lane costs the same register move, in
/// the VEX encoding one that valgrind 3.19 does not decode).
ROLLKIN_INLINE __m128d p_lane0(double x) { return _mm_set1_pd(x); }
ROLLKIN_INLINE P3 p3_load(const double* p) { return {_mm_loadu_pd(p), p_lane0(p[2])}; }
ROLLKIN_INLINE void p3_store(double* p, const P3& a) {
  _mm_storeu_pd(p, a.xy);
  _mm_store_sd(p + 2, a.z);
}
ROLLKIN_INLINE P3 p3_add(const P3& a, const P3& b) { return {_mm_add_pd(a.xy, b.xy), _mm_add_sd(a.z, b.z)}; }
ROLLKIN_INLINE P3 p3_sub(const P3& a, const P3& b) { return {_mm_sub_pd(a.xy, b.xy), _mm_sub_sd(a.z, b.z)}; }
/// s a, s in both lanes of `s`.
ROLLKIN_INLINE P3 p3_scale(__m128d s, const P3& a) { return {_mm_mul_pd(s, a.xy), _mm_mul_sd(s, a.z)}; }
/// a × b: x = a1 b2 − a2 b1, y = a2 b0 − a0 b2 (one packet each product), z = a0 b1 − a1 b0.
ROLLKIN_INLINE P3 p3_cross(const P3& a, const P3& b) {
  const __m128d a12 = _mm_shuffle_pd(a.xy, a.z, 1), b12 = _mm_shuffle_pd(b.xy, b.z, 1);
  const __m128d a20 = _mm_unpacklo_pd(a.z, a.xy), b20 = _mm_unpacklo_pd(b.z, b.xy);
  const __m128d xy = _mm_sub_pd(_mm_mul_pd(a12, b20), _mm_mul_pd(a20, b12));
  const __m128d p = _mm_mul_pd(a.xy, _mm_shuffle_pd(b.xy, b.xy, 1));  // (a0 b1, a1 b0)
  return {xy, _mm_sub_sd(p, _mm_unpackhi_pd(p, p))};
}
/// The lanes' sum p0 + p1, in lane 0.
ROLLKIN_INLINE __m128d p2_hsum(__m128d p) { return _mm_add_sd(p, _mm_unpackhi_pd(p, p)); }
/// (a0 b0 + a1 b1) + a2 b2 in lane 0 (`dot_of`'s order in double).
ROLLKIN_INLINE __m128d p3_dot(const P3& a, const P3& b) {
  return _mm_add_sd(p2_hsum(_mm_mul_pd(a.xy, b.xy)), _mm_mul_sd(a.z, b.z));
}
/// Lane 0 in both lanes.
ROLLKIN_INLINE __m128d p_bcast(__m128d s) { return _mm_unpacklo_pd(s, s); }
/// A quaternion (w, x, y, z) as its packets (w, x), (y, z).
struct P4 {
  __m128d wx, yz;
};
ROLLKIN_INLINE P4 p4_load(const double* p) { return {_mm_loadu_pd(p), _mm_loadu_pd(p + 2)}; }
ROLLKIN_INLINE void p4_store(double* p, const P4& q) {
  _mm_storeu_pd(p, q.wx);
  _mm_storeu_pd(p + 2, q.yz);
}
/// Its vector part (x, y, z).
ROLLKIN_INLINE P3 p4_vec(const P4& q) { return {_mm_shuffle_pd(q.wx, q.yz, 1), _mm_unpackhi_pd(q.yz, q.yz)}; }
/// The quaternion (lane 0 of w, v).
ROLLKIN_INLINE P4 p4_of(__m128d w, const P3& v) { return {_mm_unpacklo_pd(w, v.xy), _mm_shuffle_pd(v.xy, v.z, 1)}; }

}  // namespace detail

ROLLKIN_END_NAMESPACE
#endif

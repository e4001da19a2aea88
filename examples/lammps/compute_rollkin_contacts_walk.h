// compute rollkin/contacts: the walk over the pair style's neighbour list (see
// compute_rollkin_contacts.h). LAMMPS's list changes only when it is rebuilt (the local indices of
// owned and ghost atoms too), so the pairs of the compute's group are read out of it once per
// build into a flat candidate list (p = j, q = i; LAMMPS's normal points from j to i), with what
// each pair needs decided once: which of its atoms this rank counts and whether this rank keeps
// it. Every evaluation then tests the candidates for touching in one branch-free loop over
// contiguous arrays; on a CPU with AVX2 (and ROLLKIN_SIMD not generic) four candidates at a time
// when every candidate is counted and kept (touching_kept_avx2: the same contacts, in order).
#pragma once

#include "lmptype.h"
#include "neigh_list.h"

#include <rollkin/detail/batch_simd.hpp>  // rollkin::detail::resolve_simd_path: the CPU's AVX2

#include <cstddef>
#include <vector>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__)
#include <immintrin.h>
#define ROLLKIN_LAMMPS_WALK_AVX2 1
#endif

namespace rollkin_lammps {

/// Exactly once over the ranks: with newton_pair off a pair (i, ghost j) is also in the list of
/// the rank that owns j, as (j, ghost i). Keep it where the tag parity says (the rule LAMMPS's
/// own per-pair computes follow; itag != jtag) ...
inline bool kept_by_tags(LAMMPS_NS::tagint itag, LAMMPS_NS::tagint jtag) {
  return itag < jtag ? (itag + jtag) % 2 == 0 : (itag + jtag) % 2 == 1;
}
/// ... and a contact with its own periodic image (equal tags) where j lies above i (z, then y,
/// then x).
inline bool kept_by_position(const double *xi, const double *xj) {
  if (xj[2] != xi[2]) return xj[2] > xi[2];
  if (xj[1] != xi[1]) return xj[1] > xi[1];
  return xj[0] > xi[0];
}

#if ROLLKIN_LAMMPS_WALK_AVX2
/// The bytes of _mm_shuffle_epi8 that pack the 32-bit lanes set in a 4-bit mask to the front, in
/// order (the rest zero): ContactWalk::touching_kept_avx2's contact list.
struct WalkPackTable {
  alignas(16) unsigned char bytes[16][16] = {};
  constexpr WalkPackTable() {
    for (int b = 0; b < 16; ++b) {
      int o = 0;
      for (int l = 0; l < 4; ++l)
        if (b >> l & 1)
          for (int c = 0; c < 4; ++c) bytes[b][o++] = static_cast<unsigned char>(4 * l + c);
      while (o < 16) bytes[b][o++] = 0x80;
    }
  }
};
inline constexpr WalkPackTable kWalkPack{};
#endif

/// The candidate pairs of one neighbour-list build and their touching test.
class ContactWalk {
 public:
  /// Whether the candidates are those of `list` as built `build` (Neighbor::ncalls).
  bool current(const LAMMPS_NS::NeighList *list, LAMMPS_NS::bigint build) const {
    return list == list_ && build == build_;
  }
  void invalidate() { list_ = nullptr; }

  /// Reads the pairs (i, j) of `list` whose atoms are both in the group (mask & groupbit) into the
  /// candidates, for build `build`.
  void read(const LAMMPS_NS::NeighList *list, LAMMPS_NS::bigint build, const int *mask,
            int groupbit, const LAMMPS_NS::tagint *tag, int nlocal, bool newton_pair) {
    js_.clear();
    is_.clear();
    flags_.clear();
    all_counted_kept_ = true;
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      if (!(mask[i] & groupbit)) continue;
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; ++jj) {
        const int j = jlist[jj] & NEIGHMASK;
        if (!(mask[j] & groupbit)) continue;
        // With newton_pair off a pair (i, ghost j) is also listed by the rank that owns j, which
        // counts it for j: this rank counts it for i only, and keeps it by counted_here.
        const bool shared = !newton_pair && j >= nlocal;
        unsigned char f = shared ? 0 : kCountP | kKeep;
        if (shared && tag[i] == tag[j])
          f |= kByPosition;
        else if (shared && kept_by_tags(tag[i], tag[j]))
          f |= kKeep;
        js_.push_back(j);
        is_.push_back(i);
        flags_.push_back(f);
        all_counted_kept_ &= f == (kCountP | kKeep);
      }
    }
    list_ = list;
    build_ = build;
  }

  std::size_t size() const { return js_.size(); }

  /// The touching candidates at positions x (3 per atom; |x_i - x_j| < r_i + r_j, LAMMPS's
  /// test): this rank's contacts into p, q (size() elements of room each), the contacts of each
  /// atom added to count. Returns the number of contacts.
  std::size_t touching(const double *x, const double *radius, int *count, int *p, int *q) const {
    if (all_counted_kept_) {
#if ROLLKIN_LAMMPS_WALK_AVX2
      if (avx2()) return touching_kept_avx2(x, radius, count, p, q);
#endif
      return touching_kept(x, radius, count, p, q, 0, 0);
    }
    std::size_t m = 0;
    const std::size_t n = js_.size();
    for (std::size_t k = 0; k < n; ++k) {
      const int j = js_[k], i = is_[k];
      const unsigned char f = flags_[k];
      const double *xi = x + 3 * static_cast<std::size_t>(i), *xj = x + 3 * static_cast<std::size_t>(j);
      // no branch on the test (about half the candidates touch): the others add nothing
      const bool touch = touches(xi, xj, radius[i] + radius[j]);
      bool keep = (f & kKeep) != 0;
      if (f & kByPosition) keep = kept_by_position(xi, xj);  // rare: a contact with its own image
      count[static_cast<std::size_t>(i)] += touch;
      count[static_cast<std::size_t>(j)] += touch & ((f & kCountP) != 0);
      p[m] = j;
      q[m] = i;
      m += touch & keep;
    }
    return m;
  }

  std::size_t memory() const { return (js_.capacity() + is_.capacity()) * sizeof(int) + flags_.capacity(); }

 private:
  static constexpr unsigned char kCountP = 1, kKeep = 2, kByPosition = 4;
  /// LAMMPS's test |x_i - x_j| < r_i + r_j, in its arithmetic.
  static bool touches(const double *xi, const double *xj, double radsum) {
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    return !(dx * dx + dy * dy + dz * dz >= radsum * radsum);
  }
  /// touching() when every candidate is counted for both atoms and kept (newton_pair on, or no
  /// pair shared with another rank): the same contacts and counts without the flags, from
  /// candidate k0 on, the first m0 contacts found already.
  std::size_t touching_kept(const double *x, const double *radius, int *count, int *p, int *q,
                            std::size_t k0, std::size_t m0) const {
    std::size_t m = m0;
    const int *js = js_.data(), *is = is_.data();
    const std::size_t n = js_.size();
    for (std::size_t k = k0; k < n; ++k) {
      const int j = js[k], i = is[k];
      const bool touch = touches(x + 3 * static_cast<std::size_t>(i), x + 3 * static_cast<std::size_t>(j),
                                 radius[i] + radius[j]);
      count[static_cast<std::size_t>(i)] += touch;
      count[static_cast<std::size_t>(j)] += touch;
      p[m] = j;
      q[m] = i;
      m += touch;
    }
    return m;
  }
#if ROLLKIN_LAMMPS_WALK_AVX2
  /// Whether touching_kept_avx2 runs: the CPU has AVX2 and ROLLKIN_SIMD is not generic (the
  /// batch's vector paths' condition; found once).
  static bool avx2() {
    static const bool on =
        rollkin::detail::resolve_simd_path(rollkin::SimdPath::automatic) != rollkin::SimdPath::generic;
    return on;
  }
  /// touching_kept with the test four candidates at a time in AVX2 registers (the positions and
  /// radii gathered): touches()'s operations in its order, no FMA (target "avx2" alone), so the
  /// same decisions; the touching lanes' j and i packed into p and q in order (a shuffle by the
  /// lanes' mask, written four at a time: p and q have room), then the counts from the contacts.
  __attribute__((target("avx2"))) std::size_t touching_kept_avx2(const double *x, const double *radius,
                                                                 int *count, int *p, int *q) const {
    std::size_t m = 0, k = 0;
    const int *js = js_.data(), *is = is_.data();
    const std::size_t n = js_.size();
    const __m128i three = _mm_set1_epi32(3);
    for (; k + 4 <= n; k += 4) {
      const __m128i j4 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(js + k));
      const __m128i i4 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(is + k));
      const __m128i j3 = _mm_mullo_epi32(j4, three), i3 = _mm_mullo_epi32(i4, three);
      const __m256d dx = _mm256_sub_pd(_mm256_i32gather_pd(x, i3, 8), _mm256_i32gather_pd(x, j3, 8));
      const __m256d dy = _mm256_sub_pd(_mm256_i32gather_pd(x + 1, i3, 8), _mm256_i32gather_pd(x + 1, j3, 8));
      const __m256d dz = _mm256_sub_pd(_mm256_i32gather_pd(x + 2, i3, 8), _mm256_i32gather_pd(x + 2, j3, 8));
      const __m256d rs = _mm256_add_pd(_mm256_i32gather_pd(radius, i4, 8), _mm256_i32gather_pd(radius, j4, 8));
      const __m256d d2 =
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
      // !(d2 >= rs²): not greater or equal, true where unordered (a NaN), as touches()
      const int bits = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(rs, rs), _CMP_NGE_UQ));
      const __m128i pack = _mm_load_si128(reinterpret_cast<const __m128i *>(kWalkPack.bytes[bits]));
      _mm_storeu_si128(reinterpret_cast<__m128i *>(p + m), _mm_shuffle_epi8(j4, pack));
      _mm_storeu_si128(reinterpret_cast<__m128i *>(q + m), _mm_shuffle_epi8(i4, pack));
      m += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(bits)));
    }
    for (std::size_t c = 0; c < m; ++c) {  // the counts of the contacts found so far
      count[static_cast<std::size_t>(p[c])] += 1;
      count[static_cast<std::size_t>(q[c])] += 1;
    }
    return touching_kept(x, radius, count, p, q, k, m);  // the last n mod 4
  }
#endif
  std::vector<int> js_, is_;  // the candidates (j, i) = (p, q)
  std::vector<unsigned char> flags_;
  bool all_counted_kept_ = true;  // every flag kCountP | kKeep
  const LAMMPS_NS::NeighList *list_ = nullptr;
  LAMMPS_NS::bigint build_ = -1;
};

}  // namespace rollkin_lammps

// compute rollkin/contacts: the walk over the pair style's neighbour list (see
// compute_rollkin_contacts.h). LAMMPS's list changes only when it is rebuilt (the local indices of
// owned and ghost atoms too), so the pairs of the compute's group are read out of it once per
// build into a flat candidate list (p = j, q = i; LAMMPS's normal points from j to i), with what
// each pair needs decided once: which of its atoms this rank counts and whether this rank keeps
// it. Every evaluation then tests the candidates for touching over contiguous arrays, four at a
// time with AVX2 gathers where the batch runs a vector path.
#pragma once

#include "lmptype.h"
#include "neigh_list.h"

#include <rollkin/batch.hpp>  // simd_path, and detail/batch_simd.hpp's gathers

#include <cstddef>
#include <cstring>
#include <vector>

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
    p_.clear();
    q_.clear();
    flags_.clear();
    all_own_ = true;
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
        p_.push_back(j);
        q_.push_back(i);
        flags_.push_back(f);
        all_own_ &= f == (kCountP | kKeep);
      }
    }
    list_ = list;
    build_ = build;
  }

  std::size_t size() const { return p_.size(); }

  /// The touching candidates at positions x (3 per atom, `nall` atoms; |x_i - x_j| < r_i + r_j,
  /// LAMMPS's test): this rank's contacts into p, q (size() elements of room each), the contacts
  /// of each atom added to count. Returns the number of contacts. Where the batch runs a vector
  /// path (rollkin::batch::simd_path), the test runs four candidates at a time (touching_avx2).
  std::size_t touching(const double *x, const double *radius, int nall, int *count, int *p, int *q) const {
#if ROLLKIN_SIMD_DISPATCH
    if (rollkin::batch::simd_path() != rollkin::SimdPath::generic && nall <= 0x7fffffff / 3)
      return touching_avx2(x, radius, count, p, q);
#endif
    (void)nall;
    std::size_t m = 0;
    for (std::size_t k = 0; k < p_.size(); ++k)
      if (touches(x, radius, k)) add(x, k, count, p, q, m);
    return m;
  }

  std::size_t memory() const { return (p_.capacity() + q_.capacity()) * sizeof(int) + flags_.capacity(); }

 private:
  static constexpr unsigned char kCountP = 1, kKeep = 2, kByPosition = 4;

  /// Candidate k's touching test, in this order of operations (touching_avx2 repeats it lane by lane).
  bool touches(const double *x, const double *radius, std::size_t k) const {
    const int j = p_[k], i = q_[k];
    const double *xi = x + 3 * static_cast<std::size_t>(i), *xj = x + 3 * static_cast<std::size_t>(j);
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    const double radsum = radius[i] + radius[j];
    return !(dx * dx + dy * dy + dz * dz >= radsum * radsum);
  }
  /// Touching candidate k: counted for its atoms, kept as contact m if this rank keeps it.
  void add(const double *x, std::size_t k, int *count, int *p, int *q, std::size_t &m) const {
    const int j = p_[k], i = q_[k];
    const unsigned char f = flags_[k];
    bool keep = (f & kKeep) != 0;
    if (f & kByPosition)  // rare: a contact with its own image
      keep = kept_by_position(x + 3 * static_cast<std::size_t>(i), x + 3 * static_cast<std::size_t>(j));
    count[static_cast<std::size_t>(i)] += 1;
    count[static_cast<std::size_t>(j)] += f & kCountP;
    p[m] = j;
    q[m] = i;
    m += keep;
  }

#if ROLLKIN_SIMD_DISPATCH
  /// `touches` for four candidates at a time: AVX2 gathers of the positions and radii, the same
  /// IEEE operations in the same order in each lane (AVX2 without FMA: nothing to contract), so
  /// the same contacts in the same order.
  ROLLKIN_TARGET_GATHER std::size_t touching_avx2(const double *x, const double *radius, int *count, int *p,
                                                  int *q) const {
    typedef double V4 __attribute__((__vector_size__(32)));
    using Idx = rollkin::detail::GatherIdx4;
    const std::size_t n = p_.size();
    std::size_t m = 0, k = 0;
    for (; k + 4 <= n; k += 4) {
      Idx j, i;
      std::memcpy(&j, &p_[k], sizeof j);
      std::memcpy(&i, &q_[k], sizeof i);
      const Idx j3 = j * 3, i3 = i * 3;
      using rollkin::detail::gather_vector;
      const V4 v[8] = {gather_vector(x, i3),     gather_vector(x + 1, i3), gather_vector(x + 2, i3),
                       gather_vector(x, j3),     gather_vector(x + 1, j3), gather_vector(x + 2, j3),
                       gather_vector(radius, i), gather_vector(radius, j)};
      const V4 dx = v[0] - v[3], dy = v[1] - v[4], dz = v[2] - v[5];
      const V4 radsum = v[6] + v[7];
      const V4 d2 = dx * dx + dy * dy + dz * dz;
      const unsigned apart = static_cast<unsigned>(__builtin_ia32_movmskpd256(V4(d2 >= radsum * radsum)));
      unsigned bits = ~apart & 0xFu;
      if (all_own_) {  // newton_pair on: every contact counted for both atoms and kept
        for (; bits; bits &= bits - 1, ++m) {
          const auto l = __builtin_ctz(bits);
          count[static_cast<std::size_t>(i[l])] += 1;
          count[static_cast<std::size_t>(j[l])] += 1;
          p[m] = j[l];
          q[m] = i[l];
        }
      } else {
        for (; bits; bits &= bits - 1)
          add(x, k + static_cast<std::size_t>(__builtin_ctz(bits)), count, p, q, m);
      }
    }
    for (; k < n; ++k)
      if (touches(x, radius, k)) add(x, k, count, p, q, m);
    return m;
  }
#endif

  std::vector<int> p_, q_;
  std::vector<unsigned char> flags_;
  bool all_own_ = true;  // every candidate's flags are kCountP | kKeep (newton_pair on)
  const LAMMPS_NS::NeighList *list_ = nullptr;
  LAMMPS_NS::bigint build_ = -1;
};

}  // namespace rollkin_lammps

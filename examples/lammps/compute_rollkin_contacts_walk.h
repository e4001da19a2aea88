// compute rollkin/contacts: the walk over the pair style's neighbour list (see
// compute_rollkin_contacts.h). LAMMPS's list changes only when it is rebuilt (the local indices of
// owned and ghost atoms too), so the pairs of the compute's group are read out of it once per
// build into rows of candidates, one row per i with its j's (p = j, q = i; LAMMPS's normal points
// from j to i), with what each pair needs decided once: which of its atoms this rank counts and
// whether this rank keeps it. Every evaluation then tests the candidates for touching in one
// branch-free loop over contiguous arrays, i's position, radius and count in registers along its
// row. (A test four candidates at a time with AVX2 gathers halved the walk's instructions but
// took more time on this machine's Zen 5: not kept, docs/performance-history.md.)
#pragma once

#include "lmptype.h"
#include "neigh_list.h"

#include <cstddef>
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
    js_.clear();
    rows_.clear();
    flags_.clear();
    all_counted_kept_ = true;
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      if (!(mask[i] & groupbit)) continue;
      const int *jlist = list->firstneigh[i];
      const std::size_t first = js_.size();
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
        flags_.push_back(f);
        all_counted_kept_ &= f == (kCountP | kKeep);
      }
      if (js_.size() > first) rows_.push_back({i, js_.size()});
    }
    list_ = list;
    build_ = build;
  }

  std::size_t size() const { return js_.size(); }

  /// The touching candidates at positions x (atom k's at x + Stride k; |x_i - x_j| < r_i + r_j,
  /// LAMMPS's test): this rank's contacts into p, q (size() elements of room each), the contacts
  /// of each atom added to count. Returns the number of contacts.
  template <std::size_t Stride>
  std::size_t touching(const double *x, const double *radius, int *count, int *p, int *q) const {
    if (all_counted_kept_) return touching_kept<Stride>(x, radius, count, p, q);
    std::size_t m = 0, k = 0;
    for (const Row &r : rows_) {
      const int i = r.i;
      const double *xi = x + Stride * static_cast<std::size_t>(i);
      for (; k < r.end; ++k) {
        const int j = js_[k];
        const unsigned char f = flags_[k];
        const double *xj = x + Stride * static_cast<std::size_t>(j);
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
    }
    return m;
  }

  std::size_t memory() const {
    return js_.capacity() * sizeof(int) + rows_.capacity() * sizeof(Row) + flags_.capacity();
  }

 private:
  static constexpr unsigned char kCountP = 1, kKeep = 2, kByPosition = 4;
  struct Row {  // the candidates (i, js_[k]) for k from the previous row's end up to end
    int i;          // q
    std::size_t end;
  };
  /// LAMMPS's test |x_i - x_j| < r_i + r_j, in its arithmetic.
  static bool touches(const double *xi, const double *xj, double radsum) {
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    return !(dx * dx + dy * dy + dz * dz >= radsum * radsum);
  }
  /// touching() when every candidate is counted for both atoms and kept (newton_pair on, or no
  /// pair shared with another rank): the same contacts and counts without the flags.
  template <std::size_t Stride>
  std::size_t touching_kept(const double *x, const double *radius, int *count, int *p, int *q) const {
    std::size_t m = 0, k = 0;
    const int *js = js_.data();
    for (const Row &r : rows_) {
      const int i = r.i;
      const double *xi = x + Stride * static_cast<std::size_t>(i);
      const double ri = radius[i];  // xi's values stay in registers too (the stores are ints)
      int ci = 0;  // i's contacts in this row, in a register (no store-to-load chain on count[i])
      for (; k < r.end; ++k) {
        const int j = js[k];
        const bool touch = touches(xi, x + Stride * static_cast<std::size_t>(j), ri + radius[j]);
        ci += touch;
        count[static_cast<std::size_t>(j)] += touch;
        p[m] = j;
        q[m] = i;
        m += touch;
      }
      count[static_cast<std::size_t>(i)] += ci;
    }
    return m;
  }
  std::vector<int> js_;               // the candidates' j (p), row by row
  std::vector<Row> rows_;             // one per i (q) with candidates, in the list's order
  std::vector<unsigned char> flags_;  // per candidate
  bool all_counted_kept_ = true;  // every flag kCountP | kKeep
  const LAMMPS_NS::NeighList *list_ = nullptr;
  LAMMPS_NS::bigint build_ = -1;
};

}  // namespace rollkin_lammps

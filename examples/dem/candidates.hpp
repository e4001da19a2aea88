#pragma once
// The touching candidates of the driver's force loop: the neighbour-list entries whose pair was
// closer than R_i + R_j + s (s = Candidates::skin, a fraction of the list's skin) at the last
// full pass, with a bound on how far the particles have moved since. While the bound stays
// below s, no other entry can touch, so pass 1 (force_pass.hpp) walks only the candidates; when
// it does not, pass 1 walks every entry and records the candidates again (in the same pass).
// The candidates of a row are a subsequence of its entries in entry order, and every entry left
// out is one the full pass finds apart (and releases there), so the forces, histories and sums
// are bitwise those of the full pass at every step.
//
// The bound, with F = H H_ref^-1 (H_ref the cell at the full pass): d_i = x_i - F x_i,ref moves
// in a drift x <- A (x + dt v) (A = H_new H^-1) to A (d_i + dt v_i), so
// D <- (1 + |A - I|) (D + dt max|v_i|) bounds max|d_i| (|A| <= 1 + |A - I|, Frobenius). A pair
// apart by more than R_i + R_j + s at the full pass is then apart by more than
// (R_i + R_j + s)(1 - |F - I|) - 2 D >= R_i + R_j as long as 2 D + |F - I| cut < s, cut =
// 2 max(R) + s (the list check's argument, NeighbourList::stale, with s for the skin). A safety
// factor of 0.9 on s covers the round-off of the positions.
#include "types.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace dem {

/// Candidate entries per row, their j sides per particle, and the movement bound since they
/// were recorded.
template <int Dim>
struct Candidates {
  using M = Mat<Dim>;

  /// Candidates of row i: entries k[row[i] .. end[i]) (k is indexed like the entries).
  std::vector<std::int32_t> k;
  std::vector<std::int32_t> end;
  /// The j sides of the candidates, for pass 2: particle p gathers NeighbourList::jside at
  /// jk[inc_row[p] .. jend[p]) (jk is indexed like the j sides), in slot order. Every other
  /// j side is zero (+0: its pair does not touch), and a sum that starts at +0 is unchanged by
  /// adding +0 (round to nearest gives -0 only for -0 + -0 and -0 - +0, so it never holds
  /// -0), hence skipping them gives bitwise the same sums.
  std::vector<std::int32_t> jk;
  std::vector<std::int32_t> jend;
  std::vector<std::uint8_t> slot_mark;  ///< 1 if the j side at this slot is a candidate's
  double skin = 0;       ///< s: a pair is a candidate if closer than R_i + R_j + s
  double cut = 0;        ///< 2 max(R) + s at the full pass
  M H_ref = M::Zero();   ///< cell at the full pass
  M H_last = M::Zero();  ///< cell at the last force evaluation
  double drift = 0;      ///< D: bound on max|x_i - F x_i,ref|
  std::int64_t builds = -1;    ///< NeighbourList::builds at the full pass
  std::size_t entries = 0;     ///< list entries at the full pass
  bool recorded = false;  ///< the last force evaluation recorded or used the candidates
  bool advanced = false;  ///< one drift since the last force evaluation, with D updated
  std::int64_t records = 0;  ///< full passes so far (they record the candidates)
  std::int64_t walks = 0;    ///< passes over the candidates only so far

  /// Size the arrays for a full pass over `n_entries` entries of n rows.
  void prepare_full(std::size_t n, std::size_t n_entries) {
    k.resize(n_entries);
    end.resize(n);
    jk.resize(n_entries);
    jend.resize(n);
    slot_mark.resize(n_entries);
  }
  /// After a full pass marked the slots: the candidates' j sides of particles [p0, p1), from
  /// the incidence rows inc (NeighbourList::inc_row).
  void collect_j_sides(const std::int32_t* inc, std::size_t p0, std::size_t p1) {
    for (std::size_t p = p0; p < p1; ++p) {
      auto m = static_cast<std::size_t>(inc[p]);
      const auto send = static_cast<std::size_t>(inc[p + 1]);
      for (auto sl = static_cast<std::size_t>(inc[p]); sl < send; ++sl) {
        jk[m] = static_cast<std::int32_t>(sl);  // kept only if marked
        m += slot_mark[sl];
      }
      jend[p] = static_cast<std::int32_t>(m);
    }
  }
  /// A full pass at cell H recorded the candidates of the list's `n_entries` entries.
  void recorded_at(const M& H, double max_radius, std::int64_t list_builds,
                   std::size_t n_entries) {
    cut = 2 * max_radius + skin;
    H_ref = H;
    drift = 0;
    builds = list_builds;
    entries = n_entries;
    recorded = true;
    ++records;
  }
  /// After a force evaluation at cell H (full or not).
  void evaluated_at(const M& H) {
    H_last = H;
    advanced = false;
  }
  /// The drift from cell H to H_new = A H, with max|v_i|^2 = vmax2 and time step dt. Only a
  /// drift that directly follows a force evaluation at H advances the bound; any other
  /// sequence (a state loaded or set by hand) drops the candidates.
  void drifted(const M& H, const M& H_new, double vmax2, double dt) {
    if (!recorded || advanced || H != H_last) {
      recorded = false;
      return;
    }
    const M A = H_new * H.inverse();  // as in System::first_half()
    drift = (1 + (A - M::Identity()).norm()) * (drift + dt * std::sqrt(vmax2));
    advanced = true;
  }
  /// True if pass 1 may walk the candidates only at cell H for a list of `n_entries` entries
  /// from build `list_builds` (`n` rows).
  bool usable(const M& H, std::int64_t list_builds, std::size_t n, std::size_t n_entries) const {
    if (!recorded || !advanced || builds != list_builds || entries != n_entries ||
        end.size() != n || skin <= 0)
      return false;
    const double eps = (H * H_ref.inverse() - M::Identity()).norm();
    return 2 * drift + eps * cut < 0.9 * skin;
  }
};

}  // namespace dem

// pair_style rollkin/granular (pair_rollkin_granular.h): the ids of the fix NEIGH_HISTORY that keeps
// its contact history, and a view of that fix's per-neighbour data.
#pragma once

#include "fix.h"
#include "pair.h"

namespace rollkin_lammps {
namespace pair_fix {

inline constexpr const char *kFixId = "NEIGH_HISTORY_ROLLKIN";
inline constexpr const char *kDummyId = "NEIGH_HISTORY_ROLLKIN_DUMMY";

/// The public data members at the head of LAMMPS_NS::FixNeighHistory (29 Sep 2021), whose
/// header Debian does not ship: the per-neighbour flags and values the fix keeps for the
/// pair's list, and the pair it serves. A view of the fix "NEIGH_HISTORY" creates; never built.
struct NeighHistoryView : public LAMMPS_NS::Fix {
  int nlocal_neigh, nall_neigh, use_bit_flag;
  int **firstflag;
  double **firstvalue;
  LAMMPS_NS::Pair *pair;
};
inline NeighHistoryView *view(LAMMPS_NS::Fix *f) { return static_cast<NeighHistoryView *>(f); }

}  // namespace pair_fix
}  // namespace rollkin_lammps

// pair_style rollkin/granular (pair_rollkin_granular.h; docs/pair-style.md): the set-up of a run
// (init_style: the checks, the history fix, the loop's compile-time modes) and the style's
// registration. No rollkin kernels: a light translation unit.
#include "pair_rollkin_granular.h"

#include "pair_rollkin_granular_fix.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace rollkin_lammps {
using pair_fix::kDummyId;
using pair_fix::kFixId;

void PairRollkinGranular::add_placeholder() {
  if (modify->find_fix(kDummyId) < 0 && modify->find_fix(kFixId) < 0)
    modify->add_fix(std::string(kDummyId) + " all DUMMY");
}

void PairRollkinGranular::error_all(const std::string &message) {
  error->all(FLERR, std::string("pair rollkin/granular: ") + message);
}

void PairRollkinGranular::init_style() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error_all("requires atom_style sphere (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0) error_all("requires ghost atoms store velocity: comm_modify vel yes");
  if (!atom->tag_enable) error_all("requires atom IDs (for the contact history)");
  if (!(update->dt > 0) || !std::isfinite(update->dt)) error_all("requires a positive finite timestep");

  neighbor->request(this, instance_me);

  if (modify->find_fix(kFixId) < 0) {
    const std::string fix = std::string(kFixId) + " all NEIGH_HISTORY " + std::to_string(kHistory);
    if (modify->find_fix(kDummyId) >= 0) modify->replace_fix(kDummyId, fix, 1);
    else modify->add_fix(fix, 1);
  }
  const int ifix = modify->find_fix(kFixId);
  if (ifix < 0 || std::strcmp(modify->fix[ifix]->style, "NEIGH_HISTORY") != 0)
    error_all("could not create its fix NEIGH_HISTORY");
  fix_history_ = modify->fix[ifix];
  pair_fix::view(fix_history_)->pair = this;

  for (int i = 0; i < modify->nfix; i++)
    if (modify->fix[i]->rigid_flag) error_all("does not support rigid bodies (fix rigid)");
  const int ifreeze = modify->find_fix_by_style("^freeze");
  freeze_group_bit_ = ifreeze < 0 ? 0 : modify->fix[ifreeze]->groupbit;
  if (modify->find_fix_by_style("^pour") >= 0 || modify->find_fix_by_style("^deposit") >= 0)
    error_all("does not support fix pour/deposit (cutoffs from the radii present at init)");

  // largest radius of each type, over the ranks; and the lightest mass for the time step check
  std::vector<double> local(static_cast<std::size_t>(ntypes_ + 1), 0.0);
  double mmin = std::numeric_limits<double>::max();
  for (int i = 0; i < atom->nlocal; i++) {
    double &r = local[static_cast<std::size_t>(atom->type[i])];
    r = std::max(r, atom->radius[i]);
    if (atom->rmass[i] > 0) mmin = std::min(mmin, atom->rmass[i]);
  }
  MPI_Allreduce(local.data(), maxrad_.data(), ntypes_ + 1, MPI_DOUBLE, MPI_MAX, world);
  double mall = mmin;
  MPI_Allreduce(&mmin, &mall, 1, MPI_DOUBLE, MPI_MIN, world);

  // the history transfer of pair granular (every value negated) where every type pair uses it
  lammps_transfer_ = true;
  turns_ = false;
  // no type pair with rolling or twisting: the loop with their arithmetic compiled out (g++ and
  // clang; clang's in lanes 0.82x its loop that tests them, docs/pair-style.md "Cost")
  off_ = true;
  double knmax = 0;
  for (int i = 1; i <= ntypes_; i++)
    for (int j = i; j <= ntypes_; j++)
      if (setflag[i][j]) {
        lammps_transfer_ = lammps_transfer_ && at(i, j).transport == 2;
        turns_ = turns_ || at(i, j).transport != 2;
        off_ = off_ && !at(i, j).rolling && at(i, j).twisting == 0;
        // hertz's normal stiffness kn a depends on the overlap: only its kt counts here
        knmax = std::max({knmax, at(i, j).normal == 0 ? at(i, j).kn : 0.0, at(i, j).kt});
      }
  // a sane time step: the normal contact period of the lightest pair is pi sqrt(m_eff / kn)
  if (knmax > 0 && mall < std::numeric_limits<double>::max()) {
    const double period = M_PI * std::sqrt(0.5 * mall / knmax);
    if (update->dt > 0.2 * period && comm->me == 0)
      error->warning(FLERR, std::string("pair rollkin/granular: timestep ") + std::to_string(update->dt) +
                                " is above 1/5 of the shortest contact period " + std::to_string(period));
  }
}

double PairRollkinGranular::memory_usage() {
  return static_cast<double>(coeffs_.capacity() * sizeof(GranularCoeffs) + rot_.capacity() * sizeof(rollkin::StepRotation<double, 3>));
}

namespace {
Pair *create_pair(LAMMPS *lmp) { return new PairRollkinGranular(lmp); }
}  // namespace

void register_pair_style(LAMMPS *lmp) { (*lmp->force->pair_map)["rollkin/granular"] = &create_pair; }

}  // namespace rollkin_lammps

// compute rollkin/contacts: the style itself (see compute_rollkin_contacts.h and docs/lammps.md):
// its arguments, init, invocation, registration, and the rule for when LAMMPS's ghost positions
// are current. The evaluation is in compute_rollkin_contacts.cpp, the ghost communication in
// compute_rollkin_contacts_comm.cpp.
//
// Every call into LAMMPS that reports an error passes a std::string (the non-template
// overloads; see compat/fmt/format.h for why).
#include "compute_rollkin_contacts.h"
#include "compute_rollkin_contacts_work.h"
#include "pair_rollkin_granular.h"

#include <rollkin/types.hpp>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <mpi.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

using namespace LAMMPS_NS;

namespace rollkin_lammps {

namespace {

/// Columns of the local array before the optional mode coordinates.
constexpr int kBaseColumns = 17;

bool yes_no(const char *value, const std::string &keyword, Error *error) {
  if (std::strcmp(value, "yes") == 0) return true;
  if (std::strcmp(value, "no") == 0) return false;
  error->all(FLERR, std::string("compute rollkin/contacts: ") + keyword +
                        " takes yes or no, not '" + value + "'");
}

/// The granular pair styles whose neighbour list the compute walks.
bool granular_style(const char *style) {
  if (!style) return false;
  for (const char *s : {"gran/hooke", "gran/hooke/history", "gran/hertz/history", "granular", "rollkin/granular"})
    if (std::strcmp(style, s) == 0) return true;
  return false;
}

}  // namespace

ComputeRollkinContacts::~ComputeRollkinContacts() = default;

ComputeRollkinContacts::ComputeRollkinContacts(LAMMPS *instance, int narg, char **arg)
    : Compute(instance, narg, arg), work_(std::make_unique<Workspace>()) {
  for (int k = 3; k < narg; k += 2) {
    const std::string key = arg[k];
    if (k + 1 >= narg)
      error->all(FLERR, "compute rollkin/contacts: keyword " + key + " needs a value");
    const char *value = arg[k + 1];
    if (key == "diameter") {
      diameter_ = std::strcmp(value, "auto") == 0 ? 0.0 : utils::numeric(FLERR, value, false, lmp);
      if (std::strcmp(value, "auto") != 0 && !(diameter_ > 0))
        error->all(FLERR, std::string("compute rollkin/contacts: diameter must be > 0 or auto"));
    } else if (key == "rate") {
      rate_ = utils::numeric(FLERR, value, false, lmp);
      if (!(std::abs(rate_) > 0) || !std::isfinite(rate_))
        error->all(FLERR, std::string("compute rollkin/contacts: rate must be non-zero"));
    } else if (key == "modes") {
      modes_ = yes_no(value, key, error);
    } else if (key == "affine") {
      affine_ = yes_no(value, key, error);
    } else if (key == "timing") {
      timing_ = yes_no(value, key, error);
    } else {
      error->all(FLERR, "compute rollkin/contacts: unknown keyword " + key +
                            " (diameter, rate, modes, affine, timing)");
    }
  }
  if (!atom->sphere_flag || !atom->radius_flag || !atom->omega_flag)
    error->all(FLERR, std::string("compute rollkin/contacts needs atom_style sphere "
                                  "(radius and omega)"));

  vector_flag = 1;
  size_vector = kVectorSize + (timing_ ? 1 : 0);
  extvector = 0;  // intensive: thermo prints the counts as they are, also with norm yes
  vec_.assign(static_cast<std::size_t>(size_vector), 0.0);
  vector = vec_.data();

  local_flag = 1;
  size_local_cols = kBaseColumns + (modes_ ? rollkin::motion_dim(domain->dimension) : 0);
  size_local_rows = 0;

  comm_forward = 9;  // v and omega of the ghosts, and x when the box changes (forward_x_)
  comm_reverse = 1;  // contacts of the ghosts
}

void ComputeRollkinContacts::init() {
  if (!force->pair || !granular_style(force->pair_style))
    error->all(FLERR, std::string("compute rollkin/contacts needs pair_style gran/hooke, "
                                  "gran/hooke/history, gran/hertz/history, granular or rollkin/granular"));
  if (affine_ && domain->deform_vremap)
    error->all(FLERR, std::string("compute rollkin/contacts: affine yes is for fix deform remap "
                                  "x; with remap v the velocities already include the "
                                  "streaming (use affine no)"));
  evaluated_step_ = -1;
  rows_step_ = -1;
  work_->walk.invalidate();  // a new run may re-sort the atoms: read the list again
}

bool ComputeRollkinContacts::ghost_positions_stale() const {
  // LAMMPS communicates the ghosts' positions after the integrator's first half (or builds them
  // anew on re-neighbouring steps); the pair style's forces use them. A fix that changes the box
  // after that point (fix deform and fix press/berendsen at the end of the step, every nevery
  // steps) leaves the ghosts with the positions of the old box: an image's position is its
  // owner's plus the old box vector, and remap x moved the owned atoms but not their ghosts. So
  // they are stale at the end of such a step, and current otherwise. A box-changing fix that
  // acts between the communication and the end of the step in another way (pre_force to
  // final_integrate; fix nh is listed here as it has final_integrate) counts as stale every step.
  if (!domain->box_change) return false;
  constexpr int kAfterComm = FixConst::PRE_FORCE | FixConst::PRE_REVERSE | FixConst::POST_FORCE |
                             FixConst::FINAL_INTEGRATE;
  for (int f = 0; f < modify->nfix; ++f) {
    const Fix *fix = modify->fix[f];
    if (!fix->box_change) continue;
    const int mask = modify->fmask[f];
    if (mask & kAfterComm) return true;
    if ((mask & FixConst::END_OF_STEP) && (fix->nevery <= 0 || update->ntimestep % fix->nevery == 0))
      return true;
  }
  return false;
}

void ComputeRollkinContacts::ensure_current() {
  if (evaluated_step_ == update->ntimestep) return;
  const double t0 = MPI_Wtime();
  if (domain->dimension == 2)
    evaluate<2>();
  else
    evaluate<3>();
  evaluated_step_ = update->ntimestep;
  seconds_ += MPI_Wtime() - t0;
}

void ComputeRollkinContacts::compute_vector() {
  invoked_vector = update->ntimestep;
  ensure_current();
  fill_vector_timing();
}

void ComputeRollkinContacts::compute_local() {
  invoked_local = update->ntimestep;
  ensure_current();
  if (rows_step_ == evaluated_step_) return;
  const double t0 = MPI_Wtime();
  if (domain->dimension == 2)
    fill_rows<2>();
  else
    fill_rows<3>();
  rows_step_ = evaluated_step_;
  seconds_ += MPI_Wtime() - t0;
}

void ComputeRollkinContacts::fill_vector_timing() {
  if (!timing_) return;
  double t = seconds_;
  MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, world);
  vec_[kVectorSize] = t;
}

double ComputeRollkinContacts::memory_usage() {
  return static_cast<double>(
      (state_.capacity() + rows_.capacity()) * sizeof(double) +
      count_.capacity() * sizeof(int) +
      row_ptr_.capacity() * sizeof(double *) + work_->memory());
}

namespace {
Compute *create_contacts(LAMMPS *lmp, int narg, char **arg) {
  return new ComputeRollkinContacts(lmp, narg, arg);
}
}  // namespace

void register_styles(LAMMPS *lmp) {
  (*lmp->modify->compute_map)["rollkin/contacts"] = &create_contacts;
  register_pair_style(lmp);
}

}  // namespace rollkin_lammps

extern "C" int rollkin_lammps_register(void *lmp) {
  if (!lmp) return 1;
  rollkin_lammps::register_styles(static_cast<LAMMPS *>(lmp));
  return 0;
}

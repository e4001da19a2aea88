// compute rollkin/contacts: see compute_rollkin_contacts.h and docs/lammps.md.
//
// Every call into LAMMPS that reports an error passes a std::string (the non-template
// overloads; see compat/fmt/format.h for why).
#include "compute_rollkin_contacts.h"
#include "pair_rollkin_granular.h"

#include "measure.hpp"  // examples/dem: ContactInput, measure_contact, rolling_stats, fabric

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "update.h"

#include <mpi.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

using namespace LAMMPS_NS;

namespace rollkin_lammps {

namespace {

/// Columns of the local array before the optional mode coordinates.
constexpr int kBaseColumns = 17;

/// Sums and maxima over the ranks of `world` (MPI_Allreduce, in place).
class MpiReduction : public dem::StatsReduction {
 public:
  explicit MpiReduction(MPI_Comm world) : world_(world) {}
  void sum(double *values, int n) const override {
    MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, world_);
  }
  void max(double *values, int n) const override {
    MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX, world_);
  }

 private:
  MPI_Comm world_;
};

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

/// Upper-triangular cell matrix from LAMMPS's Voigt order (xx, yy, zz, yz, xz, xy).
Eigen::Matrix3d voigt_upper(const double *h) {
  Eigen::Matrix3d m;
  m << h[0], h[5], h[4], 0, h[1], h[3], 0, 0, h[2];
  return m;
}

/// Exactly once over the ranks: with newton_pair off a pair (i, ghost j) is also in the list of
/// the rank that owns j, as (j, ghost i). Keep it where the tag parity says (the rule LAMMPS's
/// own per-pair computes follow); a contact with its own periodic image (equal tags) is kept
/// where j lies above i (z, then y, then x).
bool counted_here(tagint itag, tagint jtag, const double *xi, const double *xj) {
  if (itag < jtag) return (itag + jtag) % 2 == 0;
  if (itag > jtag) return (itag + jtag) % 2 == 1;
  if (xj[2] != xi[2]) return xj[2] > xi[2];
  if (xj[1] != xi[1]) return xj[1] > xi[1];
  return xj[0] > xi[0];
}

template <int Dim>
dem::Vec<Dim> head(const double *a) {
  return Eigen::Map<const Eigen::Vector3d>(a).head<Dim>();
}

template <int Dim>
dem::Rot<Dim> rotation(const double *w) {
  if constexpr (Dim == 2)
    return dem::Rot<2>::Constant(w[2]);
  else
    return Eigen::Map<const Eigen::Vector3d>(w);
}

template <int Dim>
Eigen::Vector3d to3(const dem::Vec<Dim> &v) {
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  o.head<Dim>() = v;
  return o;
}

}  // namespace

/// The measures of the last evaluation (kept to reuse their storage).
struct ComputeRollkinContacts::Workspace {
  std::vector<dem::ContactMeasures<2>> m2;
  std::vector<dem::ContactMeasures<3>> m3;
  std::vector<std::int64_t> id_p, id_q;
  std::vector<int> owned;
  template <int Dim>
  std::vector<dem::ContactMeasures<Dim>> &measures() {
    if constexpr (Dim == 2)
      return m2;
    else
      return m3;
  }
};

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
  const int nmodes = domain->dimension == 3 ? dem::mode_count<3> : dem::mode_count<2>;
  size_local_cols = kBaseColumns + (modes_ ? nmodes : 0);
  size_local_rows = 0;

  comm_forward = 9;  // x, v and omega of the ghosts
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

template <int Dim>
void ComputeRollkinContacts::fill_rows() {
  const std::vector<dem::ContactMeasures<Dim>> &measures = work_->measures<Dim>();
  const std::size_t m = measures.size(), ncols = static_cast<std::size_t>(size_local_cols);
  rows_.resize(m * ncols);
  row_ptr_.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    double *row = &rows_[k * ncols];
    row_ptr_[k] = row;
    const dem::ContactMeasures<Dim> &c = measures[k];
    row[0] = static_cast<double>(work_->id_p[k]);
    row[1] = static_cast<double>(work_->id_q[k]);
    const Eigen::Vector3d l = to3<Dim>(c.x_q - c.x_p), dt = to3<Dim>(c.def_t),
                          t1 = to3<Dim>(c.type1_x_n), t3 = to3<Dim>(c.type3);
    for (int a = 0; a < 3; ++a) {
      row[2 + a] = l(a);
      row[7 + a] = dt(a);
      row[10 + a] = t1(a);
      row[14 + a] = t3(a);
    }
    row[5] = c.overlap;
    row[6] = c.def_n;
    row[13] = Dim == 3 ? c.twist : 0.0;
    if (modes_)
      for (int y = 0; y < dem::mode_count<Dim>; ++y) row[kBaseColumns + y] = c.modes(y);
  }
  size_local_rows = static_cast<int>(m);
  array_local = m ? row_ptr_.data() : nullptr;
}

void ComputeRollkinContacts::fill_vector_timing() {
  if (!timing_) return;
  double t = seconds_;
  MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, world);
  vec_[kVectorSize] = t;
}

template <int Dim>
void ComputeRollkinContacts::evaluate() {
  NeighList *list = force->pair ? force->pair->list : nullptr;
  if (!list || !list->ilist)
    error->all(FLERR, std::string("compute rollkin/contacts: the pair style has no neighbour "
                                  "list yet (invoke the compute during or after a run)"));
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const auto nall3 = 3 * static_cast<std::size_t>(nall);
  double **v = atom->v;
  double **omega = atom->omega;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;

  // Positions, velocities and spins of the ghosts, current at this point of the step. At the
  // end of a step the ghosts still hold what the force computation used: half-step velocities,
  // and positions from before fix deform's remap of the box. So the compute communicates its
  // own copy, with the image shift and, under fix deform remap v, the image velocity, as
  // LAMMPS's ghost communication does. atom->x, v and omega are not touched.
  if (vel_.size() < nall3) {
    pos_.resize(nall3);
    vel_.resize(nall3);
    spin_.resize(nall3);
    count_.resize(static_cast<std::size_t>(nall));
  }
  for (int i = 0; i < nlocal; ++i)
    for (int a = 0; a < 3; ++a) {
      const std::size_t s = 3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(a);
      pos_[s] = atom->x[i][a];
      vel_[s] = v[i][a];
      spin_[s] = omega[i][a];
    }
  comm->forward_comm_compute(this);
  const double *x0 = pos_.data();
  auto xat = [x0](int k) { return x0 + 3 * static_cast<std::size_t>(k); };

  // Affine velocity gradient L = dH/dt H^-1 (affine yes: every centre moves at v + L x).
  Eigen::Matrix<double, Dim, Dim> L = Eigen::Matrix<double, Dim, Dim>::Zero();
  if (affine_) {
    const Eigen::Matrix3d H = voigt_upper(domain->h), Hdot = voigt_upper(domain->h_rate);
    L = (Hdot * H.inverse()).topLeftCorner<Dim, Dim>();
  }

  dem::MeasureOptions opt;
  opt.type2 = false;  // not reported here
  opt.modes = modes_;
  std::vector<dem::ContactMeasures<Dim>> &measures = work_->measures<Dim>();
  std::vector<std::int64_t> &id_p = work_->id_p, &id_q = work_->id_q;
  measures.clear();
  id_p.clear();
  id_q.clear();
  std::fill(count_.begin(), count_.begin() + nall, 0.0);
  const int newton_pair = force->newton_pair;
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      const double *xi = xat(i), *xj = xat(j);
      const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
      const double radsum = radius[i] + radius[j];
      if (dx * dx + dy * dy + dz * dz >= radsum * radsum) continue;  // not touching (as LAMMPS)
      if (!newton_pair && j >= nlocal && !counted_here(tag[i], tag[j], xi, xj)) continue;
      // p = j, q = i (LAMMPS's normal points from j to i).
      const auto si = 3 * static_cast<std::size_t>(i), sj = 3 * static_cast<std::size_t>(j);
      dem::ContactInput<Dim> in;
      in.x_p = head<Dim>(xj);
      in.x_q = head<Dim>(xi);
      in.r_p = radius[j];
      in.r_q = radius[i];
      in.du_p = head<Dim>(&vel_[sj]) + L * in.x_p;
      in.du_q = head<Dim>(&vel_[si]) + L * in.x_q;
      in.dtheta_p = rotation<Dim>(&spin_[sj]);
      in.dtheta_q = rotation<Dim>(&spin_[si]);
      measures.push_back(dem::measure_contact(in, opt));  // the one per-contact call
      id_p.push_back(tag[j]);
      id_q.push_back(tag[i]);
      count_[static_cast<std::size_t>(i)] += 1;
      count_[static_cast<std::size_t>(j)] += 1;
    }
  }

  // (The local array is filled from `measures` when it is asked for: fill_rows.)
  // Contacts per atom: the ghosts' counts go to their owners.
  const std::size_t m = measures.size();
  comm->reverse_comm_compute(this);
  std::vector<int> &owned = work_->owned;
  owned.clear();
  double dsum = 0;
  for (int i = 0; i < nlocal; ++i)
    if (mask[i] & groupbit) {
      owned.push_back(static_cast<int>(count_[static_cast<std::size_t>(i)]));
      dsum += 2.0 * radius[i];
    }

  const MpiReduction red(world);
  const dem::Fabric f =
      dem::fabric_from_counts(static_cast<long>(m), owned.data(), owned.size(), red);
  red.sum(&dsum, 1);
  const double dbar = diameter_ > 0 ? diameter_
                      : f.particles > 0 ? dsum / static_cast<double>(f.particles)
                                        : 1.0;
  const dem::RollingStats r = dem::rolling_stats<Dim>(measures, dbar, rate_, red);
  vec_[0] = static_cast<double>(f.contacts);
  vec_[1] = static_cast<double>(f.particles);
  vec_[2] = static_cast<double>(f.effective_particles);
  vec_[3] = f.coordination;
  vec_[4] = f.effective_coordination;
  vec_[5] = r.type3.mean_mag;
  vec_[6] = r.type3.std_mag;
  vec_[7] = r.type1.mean_mag;
  vec_[8] = r.type1.std_mag;
  vec_[9] = r.twist.mean_mag;
  vec_[10] = r.twist.std_mag;
  vec_[11] = r.type3.abs_mean;
  vec_[12] = static_cast<double>(r.not_ok);
}

double ComputeRollkinContacts::memory_usage() {
  return static_cast<double>((pos_.capacity() + vel_.capacity() + spin_.capacity() + count_.capacity() +
                              rows_.capacity()) *
                                 sizeof(double) +
                             row_ptr_.capacity() * sizeof(double *));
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

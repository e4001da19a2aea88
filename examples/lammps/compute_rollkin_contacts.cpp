// compute rollkin/contacts: see compute_rollkin_contacts.h and docs/lammps.md.
//
// Every call into LAMMPS that reports an error passes a std::string (the non-template
// overloads; see compat/fmt/format.h for why).
#include "compute_rollkin_contacts.h"
#include "pair_rollkin_granular.h"

#include "measure.hpp"      // examples/dem: ContactInput, measure_contact, fabric_from_totals
#include "moment_sums.hpp"  // examples/dem: the statistics' one-pass sums

#include <rollkin/batch.hpp>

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

/// The contact list of the last evaluation (p, q: local atom indices) and the batched
/// kernels' statuses; kept so that their storage is reused.
struct ComputeRollkinContacts::Workspace {
  std::size_t m = 0;                    // contacts
  std::vector<int> p, q;                // capacity >= m
  std::vector<double> values;           // the statistics' measures, W per contact (evaluate)
  std::vector<double> modes;            // with modes yes: their values in evaluate (unused)
  std::vector<rollkin::Status> status;  // the batched kernels' statuses
};

namespace {
/// Grows v to at least n elements (by a quarter more, so that a slowly growing contact count
/// does not reallocate every evaluation); never shrinks.
template <class T>
void grow(std::vector<T> &v, std::size_t n) {
  if (v.size() < n) v.resize(n + n / 4);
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
  const int nmodes = domain->dimension == 3 ? dem::mode_count<3> : dem::mode_count<2>;
  size_local_cols = kBaseColumns + (modes_ ? nmodes : 0);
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

const double *ComputeRollkinContacts::positions() const {
  if (forward_x_) return pos_.data();
  return atom->nlocal + atom->nghost > 0 ? atom->x[0] : nullptr;
}

namespace {
/// The batch of the contact list: particle arrays as the evaluation used them (x: `x0`, the
/// velocities with their affine part and the spins: the compute's copies), AoS, 3 per atom.
template <int Dim>
rollkin::SphereBatch<double, Dim, int> contact_batch(const double *x0, const double *vel,
                                                     const double *spin, const double *radius,
                                                     const std::vector<int> &p,
                                                     const std::vector<int> &q, std::size_t m) {
  rollkin::SphereBatch<double, Dim, int> in;
  in.x = rollkin::aos<Dim>(x0, 3);
  in.v = rollkin::aos<Dim>(vel, 3);
  in.omega = rollkin::aos<rollkin::rot_dim(Dim)>(spin + (Dim == 2 ? 2 : 0), 3);  // 2D: omega_z
  in.radius = rollkin::aos<1>(radius, 1);
  in.p = rollkin::aos<1>(p.data(), 1);
  in.q = rollkin::aos<1>(q.data(), 1);
  in.count = static_cast<std::ptrdiff_t>(m);
  return in;
}
/// Contact (p, q) again through measure_contact, the per-contact path with its statuses (and
/// NaN for what it could not compute), on the arrays of contact_batch.
template <int Dim>
dem::ContactMeasures<Dim> measure_again(const double *x0, const double *vel, const double *spin,
                                        const double *radius, int p, int q, bool modes) {
  const auto sp = 3 * static_cast<std::size_t>(p), sq = 3 * static_cast<std::size_t>(q);
  dem::ContactInput<Dim> in;
  in.x_p = head<Dim>(x0 + sp);
  in.x_q = head<Dim>(x0 + sq);
  in.r_p = radius[p];
  in.r_q = radius[q];
  in.du_p = head<Dim>(vel + sp);
  in.du_q = head<Dim>(vel + sq);
  in.dtheta_p = rotation<Dim>(spin + sp);
  in.dtheta_q = rotation<Dim>(spin + sq);
  dem::MeasureOptions opt;
  opt.type2 = false;  // not reported here
  opt.modes = modes;
  return dem::measure_contact(in, opt);
}
}  // namespace

template <int Dim>
void ComputeRollkinContacts::fill_rows() {
  const std::size_t m = work_->m, ncols = static_cast<std::size_t>(size_local_cols);
  grow(rows_, m * ncols);
  grow(row_ptr_, m);
  const double *x0 = positions(), *radius = atom->radius;
  const tagint *tag = atom->tag;
  for (std::size_t k = 0; k < m; ++k) {
    double *row = &rows_[k * ncols];
    row_ptr_[k] = row;
    const int p = work_->p[k], q = work_->q[k];
    const dem::Vec<Dim> l = head<Dim>(x0 + 3 * static_cast<std::size_t>(q)) -
                            head<Dim>(x0 + 3 * static_cast<std::size_t>(p));
    row[0] = static_cast<double>(tag[p]);
    row[1] = static_cast<double>(tag[q]);
    for (int a = 0; a < 3; ++a) row[2 + a] = a < Dim ? l(a) : 0.0;
    row[5] = dem::overlap(radius[p], radius[q], l.norm());
    if constexpr (Dim == 2) row[9] = row[12] = row[13] = row[16] = 0.0;  // no z, no twist
  }
  // Every measure of the rows in one batched pass, written into them.
  const auto stride = static_cast<std::ptrdiff_t>(ncols);
  double *r0 = rows_.data();
  rollkin::batch::Outputs<double, Dim> out;
  out.normal_deformation = {r0 + 6, stride, 1};
  out.tangential_deformation = {r0 + 7, stride, 1};
  out.rolling_type1_cross_n = {r0 + 10, stride, 1};
  if constexpr (Dim == 3) out.twist = {r0 + 13, stride, 1};
  out.rolling_type3 = {r0 + 14, stride, 1};
  if (modes_) out.modes = {r0 + kBaseColumns, stride, 1};
  std::vector<rollkin::Status> &status = work_->status;
  rollkin::batch::measures(
      contact_batch<Dim>(x0, vel_.data(), spin_.data(), radius, work_->p, work_->q, m), out,
      status.data());
  for (std::size_t k = 0; k < m; ++k) {
    if (status[k] == rollkin::Status::ok) continue;
    const dem::ContactMeasures<Dim> c = measure_again<Dim>(
        x0, vel_.data(), spin_.data(), radius, work_->p[k], work_->q[k], modes_);
    double *row = &rows_[k * ncols];
    const Eigen::Vector3d dt = to3<Dim>(c.def_t), t1 = to3<Dim>(c.type1_x_n),
                          t3 = to3<Dim>(c.type3);
    for (int a = 0; a < 3; ++a) {
      row[7 + a] = dt(a);
      row[10 + a] = t1(a);
      row[14 + a] = t3(a);
    }
    row[6] = c.def_n;
    row[13] = Dim == 3 ? c.twist : 0.0;
    if (modes_)
      for (int y = 0; y < dem::mode_count<Dim>; ++y) row[kBaseColumns + y] = c.modes(y);
  }
  size_local_rows = static_cast<int>(m);
  array_local = m ? row_ptr_.data() : nullptr;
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
  const auto nlocal3 = 3 * static_cast<std::size_t>(nlocal);
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;

  // Velocities and spins of the ghosts, current at this point of the step. At the end of a step
  // the ghosts still hold what the force computation used: half-step velocities and, if a fix
  // changed the box at the end of the step (fix deform's remap x, a barostat), positions from
  // before that change. So the compute communicates its own copy of v and omega, and of x when
  // the box changes, with the image shift and, under fix deform remap v, the image velocity, as
  // LAMMPS's ghost communication does; otherwise the ghosts' x are current and used as they
  // are. atom->x, v and omega are not touched.
  forward_x_ = domain->box_change != 0;
  grow(vel_, nall3);
  grow(spin_, nall3);
  grow(count_, static_cast<std::size_t>(nall));
  if (forward_x_) grow(pos_, nall3);
  if (nlocal > 0) {  // LAMMPS's per-atom arrays are contiguous (x[i] = x[0] + 3 i)
    std::memcpy(vel_.data(), atom->v[0], nlocal3 * sizeof(double));
    std::memcpy(spin_.data(), atom->omega[0], nlocal3 * sizeof(double));
    if (forward_x_) std::memcpy(pos_.data(), atom->x[0], nlocal3 * sizeof(double));
  }
  comm->forward_comm_compute(this);
  const double *x0 = forward_x_ ? pos_.data() : (nall > 0 ? atom->x[0] : nullptr);
  auto xat = [x0](int k) { return x0 + 3 * static_cast<std::size_t>(k); };

  // Affine velocity gradient L = dH/dt H^-1 (affine yes: every centre moves at v + L x), added
  // to the copy of the velocities once per atom.
  if (affine_) {
    const Eigen::Matrix3d H = voigt_upper(domain->h), Hdot = voigt_upper(domain->h_rate);
    const Eigen::Matrix<double, Dim, Dim> L = (Hdot * H.inverse()).topLeftCorner<Dim, Dim>();
    for (int k = 0; k < nall; ++k) {
      double *vk = &vel_[3 * static_cast<std::size_t>(k)];
      const dem::Vec<Dim> u = head<Dim>(vk) + L * head<Dim>(xat(k));
      for (int a = 0; a < Dim; ++a) vk[a] = u(a);
    }
  }

  // The touching pairs: the contact list (p = j, q = i: LAMMPS's normal points from j to i)
  // and the contacts per atom. With newton_pair off a pair (i, ghost j) is also listed by the
  // rank that owns j, which counts it for j: this rank counts it for i only, and no reverse
  // communication is needed.
  std::vector<int> &cp = work_->p, &cq = work_->q;
  std::fill(count_.begin(), count_.begin() + nall, 0.0);
  const int newton_pair = force->newton_pair;
  std::size_t m = 0;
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
      count_[static_cast<std::size_t>(i)] += 1;
      if (newton_pair || j < nlocal) count_[static_cast<std::size_t>(j)] += 1;
      if (!newton_pair && j >= nlocal && !counted_here(tag[i], tag[j], xi, xj)) continue;
      if (m == cp.size()) {  // more contacts than ever before
        grow(cp, m + 1);
        cq.resize(cp.size());
      }
      cp[m] = j;
      cq[m] = i;
      ++m;
    }
  }
  work_->m = m;

  // The measures of the statistics in one batched pass: per contact Type 3, Type 1 x n and
  // (3D) the twist, W values.
  constexpr int W = 2 * Dim + (Dim == 3 ? 1 : 0);
  constexpr std::ptrdiff_t uW = W;
  std::vector<double> &v = work_->values;
  std::vector<rollkin::Status> &status = work_->status;
  grow(v, m * static_cast<std::size_t>(W));
  grow(status, m);
  rollkin::batch::Outputs<double, Dim> out;
  out.rolling_type3 = {v.data(), uW, 1};
  out.rolling_type1_cross_n = {v.data() + Dim, uW, 1};
  if constexpr (Dim == 3) out.twist = {v.data() + 2 * Dim, uW, 1};
  if (modes_) {  // their statuses count in not_ok (the values are the local array's)
    grow(work_->modes, m * static_cast<std::size_t>(dem::mode_count<Dim>));
    out.modes = {work_->modes.data(), dem::mode_count<Dim>, 1};
  }
  rollkin::batch::measures(
      contact_batch<Dim>(x0, vel_.data(), spin_.data(), radius, cp, cq, m), out, status.data());

  // Contacts per atom: the ghosts' counts go to their owners (newton on only; see above).
  if (newton_pair) comm->reverse_comm_compute(this);

  // The statistics' partial sums on this rank, reduced over the ranks in one call.
  constexpr std::size_t S1 = dem::moment_size<Dim>, S3 = dem::moment_size<1>;
  enum { kContacts, kParticles, kEffective, kDiameters, kNotOk, kType3, kType1 = kType3 + S1,
         kTwist = kType1 + S1, kSums = kTwist + S3 };
  double t3[S1] = {}, t1[S1] = {}, tw[S3] = {};  // kept apart from sums: in registers
  double not_ok = 0;
  for (std::size_t k = 0; k < m; ++k) {
    if (status[k] != rollkin::Status::ok) {  // the per-contact path says what was computed
      const dem::ContactMeasures<Dim> c =
          measure_again<Dim>(x0, vel_.data(), spin_.data(), radius, cp[k], cq[k], modes_);
      not_ok += !c.ok();
      if (!c.geometry_ok) continue;
      if constexpr (Dim == 3) dem::moment_add<1>(tw, &c.twist);
      dem::moment_add<Dim>(t1, c.type1_x_n.data());
      if (c.type3_ok) dem::moment_add<Dim>(t3, c.type3.data());
      continue;
    }
    const double *y = &v[k * static_cast<std::size_t>(W)];
    dem::moment_add<Dim>(t3, y);
    dem::moment_add<Dim>(t1, y + Dim);
    if constexpr (Dim == 3) dem::moment_add<1>(tw, y + 2 * Dim);
  }
  double sums[kSums] = {};
  sums[kContacts] = static_cast<double>(m);
  sums[kNotOk] = not_ok;
  std::copy(t3, t3 + S1, sums + kType3);
  std::copy(t1, t1 + S1, sums + kType1);
  std::copy(tw, tw + S3, sums + kTwist);
  for (int i = 0; i < nlocal; ++i)
    if (mask[i] & groupbit) {
      sums[kParticles] += 1;
      sums[kEffective] += count_[static_cast<std::size_t>(i)] >= 2;
      sums[kDiameters] += 2.0 * radius[i];
    }
  MPI_Allreduce(MPI_IN_PLACE, sums, kSums, MPI_DOUBLE, MPI_SUM, world);

  const dem::Fabric f = dem::fabric_from_totals(sums);
  const double dbar = diameter_ > 0 ? diameter_
                      : f.particles > 0 ? sums[kDiameters] / static_cast<double>(f.particles)
                                        : 1.0;
  // measure.hpp's normalisations: lengths by D-bar |rate|, rotations by |rate|
  const dem::VectorStats s3 = dem::moment_stats<Dim>(sums + kType3, dbar * std::abs(rate_)),
                         s1 = dem::moment_stats<Dim>(sums + kType1, std::abs(rate_)),
                         sw = dem::moment_stats<1>(sums + kTwist, std::abs(rate_));
  vec_[0] = static_cast<double>(f.contacts);
  vec_[1] = static_cast<double>(f.particles);
  vec_[2] = static_cast<double>(f.effective_particles);
  vec_[3] = f.coordination;
  vec_[4] = f.effective_coordination;
  vec_[5] = s3.mean_mag;
  vec_[6] = s3.std_mag;
  vec_[7] = s1.mean_mag;
  vec_[8] = s1.std_mag;
  vec_[9] = sw.mean_mag;
  vec_[10] = sw.std_mag;
  vec_[11] = s3.abs_mean;
  vec_[12] = sums[kNotOk];
}

double ComputeRollkinContacts::memory_usage() {
  return static_cast<double>(
      (pos_.capacity() + vel_.capacity() + spin_.capacity() + count_.capacity() +
       rows_.capacity()) * sizeof(double) +
      row_ptr_.capacity() * sizeof(double *) +
      (work_->values.capacity() + work_->modes.capacity()) * sizeof(double) +
      (work_->p.capacity() + work_->q.capacity()) * sizeof(int) +
      work_->status.capacity() * sizeof(rollkin::Status));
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

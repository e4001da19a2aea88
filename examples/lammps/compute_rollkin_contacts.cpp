// compute rollkin/contacts: its evaluation (see compute_rollkin_contacts.h and docs/lammps.md):
// the contact list, the batched measures, the statistics and the local array. The style's
// arguments and registration are in compute_rollkin_contacts_style.cpp.
//
// Every call into LAMMPS that reports an error passes a std::string (the non-template
// overloads; see compat/fmt/format.h for why).
#include "compute_rollkin_contacts.h"
#include "compute_rollkin_contacts_work.h"

#include "measure.hpp"      // examples/dem: ContactInput, measure_contact, fabric_from_totals
#include "moment_sums.hpp"  // examples/dem: the statistics' one-pass sums

#include <rollkin/batch.hpp>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <mpi.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>

using namespace LAMMPS_NS;

namespace rollkin_lammps {

namespace {

/// Columns of the local array before the optional mode coordinates.
constexpr int kBaseColumns = 17;

/// Upper-triangular cell matrix from LAMMPS's Voigt order (xx, yy, zz, yz, xz, xy).
Eigen::Matrix3d voigt_upper(const double *h) {
  Eigen::Matrix3d m;
  m << h[0], h[5], h[4], 0, h[1], h[3], 0, 0, h[2];
  return m;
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

namespace {
/// The batch of the contact list: the particles' state as the evaluation used it (the
/// compute's rows of x, v with its affine part, omega: kStateStride per atom).
template <int Dim>
rollkin::SphereBatch<double, Dim, int> contact_batch(const double *state, const double *radius,
                                                     const int *p, const int *q, std::size_t m) {
  constexpr std::ptrdiff_t st = ComputeRollkinContacts::kStateStride;
  rollkin::SphereBatch<double, Dim, int> in;
  in.x = rollkin::aos<Dim>(state, st);
  in.v = rollkin::aos<Dim>(state + 3, st);
  in.omega = rollkin::aos<rollkin::rot_dim(Dim)>(state + (Dim == 2 ? 8 : 6), st);  // 2D: omega_z
  in.radius = rollkin::aos<1>(radius, 1);
  in.p = rollkin::aos<1>(p, 1);
  in.q = rollkin::aos<1>(q, 1);
  in.count = static_cast<std::ptrdiff_t>(m);
  return in;
}
/// Contact (p, q) again through measure_contact, the per-contact path with its statuses (and
/// NaN for what it could not compute), on the state rows of contact_batch.
template <int Dim>
dem::ContactMeasures<Dim> measure_again(const double *state, const double *radius, int p, int q,
                                        bool modes) {
  const double *sp = state + ComputeRollkinContacts::kStateStride * static_cast<std::size_t>(p);
  const double *sq = state + ComputeRollkinContacts::kStateStride * static_cast<std::size_t>(q);
  dem::ContactInput<Dim> in;
  in.x_p = head<Dim>(sp);
  in.x_q = head<Dim>(sq);
  in.r_p = radius[p];
  in.r_q = radius[q];
  in.du_p = head<Dim>(sp + 3);
  in.du_q = head<Dim>(sq + 3);
  in.dtheta_p = rotation<Dim>(sp + 6);
  in.dtheta_q = rotation<Dim>(sq + 6);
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
  const double *x0 = state_.data(), *radius = atom->radius;
  const tagint *tag = atom->tag;
  for (std::size_t k = 0; k < m; ++k) {
    double *row = &rows_[k * ncols];
    row_ptr_[k] = row;
    const int p = work_->p[k], q = work_->q[k];
    const dem::Vec<Dim> l = head<Dim>(x0 + kStateStride * static_cast<std::size_t>(q)) -
                            head<Dim>(x0 + kStateStride * static_cast<std::size_t>(p));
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
  rollkin::batch::measures(contact_batch<Dim>(x0, radius, work_->p.data(), work_->q.data(), m), out,
      status.data());
  for (std::size_t k = 0; k < m; ++k) {
    if (status[k] == rollkin::Status::ok) continue;
    const dem::ContactMeasures<Dim> c =
        measure_again<Dim>(x0, radius, work_->p[k], work_->q[k], modes_);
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
  const double *radius = atom->radius;
  const int *mask = atom->mask;

  // The state of every owned and ghost atom, current at this point of the step, in rows of
  // kStateStride (x, v, omega: what a contact's gather reads, together). At the end of a step
  // the ghosts still hold what the force computation used: half-step velocities and, if a fix
  // changed the box since (ghost_positions_stale), positions of the old box. So the compute
  // communicates its own copy of v and omega, and of x when they are stale, with the image
  // shift and, under fix deform remap v, the image velocity, as LAMMPS's ghost communication
  // does; otherwise the ghosts' x are current and copied as they are. atom->x, v and omega are
  // not touched.
  forward_x_ = ghost_positions_stale();
  grow(state_, kStateStride * static_cast<std::size_t>(nall));
  grow(count_, static_cast<std::size_t>(nall));
  double *state = state_.data();
  if (nall > 0) {  // LAMMPS's per-atom arrays are contiguous (x[i] = x[0] + 3 i)
    const double *x = atom->x[0], *vel = atom->v[0], *spin = atom->omega[0];
    for (std::size_t i = 0; i < static_cast<std::size_t>(nlocal); ++i) {
      double *r = state + kStateStride * i;
      for (std::size_t a = 0; a < 3; ++a) {
        r[a] = x[3 * i + a];
        r[3 + a] = vel[3 * i + a];
        r[6 + a] = spin[3 * i + a];
      }
    }
    if (!forward_x_)
      for (auto i = static_cast<std::size_t>(nlocal); i < static_cast<std::size_t>(nall); ++i)
        for (std::size_t a = 0; a < 3; ++a) state[kStateStride * i + a] = x[3 * i + a];
  }
  comm->forward_comm_compute(this);

  // Affine velocity gradient L = dH/dt H^-1 (affine yes: every centre moves at v + L x), added
  // to the copy of the velocities once per atom.
  if (affine_) {
    const Eigen::Matrix3d H = voigt_upper(domain->h), Hdot = voigt_upper(domain->h_rate);
    const Eigen::Matrix<double, Dim, Dim> L = (Hdot * H.inverse()).topLeftCorner<Dim, Dim>();
    for (int k = 0; k < nall; ++k) {
      double *r = state + kStateStride * static_cast<std::size_t>(k);
      const dem::Vec<Dim> u = head<Dim>(r + 3) + L * head<Dim>(r);
      for (int a = 0; a < Dim; ++a) r[3 + a] = u(a);
    }
  }

  // The touching pairs (compute_rollkin_contacts_walk.h): the candidates are read out of the
  // neighbour list once per build (every evaluation with a dynamic group, whose masks change
  // between builds), then tested at every evaluation; the contacts per atom alongside.
  Workspace &w = *work_;
  if (group->dynamic[igroup] || !w.walk.current(list, neighbor->ncalls))
    w.walk.read(list, neighbor->ncalls, mask, groupbit, atom->tag, nlocal, force->newton_pair != 0);
  grow(w.p, w.walk.size());
  grow(w.q, w.walk.size());
  std::fill(count_.begin(), count_.begin() + nall, 0);
  const std::size_t m =
      w.walk.touching<kStateStride>(state, radius, count_.data(), w.p.data(), w.q.data());
  w.m = m;

  // Contacts per atom: the ghosts' counts go to their owners (newton on only; see above).
  if (force->newton_pair) comm->reverse_comm_compute(this);

  // The statistics' partial sums on this rank, reduced over the ranks in one call (below).
  constexpr std::size_t S1 = dem::moment_size<Dim>, S3 = dem::moment_size<1>;
  enum { kContacts, kParticles, kEffective, kDiameters, kNotOk, kType3, kType1 = kType3 + S1,
         kTwist = kType1 + S1, kSums = kTwist + S3 };
  double sums[kSums] = {};
  double *t3 = sums + kType3, *t1 = sums + kType1, *tw = sums + kTwist;
  double not_ok = 0;

  // The measures of the statistics, kChunk contacts at a time: one batched pass per chunk, SoA
  // (one row of n values per component: Type 3, Type 1 x n and (3D) the twist, W rows), then
  // their sums, while the chunk's rows are still in the cache (one pass over all m contacts
  // wrote W m doubles, 1 MB at 18,000 contacts, and read them back from memory). A contact with
  // a status other than ok is taken out of the batched values (set to 0, which adds nothing,
  // and out of the counts) and put in again with what measure_contact computed.
  constexpr int W = 2 * Dim + (Dim == 3 ? 1 : 0);
  constexpr std::size_t kChunk = 1024;
  grow(w.values, kChunk * static_cast<std::size_t>(W));
  grow(w.status, m);
  if (modes_) grow(w.modes, kChunk * static_cast<std::size_t>(dem::mode_count<Dim>));
  double *v = w.values.data();
  for (std::size_t k0 = 0; k0 < m; k0 += kChunk) {
    const std::size_t n = std::min(kChunk, m - k0);
    const auto sn = static_cast<std::ptrdiff_t>(n);
    rollkin::Status *status = w.status.data() + k0;
    rollkin::batch::Outputs<double, Dim> out;
    out.rolling_type3 = {v, 1, sn};
    out.rolling_type1_cross_n = {v + Dim * n, 1, sn};
    if constexpr (Dim == 3) out.twist = {v + 2 * Dim * n, 1, sn};
    // their statuses count in not_ok (the values are the local array's)
    if (modes_) out.modes = {w.modes.data(), dem::mode_count<Dim>, 1};
    rollkin::batch::measures(
        contact_batch<Dim>(state, radius, w.p.data() + k0, w.q.data() + k0, n), out, status);
    int failed = 0;  // one vectorised pass; the loop below only if some contact failed
    for (std::size_t k = 0; k < n; ++k)
      failed |= static_cast<int>(status[k]) ^ static_cast<int>(rollkin::Status::ok);
    for (std::size_t k = 0; failed && k < n; ++k) {
      if (status[k] == rollkin::Status::ok) continue;
      for (int r = 0; r < W; ++r) v[static_cast<std::size_t>(r) * n + k] = 0.0;
      t3[0] -= 1, t1[0] -= 1, tw[0] -= Dim == 3;
      const dem::ContactMeasures<Dim> c =
          measure_again<Dim>(state, radius, w.p[k0 + k], w.q[k0 + k], modes_);
      not_ok += !c.ok();
      if (!c.geometry_ok) continue;
      if constexpr (Dim == 3) dem::moment_add<1>(tw, &c.twist);
      dem::moment_add<Dim>(t1, c.type1_x_n.data());
      if (c.type3_ok) dem::moment_add<Dim>(t3, c.type3.data());
    }
    dem::moment_add_rows<Dim>(t3, v, sn, sn);
    dem::moment_add_rows<Dim>(t1, v + Dim * n, sn, sn);
    if constexpr (Dim == 3) dem::moment_add_rows<1>(tw, v + 2 * Dim * n, sn, sn);
  }
  sums[kContacts] = static_cast<double>(m);
  sums[kNotOk] = not_ok;
  // the per-atom sums in registers (sums[] is in memory, as MPI's buffer: adding to it in the
  // loop would chain every atom's additions through a store and a load), in the same order
  double particles = 0, effective = 0, diameters = 0;
  for (int i = 0; i < nlocal; ++i)
    if (mask[i] & groupbit) {
      particles += 1;
      effective += count_[static_cast<std::size_t>(i)] >= 2;
      diameters += 2.0 * radius[i];
    }
  sums[kParticles] = particles;
  sums[kEffective] = effective;
  sums[kDiameters] = diameters;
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

template void ComputeRollkinContacts::evaluate<2>();
template void ComputeRollkinContacts::evaluate<3>();
template void ComputeRollkinContacts::fill_rows<2>();
template void ComputeRollkinContacts::fill_rows<3>();

}  // namespace rollkin_lammps

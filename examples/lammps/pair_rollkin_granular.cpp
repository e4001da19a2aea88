// pair_style rollkin/granular (pair_rollkin_granular.h; docs/pair-style.md): the history, the
// force loop and single(); the coefficients are in pair_rollkin_granular_coeffs.cpp, the set-up
// of a run (init_style) and the registration in pair_rollkin_granular_setup.cpp.
#include "pair_rollkin_granular.h"

#include "pair_rollkin_granular_fix.h"
#include "pair_rollkin_granular_law.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>

using namespace LAMMPS_NS;

namespace rollkin_lammps {
namespace {

using pair_fix::kDummyId;
using pair_fix::kFixId;
using pair_fix::view;
using V3 = Eigen::Vector3d;
using pair_law::Map3;
using pair_law::law_of;
using pair_law::base_law;
using pair_law::derived_finite;
using pair_law::law_step;
using pair_law::read_history;

}  // namespace

struct PairRollkinGranular::Law {
  rollkin::SpringLaw<double> law;  // base_law(c); per_contact: its per-contact coefficients set by law_of
  GranularCoeffs c;
  bool per_contact = true;  // c.per_contact(); else law is law_of's already, every contact's
  bool finite = true;       // !per_contact: derived_finite(law)
};

struct PairRollkinGranular::Atoms {
  double **x, **v, **omega;
  const double *radius, *rmass;
  const int *mask, *type;
  int freeze_bit;
  tagint *tag;
  explicit Atoms(const Atom *atom, int freeze)
      : x(atom->x), v(atom->v), omega(atom->omega), radius(atom->radius), rmass(atom->rmass), mask(atom->mask),
        type(atom->type), freeze_bit(freeze), tag(atom->tag) {}
  double meff(int i, int j) const;
  rollkin::PairMotion<double, 3> step(int i, int j, double dt) const;
};

PairRollkinGranular::PairRollkinGranular(LAMMPS *instance) : Pair(instance) {
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
  writedata = 1;
  single_extra = 12;
  svector = new double[12];
  // fix NEIGH_HISTORY records every neighbour (the list is a plain half list, not pair
  // granular's size list, whose request flags Debian's headers do not declare)
  beyond_contact = 1;
  nondefault_history_transfer = 1;
  // placeholder, replaced by fix NEIGH_HISTORY in init_style (keeps the fix order of the input);
  // before the box exists (pair_style, then read_data with its PairIJ Coeffs) fixes cannot be made
  if (domain->box_exist) add_placeholder();
}

PairRollkinGranular::~PairRollkinGranular() {
  delete[] svector;
  if (modify->find_fix(kFixId) >= 0) modify->delete_fix(kFixId);
  if (modify->find_fix(kDummyId) >= 0) modify->delete_fix(kDummyId);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairRollkinGranular::set_law(int i, int j) {
  laws_.resize(coeffs_.size());
  Law l{base_law(at(i, j)), at(i, j)};
  l.per_contact = l.c.per_contact();
  if (!l.per_contact) {  // law_of reads no m_eff, R_eff or overlap here: the law of every contact
    law_of(l.law, l.c, 1.0, 0.0, 0.0);
    l.finite = derived_finite(l.law);
  }
  laws_[static_cast<std::size_t>(i * (ntypes_ + 1) + j)] = l;
  laws_[static_cast<std::size_t>(j * (ntypes_ + 1) + i)] = l;
}

/// m_eff of the pair (i, j); a frozen atom's partner's mass.
ROLLKIN_INLINE double PairRollkinGranular::Atoms::meff(int i, int j) const {
  double m = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
  if (freeze_bit) {
    if (mask[i] & freeze_bit) m = rmass[j];
    if (mask[j] & freeze_bit) m = rmass[i];
  }
  return m;
}

/// The step's motion of p = j and q = i.
ROLLKIN_INLINE rollkin::PairMotion<double, 3> PairRollkinGranular::Atoms::step(int i, int j, double dt) const {
  return {Map3(v[j]) * dt, Map3(v[i]) * dt, Map3(omega[j]) * dt, Map3(omega[i]) * dt};
}

/// Every member of h and r is written for each contact (contact; or the run stops).
struct PairRollkinGranular::Work {
  rollkin::SpringHistory<double, 3> h;
  rollkin::SpringResponse<double, 3> r;
};

/// pairs()'s touching pairs, queued for the law in lanes (queue_contact) and applied in entry
/// order (flush): up to kCap, flushed after a row once kFlush are queued. Each lane's contact
/// points at its own history copy, response and law here (set once).
struct PairRollkinGranular::Queue {
  static constexpr std::size_t kCap = 64, kFlush = 32;
  struct Entry {
    int i, j;
    double *hist;  // fix NEIGH_HISTORY's storage (written back by flush when updating)
    Law *law;
    double del[3];  // x_i - x_j (ev_tally_xyz)
  };
  Entry e[kCap];
  rollkin::SpringLaneContact<double> k[kCap];
  rollkin::SpringLaw<double> law[kCap];  // the per-contact laws (Law::per_contact)
  rollkin::SpringHistory<double, 3> h[kCap];
  rollkin::SpringResponse<double, 3> r[kCap];
  rollkin::Status status[kCap];
  std::size_t n = 0;
  Queue() {
    static const rollkin::StepRotation<double, 3> kNoTurn{};  // transport project turns by none
    for (std::size_t u = 0; u < kCap; u++) {
      k[u].h = &h[u];
      k[u].out = &r[u];
      k[u].law = &law[u];  // queue_contact<Turns, true> may point it at the type pair's law
      k[u].rot_p = k[u].rot_q = &kNoTurn;
    }
  }
};

namespace {

/// What the checks of an overlapping pair found (pair_law_of).
enum class Checks { ok, geometry, inputs };

/// The checks of make_sphere_contact on the overlapping pair (i, j) at squared distance rsq in
/// three comparisons (positive radii; centres apart, which a NaN fails).
ROLLKIN_INLINE bool geometry_ok(double radi, double radj, double rsq) {
  const double tol = rollkin::Tolerance<double>::coincident() * (radi + radj);
  return radi > 0 && radj > 0 && rsq > tol * tol;
}

/// The law's inputs, which it runs without checking (spring_update_unchecked) and this style
/// guarantees: the coefficients are finite and >= 0 (pair_coeff, init_one), and so is the law
/// built from them for a finite m_eff > 0 (tested here; `finite`: derived_finite for an
/// overflowing product or quotient); dt > 0 (init_style checks the time step; tested here for
/// its setup fraction); the history is zero (a new neighbour of fix NEIGH_HISTORY) or this law's
/// (a unit normal), transferred with signs or read back from a restart file. A non-finite
/// position fails the geometry; a non-finite velocity or spin comes back from the law as
/// non_finite_result. On any failure contact_failed stops the run naming the pair.
ROLLKIN_INLINE Checks inputs_ok(double meff, double dt, bool finite) {
  return meff > 0 && meff <= std::numeric_limits<double>::max() && dt > 0 && finite ? Checks::ok : Checks::inputs;
}

/// The checks of the overlapping pair (i, j) and its law, the type pair's `tl` with the
/// coefficients that depend on the contact (tl.per_contact): m_eff and law_of on a copy of
/// tl.law (`law`), then the law's inputs.
template <class A, class TL>
ROLLKIN_INLINE Checks pair_law_of(const A &a, int i, int j, double rsq, const TL &tl, double dt,
                                  rollkin::SpringLaw<double> &law, double &meff) {
  const double radi = a.radius[i], radj = a.radius[j];
  if (!geometry_ok(radi, radj, rsq)) return Checks::geometry;
  meff = a.meff(i, j);
  law = tl.law;
  double reff = 0, delta = 0;  // law_of reads them only for the contact radius (the lanes compute the rest)
  if (tl.c.needs_arm()) {
    const auto sc = rollkin::SphereContact<double, 3>::unchecked(Map3(a.x[j]), Map3(a.x[i]), radj, radi);
    reff = sc.effective_radius();
    delta = sc.overlap();
  }
  law_of(law, tl.c, meff, reff, delta);
  return inputs_ok(meff, dt, derived_finite(law));
}

/// pair_law_of for a type pair whose law is every contact's (!tl.per_contact: tl.law itself).
template <class A, class TL>
ROLLKIN_INLINE Checks pair_checks(const A &a, int i, int j, double rsq, const TL &tl, double dt, double &meff) {
  if (!geometry_ok(a.radius[i], a.radius[j], rsq)) return Checks::geometry;
  meff = a.meff(i, j);
  return inputs_ok(meff, dt, tl.finite);
}

}  // namespace

void PairRollkinGranular::contact(const Atoms &a, int i, int j, double rsq, Law &law, double dt, const double *hist,
                                  Work &w) {
  rollkin::SpringLaw<double> own;
  double meff = 0;
  const Checks checks =
      law.per_contact ? pair_law_of(a, i, j, rsq, law, dt, own, meff) : pair_checks(a, i, j, rsq, law, dt, meff);
  const rollkin::SpringLaw<double> *lw = law.per_contact ? &own : &law.law;
  if (checks != Checks::ok) contact_failed(a, i, j, law, dt, hist, checks == Checks::geometry);
  read_history(hist, w.h);
  const auto sc = rollkin::SphereContact<double, 3>::unchecked(Map3(a.x[j]), Map3(a.x[i]), a.radius[j], a.radius[i]);
  if (law_step<false>(*lw, sc, a.step(i, j, dt), dt, meff, w.h, w.r) != rollkin::Status::ok)
    contact_failed(a, i, j, law, dt, hist, false);
}

template <bool Turns, bool Off>
ROLLKIN_INLINE void PairRollkinGranular::queue_contact(Queue &q, const Atoms &a, int i, int j, double rsq, Law &law,
                                                      double dt, double *hist,
                                                      const rollkin::StepRotation<double, 3> *rot,
                                                      const double *del) {
  const std::size_t u = q.n;
  rollkin::SpringLaneContact<double> &k = q.k[u];
  // the contact's own law (k.law = &q.law[u], as set by Queue's constructor), or with no
  // rolling or twisting (their dampings are per m_eff) and no coefficient that depends on the
  // contact the type pair's
  Checks checks;
  if constexpr (Off) {
    k.law = law.per_contact ? &q.law[u] : &law.law;
    checks = law.per_contact ? pair_law_of(a, i, j, rsq, law, dt, q.law[u], k.m_eff)
                             : pair_checks(a, i, j, rsq, law, dt, k.m_eff);
  } else {
    checks = pair_law_of(a, i, j, rsq, law, dt, q.law[u], k.m_eff);
  }
  if (checks != Checks::ok) {
    flush<Off>(q, a, dt, false);  // the entries before it first: the run stops at the first failing
    contact_failed(a, i, j, law, dt, hist, checks == Checks::geometry);
  }
  // rolling and twisting off (sliding_only): the law reads no rolling or twist spring and returns
  // both 0, which q.h[u] holds from its construction or its last contact
  if constexpr (Off) {
    q.h[u].tangential = Map3(hist);
    q.h[u].n = Map3(hist + 7);
  } else {
    read_history(hist, q.h[u]);
  }
  k.x_p = Map3(a.x[j]);  // p = j, q = i
  k.x_q = Map3(a.x[i]);
  k.rho_p = a.radius[j];
  k.rho_q = a.radius[i];
  k.step = a.step(i, j, dt);
  if constexpr (Turns) {  // the atoms' step rotations
    k.rot_p = rot + j;
    k.rot_q = rot + i;
  }
  q.e[u] = Queue::Entry{i, j, hist, &law, {del[0], del[1], del[2]}};
  q.n = u + 1;
}

template <bool Off>
void PairRollkinGranular::flush(Queue &q, const Atoms &a, double dt, bool write_history) {
  if (q.n == 0) return;
  pair_law::law_step_lanes<Off>(*q.k[0].law, q.k, q.n, dt, q.status);
  double **f = atom->f, **torque = atom->torque;
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  // i's force and torque summed in registers over its run of entries (a row of the list: no
  // entry of the run has i as its j), in the same order: the same bits as adding to f[i] each time
  int run = -1;
  double fi[3] = {0, 0, 0}, ti[3] = {0, 0, 0};
  for (std::size_t u = 0; u < q.n; u++) {
    const Queue::Entry &e = q.e[u];
    const int i = e.i, j = e.j;
    if (q.status[u] != rollkin::Status::ok) contact_failed(a, i, j, *e.law, dt, e.hist, false);
    if (i != run) {
      if (run >= 0)
        for (int d = 0; d < 3; d++) f[run][d] = fi[d], torque[run][d] = ti[d];
      run = i;
      for (int d = 0; d < 3; d++) fi[d] = f[i][d], ti[d] = torque[i][d];
    }
    if (write_history) {
      const rollkin::SpringHistory<double, 3> &h = q.h[u];
      for (int d = 0; d < 3; d++) {
        e.hist[d] = h.tangential[d];
        e.hist[3 + d] = Off ? 0.0 : h.rolling[d];  // Off: the law's 0 (queue_contact)
        e.hist[7 + d] = h.n[d];
      }
      e.hist[6] = Off ? 0.0 : h.twist;
    }
    const rollkin::SpringResponse<double, 3> &r = q.r[u];
    for (int d = 0; d < 3; d++) {
      fi[d] += r.force[d];
      ti[d] += r.torque_q[d];
    }
    if (newton_pair || j < nlocal)
      for (int d = 0; d < 3; d++) {
        f[j][d] -= r.force[d];
        torque[j][d] += r.torque_p[d];
      }
    if (evflag)
      ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, r.force[0], r.force[1], r.force[2], e.del[0], e.del[1],
                   e.del[2]);
  }
  for (int d = 0; d < 3; d++) f[run][d] = fi[d], torque[run][d] = ti[d];
  q.n = 0;
}

void PairRollkinGranular::contact_failed(const Atoms &a, int i, int j, Law &law, double dt, const double *hist,
                                         bool geometry) {
  // the checked entries on the same inputs, for the status's message
  auto message = [&]() -> std::string {
    if (geometry) {
      const auto c = rollkin::make_sphere_contact(Map3(a.x[j]), Map3(a.x[i]), a.radius[j], a.radius[i]);
      return c ? "coincident centres" : c.message();
    }
    const auto sc = rollkin::SphereContact<double, 3>::unchecked(Map3(a.x[j]), Map3(a.x[i]), a.radius[j], a.radius[i]);
    const double meff = a.meff(i, j);
    law_of(law.law, law.c, meff, sc.effective_radius(), sc.overlap());
    rollkin::SpringHistory<double, 3> h;
    read_history(hist, h);
    return rollkin::spring_update(law.law, sc, a.step(i, j, dt), dt, meff, h).message();
  };
  error->one(FLERR, std::string("pair rollkin/granular: atoms ") + std::to_string(a.tag[i]) + " and " +
                        std::to_string(a.tag[j]) + ": " + message());
}

template <bool Turns, bool Off>
ROLLKIN_INLINE void PairRollkinGranular::pairs(bool update_history) {
  const Atoms a(atom, freeze_group_bit_);
  double **x = atom->x;
  const double *radius = atom->radius;
  const int stride = ntypes_ + 1;
  const int inum = list->inum;
  int *ilist = list->ilist, *numneigh = list->numneigh, **firstneigh = list->firstneigh;
  int **firsttouch = view(fix_history_)->firstflag;
  double **firsthistory = view(fix_history_)->firstvalue;
  // the setup force (no step taken, history kept as pair granular does): the limit of a
  // vanishing step, dt 2^-64, the dashpots' rates unchanged
  const double dt = update_history ? update->dt : std::ldexp(update->dt, -64);
  // every atom's step rotation, as the law would compute it (Turns: transport exact or classical)
  const rollkin::StepRotation<double, 3> *rot =
      Turns ? pair_law::step_rotations(rot_, atom->nmax, a.omega, atom->nlocal + atom->nghost, dt) : nullptr;
  Queue q;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *touch = firsttouch[i], *jlist = firstneigh[i];
    double *allhistory = firsthistory[i];
    Law *laws = &laws_[static_cast<std::size_t>(a.type[i] * stride)];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], radi = radius[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *hist = &allhistory[kHistory * jj];
      const double del[3] = {xi - x[j][0], yi - x[j][1], zi - x[j][2]};
      const double radsum = radi + radius[j];
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      if (rsq >= radsum * radsum) {
        // fix NEIGH_HISTORY gives new neighbours zero history and touch 0, and this loop zeroes
        // the history where touch goes to 0: untouched histories are zero already
        if (touch[jj]) {
          touch[jj] = 0;
          for (int k = 0; k < kHistory; k++) hist[k] = 0.0;
        }
        continue;
      }
      if (q.n == Queue::kCap) flush<Off>(q, a, dt, update_history);
      queue_contact<Turns, Off>(q, a, i, j, rsq, laws[a.type[j]], dt, hist, rot, del);  // stops the run unless ok
      touch[jj] = 1;
    }
    if (q.n >= Queue::kFlush) flush<Off>(q, a, dt, update_history);
  }
  flush<Off>(q, a, dt, update_history);  // stops the run at the first failing contact
}

void PairRollkinGranular::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  const bool update_history = !update->setupflag;
  if (off_) turns_ ? pairs<true, true>(update_history) : pairs<false, true>(update_history);
  else turns_ ? pairs<true, false>(update_history) : pairs<false, false>(update_history);
}

void PairRollkinGranular::transfer_history(double *source, double *target) {
  // j's copy of pair (i, j), read when the list has (j, i): the sliding spring and the normal
  // change sign under p <-> q, the rolling spring and the twist do not (theory §13). Pair
  // granular negates every value; with transport project everywhere this style does the same.
  static constexpr double kSign[kHistory] = {-1, -1, -1, 1, 1, 1, 1, -1, -1, -1};
  for (int k = 0; k < kHistory; k++) target[k] = (lammps_transfer_ ? -1.0 : kSign[k]) * source[k];
}

double PairRollkinGranular::single(int i, int j, int /*itype*/, int /*jtype*/, double rsq, double /*factor_coul*/,
                                   double /*factor_lj*/, double &fforce) {
  fforce = 0.0;
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  if (i >= atom->nlocal + atom->nghost || j >= atom->nlocal + atom->nghost)
    error_all("single() on atoms that are not on this rank");
  // the stored history of the pair: in i's list, or in j's (then transferred) if j is owned
  double hist[kHistory] = {0};
  auto find = [&](int a, int b) -> double * {
    if (a >= atom->nlocal || !list || !fix_history_) return nullptr;
    for (int jj = 0; jj < list->numneigh[a]; jj++)
      if ((list->firstneigh[a][jj] & NEIGHMASK) == b) return &view(fix_history_)->firstvalue[a][kHistory * jj];
    return nullptr;
  };
  if (const double *h = find(i, j)) {
    std::copy(h, h + kHistory, hist);
  } else if (double *h2 = find(j, i)) {
    transfer_history(h2, hist);
  }
  const double radsum = atom->radius[i] + atom->radius[j];
  if (rsq >= radsum * radsum) return 0.0;
  const Atoms atoms(atom, freeze_group_bit_);
  Work w;
  const rollkin::SpringResponse<double, 3> &r = w.r;
  contact(atoms, i, j, rsq, laws_[static_cast<std::size_t>(atom->type[i] * (ntypes_ + 1) + atom->type[j])],
          std::ldexp(update->dt, -64), hist, w);  // stops the run unless ok
  double **x = atom->x;
  const V3 del(x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]);
  const double dist = std::sqrt(rsq);
  const V3 n = del / dist;
  const double fn = r.force.dot(n);
  const V3 ft = r.force - fn * n;
  // the couple on q (i): torque_q = r_q x F + couple, r_q = -(radi - delta/2) n
  const double arm = atom->radius[i] - 0.5 * (atom->radius[i] + atom->radius[j] - dist);
  const V3 couple = r.torque_q + arm * n.cross(r.force);
  const double reff = atom->radius[i] * atom->radius[j] / (atom->radius[i] + atom->radius[j]);
  const V3 fr = couple.cross(n) / reff;  // couple = R_eff n x f_r + M_tw n
  fforce = fn / dist;
  for (int d = 0; d < 3; d++) {
    svector[d] = ft[d];
    svector[4 + d] = fr[d];
    svector[9 + d] = del[d];
  }
  svector[3] = ft.norm();
  svector[7] = fr.norm();
  svector[8] = couple.dot(n);
  return 0.0;
}

}  // namespace rollkin_lammps

// pair_style rollkin/granular (pair_rollkin_granular.h; docs/pair-style.md).
#include "pair_rollkin_granular.h"

#include <rollkin/springs.hpp>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <Eigen/Core>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

using namespace LAMMPS_NS;

namespace rollkin_lammps {
namespace {

constexpr const char *kFixId = "NEIGH_HISTORY_ROLLKIN";
constexpr const char *kDummyId = "NEIGH_HISTORY_ROLLKIN_DUMMY";

/// The public data members at the head of LAMMPS_NS::FixNeighHistory (29 Sep 2021), whose
/// header Debian does not ship: the per-neighbour flags and values the fix keeps for the
/// pair's list, and the pair it serves. A view of the fix "NEIGH_HISTORY" creates; never built.
struct NeighHistoryView : public Fix {
  int nlocal_neigh, nall_neigh, use_bit_flag;
  int **firstflag;
  double **firstvalue;
  Pair *pair;
};
NeighHistoryView *view(Fix *f) { return static_cast<NeighHistoryView *>(f); }

const char *const kTransport[] = {"exact", "classical", "project"};
const char *const kMeasure[] = {"type3", "type1"};

using V3 = Eigen::Vector3d;
using Map3 = Eigen::Map<const Eigen::Vector3d>;

/// The law's parameters for one contact from pair granular's coefficients (docs/pair-style.md):
/// the dashpots of `rolling sds` and `twisting sds` are per velocity (no m_eff), `twisting sds`'s
/// limit has no arm, and `twisting marshall` takes kt a²/2, γ_t a²/2, 2μ/3 with a = √(R_eff δ).
rollkin::SpringLaw<double> law_of(const GranularCoeffs &c, double meff, double reff, double delta) {
  rollkin::SpringLaw<double> l;
  l.kn = c.kn;
  l.gamma_n = c.eta_n;
  l.kt = c.kt;
  l.gamma_t = c.xt * c.eta_n;
  l.mu = c.mu;
  if (c.rolling) {
    l.kr = c.kr;
    l.gamma_r = c.gr / meff;
    l.mu_r = c.mur;
  }
  const double a2 = reff * delta, a = std::sqrt(a2);
  if (c.twisting == 1) {
    l.ktw = c.ktw;
    l.gamma_tw = c.gtw / meff;
    l.mu_tw = a > 0 ? c.mutw / a : 0.0;
  } else if (c.twisting == 2) {
    l.ktw = 0.5 * c.kt * a2;
    l.gamma_tw = 0.5 * l.gamma_t * a2;
    l.mu_tw = 2.0 / 3.0 * c.mu;
  }
  l.twist_arm = rollkin::TwistArm::contact_radius;
  l.rolling = c.measure == 1 ? rollkin::RollingSpringMeasure::type1 : rollkin::RollingSpringMeasure::type3;
  l.transport = static_cast<rollkin::HistoryTransport>(c.transport);
  // the compatible mode caps the twist as pair granular does (the moment takes -sign(rate))
  if (l.transport == rollkin::HistoryTransport::project) l.twist_cap = rollkin::TwistCap::rate_sign;
  return l;
}

}  // namespace

void GranularCoeffs::to_array(double *a) const {
  const double v[kSize] = {kn,  eta_n, kt,   xt,   mu,   static_cast<double>(rolling), kr, gr, mur,
                           static_cast<double>(twisting), ktw, gtw, mutw, static_cast<double>(measure),
                           static_cast<double>(transport), cutoff, 0, 0, 0};
  for (int k = 0; k < kSize; ++k) a[k] = v[k];
}

void GranularCoeffs::from_array(const double *a) {
  kn = a[0], eta_n = a[1], kt = a[2], xt = a[3], mu = a[4];
  rolling = static_cast<int>(a[5]), kr = a[6], gr = a[7], mur = a[8];
  twisting = static_cast<int>(a[9]), ktw = a[10], gtw = a[11], mutw = a[12];
  measure = static_cast<int>(a[13]), transport = static_cast<int>(a[14]), cutoff = a[15];
}

std::string GranularCoeffs::words() const {
  std::ostringstream s;
  s.precision(17);
  s << "hooke " << kn << ' ' << eta_n << " damping mass_velocity tangential linear_history " << kt << ' ' << xt
    << ' ' << mu;
  if (rolling) s << " rolling sds " << kr << ' ' << gr << ' ' << mur;
  if (twisting == 1) s << " twisting sds " << ktw << ' ' << gtw << ' ' << mutw;
  if (twisting == 2) s << " twisting marshall";
  s << " rolling_measure " << kMeasure[measure] << " transport " << kTransport[transport];
  if (cutoff >= 0) s << " cutoff " << cutoff;
  return s.str();
}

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

void PairRollkinGranular::add_placeholder() {
  if (modify->find_fix(kDummyId) < 0 && modify->find_fix(kFixId) < 0)
    modify->add_fix(std::string(kDummyId) + " all DUMMY");
}

void PairRollkinGranular::error_all(const std::string &message) {
  error->all(FLERR, std::string("pair rollkin/granular: ") + message);
}

void PairRollkinGranular::allocate() {
  allocated = 1;
  ntypes_ = atom->ntypes;
  const int n = ntypes_;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  coeffs_.assign(static_cast<std::size_t>((n + 1) * (n + 1)), GranularCoeffs{});
  maxrad_.assign(static_cast<std::size_t>(n + 1), 0.0);
}

void PairRollkinGranular::settings(int narg, char **arg) {
  if (narg != 0)
    error_all(std::string("pair_style rollkin/granular takes no arguments (got '") + arg[0] +
              "'); the coefficients go to pair_coeff");
}

void PairRollkinGranular::coeff(int narg, char **arg) {
  if (narg < 2) error_all("pair_coeff needs I J and the coefficients");
  if (!allocated) allocate();
  add_placeholder();  // pair_style came before the box (read_data's PairIJ Coeffs)
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  GranularCoeffs c;
  int k = 2;
  auto need = [&](int count, const char *what) {
    if (k + count > narg)
      error_all(std::string("pair_coeff: '") + what + "' needs " + std::to_string(count) + " value(s)");
  };
  auto number = [&](const char *what, bool positive) {
    const char *s = arg[k++];
    char *end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !std::isfinite(v))
      error_all(std::string("pair_coeff: ") + what + " must be a finite number, not '" + s + "'");
    if (positive ? !(v > 0) : !(v >= 0))
      error_all(std::string("pair_coeff: ") + what + (positive ? " must be > 0" : " must be >= 0") + ", not '" +
                s + "'");
    return v;
  };
  bool normal = false, damping = false, tangential = false;
  while (k < narg) {
    const std::string w = arg[k++];
    if (w == "hooke") {
      need(2, "hooke");
      c.kn = number("hooke kn", true);
      c.eta_n = number("hooke damping eta_n", false);
      normal = true;
    } else if (w == "hertz" || w == "hertz/material" || w == "dmt" || w == "jkr") {
      error_all("pair_coeff: normal model '" + w + "' is not supported (only hooke)");
    } else if (w == "damping") {
      need(1, "damping");
      const std::string m = arg[k++];
      if (m != "mass_velocity")
        error_all("pair_coeff: damping '" + m +
                  "' is not supported; only mass_velocity (the law's dashpot F = -eta_n m_eff v)");
      damping = true;
    } else if (w == "tangential") {
      need(4, "tangential");
      const std::string m = arg[k++];
      if (m != "linear_history")
        error_all("pair_coeff: tangential '" + m + "' is not supported; only linear_history");
      c.kt = number("tangential kt", false);
      c.xt = number("tangential x_gamma_t", false);
      c.mu = number("tangential mu", false);
      tangential = true;
    } else if (w == "rolling") {
      need(1, "rolling");
      const std::string m = arg[k++];
      if (m != "sds") error_all("pair_coeff: rolling '" + m + "' is not supported; only sds");
      need(3, "rolling sds");
      c.rolling = 1;
      c.kr = number("rolling kr", true);
      c.gr = number("rolling gamma_r", false);
      c.mur = number("rolling mu_r", false);
    } else if (w == "twisting") {
      need(1, "twisting");
      const std::string m = arg[k++];
      if (m == "marshall") {
        c.twisting = 2;
      } else if (m == "sds") {
        need(3, "twisting sds");
        c.twisting = 1;
        c.ktw = number("twisting ktw", true);
        c.gtw = number("twisting gamma_tw", false);
        c.mutw = number("twisting mu_tw", false);
      } else {
        error_all("pair_coeff: twisting '" + m + "' is not supported; sds or marshall");
      }
    } else if (w == "rolling_measure") {
      need(1, "rolling_measure");
      const std::string m = arg[k++];
      if (m == "type3") c.measure = 0;
      else if (m == "type1") c.measure = 1;
      else error_all("pair_coeff: rolling_measure takes type3 or type1, not '" + m + "'");
    } else if (w == "transport") {
      need(1, "transport");
      const std::string m = arg[k++];
      if (m == "exact") c.transport = 0;
      else if (m == "classical") c.transport = 1;
      else if (m == "project") c.transport = 2;
      else error_all("pair_coeff: transport takes exact, classical or project, not '" + m + "'");
    } else if (w == "limit_damping") {
      // the law always limits the normal force at 0 (no dashpot cohesion): nothing to set
    } else if (w == "cutoff") {
      need(1, "cutoff");
      c.cutoff = number("cutoff", true);
    } else {
      error_all("pair_coeff: unknown keyword '" + w + "'");
    }
  }
  if (!normal) error_all("pair_coeff: the normal model 'hooke kn eta_n' is required");
  if (!damping) error_all("pair_coeff: 'damping mass_velocity' is required (pair granular's default, "
                          "viscoelastic, is not supported)");
  if (!tangential) error_all("pair_coeff: 'tangential linear_history kt x_gamma_t mu' is required");

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = (jlo > i ? jlo : i); j <= jhi; j++) {
      at(i, j) = c;
      at(j, i) = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error_all("pair_coeff: no type pair in the given ranges");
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
  view(fix_history_)->pair = this;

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
  double knmax = 0;
  for (int i = 1; i <= ntypes_; i++)
    for (int j = i; j <= ntypes_; j++)
      if (setflag[i][j]) {
        lammps_transfer_ = lammps_transfer_ && at(i, j).transport == 2;
        knmax = std::max({knmax, at(i, j).kn, at(i, j).kt});
      }
  // a sane time step: the normal contact period of the lightest pair is pi sqrt(m_eff / kn)
  if (knmax > 0 && mall < std::numeric_limits<double>::max()) {
    const double period = M_PI * std::sqrt(0.5 * mall / knmax);
    if (update->dt > 0.2 * period && comm->me == 0)
      error->warning(FLERR, std::string("pair rollkin/granular: timestep ") + std::to_string(update->dt) +
                                " is above 1/5 of the shortest contact period " + std::to_string(period));
  }
}

double PairRollkinGranular::init_one(int i, int j) {
  if (!setflag[i][j]) {
    if (!setflag[i][i] || !setflag[j][j])
      error_all("pair_coeff for types " + std::to_string(i) + " " + std::to_string(j) +
                " is missing and cannot be mixed");
    const GranularCoeffs &a = at(i, i), &b = at(j, j);
    if (a.rolling != b.rolling || a.twisting != b.twisting || a.measure != b.measure ||
        a.transport != b.transport)
      error_all("types " + std::to_string(i) + " and " + std::to_string(j) +
                " use different sub-models or keywords: set pair_coeff " + std::to_string(i) + " " +
                std::to_string(j) + " explicitly");
    GranularCoeffs m = a;
    auto geo = [](double x, double y) { return std::sqrt(x * y); };
    m.kn = geo(a.kn, b.kn), m.eta_n = geo(a.eta_n, b.eta_n);
    m.kt = geo(a.kt, b.kt), m.xt = geo(a.xt, b.xt), m.mu = geo(a.mu, b.mu);
    m.kr = geo(a.kr, b.kr), m.gr = geo(a.gr, b.gr), m.mur = geo(a.mur, b.mur);
    m.ktw = geo(a.ktw, b.ktw), m.gtw = geo(a.gtw, b.gtw), m.mutw = geo(a.mutw, b.mutw);
    m.cutoff = -1;
    at(i, j) = m;
  }
  at(j, i) = at(i, j);
  if (at(i, j).cutoff >= 0) return at(i, j).cutoff;
  double cut = maxrad_[static_cast<std::size_t>(i)] + maxrad_[static_cast<std::size_t>(j)];
  if (cut <= 0)  // no atoms of a type yet: the largest pair, so that binning stays sane
    for (int k = 1; k <= ntypes_; k++) cut = std::max(cut, 2 * maxrad_[static_cast<std::size_t>(k)]);
  return cut;
}

template <class Response>
bool PairRollkinGranular::contact(int i, int j, double *hist, bool update_history, Response &out) {
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double radi = radius[i], radj = radius[j], radsum = radi + radj;
  const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
  if (dx * dx + dy * dy + dz * dz >= radsum * radsum) return false;
  auto fail = [&](const char *why) {
    error->one(FLERR, std::string("pair rollkin/granular: atoms ") + std::to_string(atom->tag[i]) + " and " +
                          std::to_string(atom->tag[j]) + ": " + why);
  };
  // p = j, q = i (LAMMPS's normal points from j to i)
  const auto c = rollkin::make_sphere_contact(Map3(x[j]), Map3(x[i]), radj, radi);
  if (!c) fail(c.message());
  const auto &sc = c.value();
  double mi = rmass[i], mj = rmass[j];
  double meff = mi * mj / (mi + mj);
  if (atom->mask[i] & freeze_group_bit_) meff = mj;
  if (atom->mask[j] & freeze_group_bit_) meff = mi;
  const GranularCoeffs &cf = at(atom->type[i], atom->type[j]);
  const auto law = law_of(cf, meff, sc.effective_radius(), sc.overlap());
  // the setup force (no step taken, history kept as pair granular does): the limit of a
  // vanishing step, dt 2^-64, the dashpots' rates unchanged
  const double dt = update_history ? update->dt : std::ldexp(update->dt, -64);
  const rollkin::PairMotion<double, 3> step{Map3(v[j]) * dt, Map3(v[i]) * dt, Map3(omega[j]) * dt,
                                            Map3(omega[i]) * dt};
  rollkin::SpringHistory<double, 3> h;
  h.tangential = Map3(hist);
  h.rolling = Map3(hist + 3);
  h.twist = hist[6];
  h.n = Map3(hist + 7);
  const auto r = rollkin::spring_update(law, sc, step, dt, meff, h);
  if (!r) fail(r.message());
  out = r.value();
  if (update_history) {
    for (int d = 0; d < 3; d++) {
      hist[d] = h.tangential[d];
      hist[3 + d] = h.rolling[d];
      hist[7 + d] = h.n[d];
    }
    hist[6] = h.twist;
  }
  return true;
}

void PairRollkinGranular::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  const bool update_history = !update->setupflag;
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  const int inum = list->inum;
  int *ilist = list->ilist, *numneigh = list->numneigh, **firstneigh = list->firstneigh;
  int **firsttouch = view(fix_history_)->firstflag;
  double **firsthistory = view(fix_history_)->firstvalue;
  rollkin::SpringResponse<double, 3> r;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *touch = firsttouch[i], *jlist = firstneigh[i];
    double *allhistory = firsthistory[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *hist = &allhistory[kHistory * jj];
      if (!contact(i, j, hist, update_history, r)) {
        touch[jj] = 0;
        for (int k = 0; k < kHistory; k++) hist[k] = 0.0;
        continue;
      }
      touch[jj] = 1;
      for (int d = 0; d < 3; d++) {
        f[i][d] += r.force[d];
        torque[i][d] += r.torque_q[d];
      }
      if (newton_pair || j < nlocal)
        for (int d = 0; d < 3; d++) {
          f[j][d] -= r.force[d];
          torque[j][d] += r.torque_p[d];
        }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, r.force[0], r.force[1], r.force[2], x[i][0] - x[j][0],
                     x[i][1] - x[j][1], x[i][2] - x[j][2]);
    }
  }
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
  rollkin::SpringResponse<double, 3> r;
  if (!contact(i, j, hist, false, r)) return 0.0;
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

void PairRollkinGranular::write_restart(FILE *fp) {
  double a[GranularCoeffs::kSize];
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        at(i, j).to_array(a);
        fwrite(a, sizeof(double), GranularCoeffs::kSize, fp);
      }
    }
}

void PairRollkinGranular::read_restart(FILE *fp) {
  allocate();
  double a[GranularCoeffs::kSize];
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) utils::sfread(FLERR, a, sizeof(double), GranularCoeffs::kSize, fp, nullptr, error);
        MPI_Bcast(a, GranularCoeffs::kSize, MPI_DOUBLE, 0, world);
        at(i, j).from_array(a);
        at(j, i) = at(i, j);
      }
    }
}

void PairRollkinGranular::write_data(FILE *fp) {
  for (int i = 1; i <= atom->ntypes; i++) fprintf(fp, "%d %s\n", i, at(i, i).words().c_str());
}

void PairRollkinGranular::write_data_all(FILE *fp) {
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) fprintf(fp, "%d %d %s\n", i, j, at(i, j).words().c_str());
}

double PairRollkinGranular::memory_usage() {
  return static_cast<double>(coeffs_.capacity() * sizeof(GranularCoeffs));
}

namespace {
Pair *create_pair(LAMMPS *lmp) { return new PairRollkinGranular(lmp); }
}  // namespace

void register_pair_style(LAMMPS *lmp) { (*lmp->force->pair_map)["rollkin/granular"] = &create_pair; }

}  // namespace rollkin_lammps

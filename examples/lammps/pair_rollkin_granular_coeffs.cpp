// pair_style rollkin/granular: its coefficients (pair_rollkin_granular.h): pair_coeff, mixing,
// restart files and write_data.
#include "pair_rollkin_granular.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "utils.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

using namespace LAMMPS_NS;

namespace rollkin_lammps {
namespace {
const char *const kTransport[] = {"exact", "classical", "project"};
const char *const kMeasure[] = {"type3", "type1"};
const char *const kNormal[] = {"hooke", "hertz"};
const char *const kDamping[] = {"mass_velocity", "velocity", "viscoelastic"};
}  // namespace

void GranularCoeffs::to_array(double *a) const {
  const double v[kSize] = {kn,  eta_n, kt,   xt,   mu,   static_cast<double>(rolling), kr, gr, mur,
                           static_cast<double>(twisting), ktw, gtw, mutw, static_cast<double>(measure),
                           static_cast<double>(transport), cutoff, static_cast<double>(normal),
                           static_cast<double>(damping), 0};
  for (int k = 0; k < kSize; ++k) a[k] = v[k];
}

void GranularCoeffs::from_array(const double *a) {
  kn = a[0], eta_n = a[1], kt = a[2], xt = a[3], mu = a[4];
  rolling = static_cast<int>(a[5]), kr = a[6], gr = a[7], mur = a[8];
  twisting = static_cast<int>(a[9]), ktw = a[10], gtw = a[11], mutw = a[12];
  measure = static_cast<int>(a[13]), transport = static_cast<int>(a[14]), cutoff = a[15];
  normal = static_cast<int>(a[16]), damping = static_cast<int>(a[17]);
}

std::string GranularCoeffs::words() const {
  std::ostringstream s;
  s.precision(17);
  s << kNormal[normal] << ' ' << kn << ' ' << eta_n << " damping " << kDamping[damping]
    << " tangential linear_history " << kt << ' ' << xt << ' ' << mu;
  if (rolling) s << " rolling sds " << kr << ' ' << gr << ' ' << mur;
  if (twisting == 1) s << " twisting sds " << ktw << ' ' << gtw << ' ' << mutw;
  if (twisting == 2) s << " twisting marshall";
  s << " rolling_measure " << kMeasure[measure] << " transport " << kTransport[transport];
  if (cutoff >= 0) s << " cutoff " << cutoff;
  return s.str();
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
  bool normal = false, tangential = false;
  while (k < narg) {
    const std::string w = arg[k++];
    if (w == "hooke" || w == "hertz") {
      need(2, w.c_str());
      c.normal = w == "hertz" ? 1 : 0;
      c.kn = number((w + " kn").c_str(), true);
      c.eta_n = number((w + " damping eta_n").c_str(), false);
      normal = true;
    } else if (w == "hertz/material" || w == "dmt" || w == "jkr") {
      error_all("pair_coeff: normal model '" + w + "' is not supported (hooke or hertz)");
    } else if (w == "damping") {
      need(1, "damping");
      const std::string m = arg[k++];
      if (m == "mass_velocity") c.damping = 0;
      else if (m == "velocity") c.damping = 1;
      else if (m == "viscoelastic") c.damping = 2;
      else
        error_all("pair_coeff: damping '" + m + "' is not supported; mass_velocity, velocity or viscoelastic");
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
  if (!normal) error_all("pair_coeff: a normal model, 'hooke kn eta_n' or 'hertz kn eta_n', is required");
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

double PairRollkinGranular::init_one(int i, int j) {
  if (!setflag[i][j]) {
    if (!setflag[i][i] || !setflag[j][j])
      error_all("pair_coeff for types " + std::to_string(i) + " " + std::to_string(j) +
                " is missing and cannot be mixed");
    const GranularCoeffs &a = at(i, i), &b = at(j, j);
    if (a.normal != b.normal || a.damping != b.damping || a.rolling != b.rolling || a.twisting != b.twisting || a.measure != b.measure ||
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
  // the per-contact law relies on finite coefficients (pair rollkin/granular's contact()):
  // pair_coeff checks its own, this the mixed ones (sqrt(x y) can overflow) and a restart's
  const GranularCoeffs &c = at(i, j);
  const double sum = c.kn + c.eta_n + c.kt + c.xt + c.mu + c.kr + c.gr + c.mur + c.ktw + c.gtw + c.mutw;
  if (!(sum - sum == 0.0))
    error_all("the coefficients of types " + std::to_string(i) + " and " + std::to_string(j) +
              " are not finite (mixing overflowed?): set pair_coeff " + std::to_string(i) + " " +
              std::to_string(j) + " explicitly");
  set_law(i, j);
  if (at(i, j).cutoff >= 0) return at(i, j).cutoff;
  double cut = maxrad_[static_cast<std::size_t>(i)] + maxrad_[static_cast<std::size_t>(j)];
  if (cut <= 0)  // no atoms of a type yet: the largest pair, so that binning stays sane
    for (int k = 1; k <= ntypes_; k++) cut = std::max(cut, 2 * maxrad_[static_cast<std::size_t>(k)]);
  return cut;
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

}  // namespace rollkin_lammps

#pragma once
// The test protocol of the example driver (seed paper section 3): random placement ->
// frictionless isotropic compaction to p0 -> friction on -> vertical compression at constant
// strain rate with servo-controlled lateral stress p0. Measured states (zero, peak, steady)
// are found from the run and re-run over a small strain increment to get du and dtheta.
#include "checkpoint.hpp"
#include "engine.hpp"
#include "params.hpp"
#include "snapshot.hpp"

#if __has_include("analysis.hpp") && !defined(DEM_NO_ANALYSIS)
#include "analysis.hpp"
#define DEM_HAVE_ANALYSIS 1
#else
#define DEM_HAVE_ANALYSIS 0
#endif

#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace dem {

/// One row of history.csv.
struct HistoryRow {
  std::int64_t step = 0;
  double strain = 0, q_over_p0 = 0, p_over_p0 = 0, vol_strain = 0, void_ratio = 0;
  std::int64_t contacts = 0;
  double force_imbalance = 0;
};

template <int Dim>
void save_system(Writer& w, const System<Dim>& s) {
  w.pod(s.H); w.pod(s.Hdot);
  w.vec(s.x); w.vec(s.v); w.vec(s.f); w.vec(s.w); w.vec(s.t);
  w.vec(s.rad); w.vec(s.mass); w.vec(s.inv_m); w.vec(s.inv_I);
  w.vec(s.entries); w.vec(s.row); w.vec(s.jside); w.vec(s.inc_row); w.vec(s.x_build);
  w.pod(s.H_build); w.pod(s.builds); w.pod(s.law); w.pod(s.dt); w.pod(s.skin); w.pod(s.drag);
  w.pod(s.stress); w.pod(s.n_contacts); w.pod(s.sum_fc); w.pod(s.sum_fi);
}
template <int Dim>
void load_system(Reader& r, System<Dim>& s) {
  r.pod(s.H); r.pod(s.Hdot);
  r.vec(s.x); r.vec(s.v); r.vec(s.f); r.vec(s.w); r.vec(s.t);
  r.vec(s.rad); r.vec(s.mass); r.vec(s.inv_m); r.vec(s.inv_I);
  r.vec(s.entries); r.vec(s.row); r.vec(s.jside); r.vec(s.inc_row); r.vec(s.x_build);
  r.pod(s.H_build); r.pod(s.builds); r.pod(s.law); r.pod(s.dt); r.pod(s.skin); r.pod(s.drag);
  r.pod(s.stress); r.pod(s.n_contacts); r.pod(s.sum_fc); r.pod(s.sum_fi);
}

/// Deterministic uniform [0,1) from a 64-bit engine (independent of the standard library).
inline double uniform01(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0);
}

/// Random sequential placement of n particles at solid fraction phi in a square/cubic cell.
template <int Dim>
void place_random(System<Dim>& s, const Params& p, std::uint64_t seed) {
  const int n = Dim == 2 ? p.n2 : p.n3;
  const double a = Dim == 2 ? p.d2_min : p.d3_min, b = Dim == 2 ? p.d2_max : p.d3_max;
  const double alpha = size_exponent(a, b);
  std::mt19937_64 g(seed);
  std::vector<double> diam(static_cast<std::size_t>(n));
  // inverse CDF of D^alpha on [a, b]
  for (auto& dd : diam) {
    const double u = uniform01(g);
    if (std::abs(alpha + 1) < 1e-12)
      dd = a * std::pow(b / a, u);
    else {
      const double k = alpha + 1;
      dd = std::pow(std::pow(a, k) + u * (std::pow(b, k) - std::pow(a, k)), 1.0 / k);
    }
  }
  std::sort(diam.begin(), diam.end(), std::greater<double>());  // big first: easier placement
  double vs = 0;
  for (double dd : diam) vs += particle_mass(Dim, dd, 1.0);
  const double phi = Dim == 2 ? p.phi0_2 : p.phi0_3;
  const double L = std::pow(vs / phi, 1.0 / Dim);
  s.H = Mat<Dim>::Identity() * L;
  // hash grid for overlap checks
  const double cell = b;
  const int nb = std::max(1, static_cast<int>(std::floor(L / cell)));
  const double bw = L / nb;
  std::size_t nbins = 1;
  for (int d = 0; d < Dim; ++d) nbins *= static_cast<std::size_t>(nb);
  std::vector<std::vector<std::int32_t>> grid(nbins);
  auto bin_of = [&](const Vec<Dim>& x, Eigen::Matrix<int, Dim, 1>& c) {
    std::size_t k = 0;
    for (int d = Dim - 1; d >= 0; --d) {
      c(d) = std::min(nb - 1, static_cast<int>(x(d) / bw));
      k = k * static_cast<std::size_t>(nb) + static_cast<std::size_t>(c(d));
    }
    return k;
  };
  const int nst = Dim == 2 ? 9 : 27;
  for (double dd : diam) {
    const double r = 0.5 * dd;
    bool ok = false;
    for (int attempt = 0; attempt < 100000 && !ok; ++attempt) {
      Vec<Dim> x;
      for (int d = 0; d < Dim; ++d) x(d) = uniform01(g) * L;
      Eigen::Matrix<int, Dim, 1> c;
      bin_of(x, c);
      ok = true;
      for (int st = 0; st < nst && ok; ++st) {
        int code = st;
        std::size_t k = 0;
        Eigen::Matrix<int, Dim, 1> cc;
        for (int d = 0; d < Dim; ++d) {
          cc(d) = ((c(d) + code % 3 - 1) % nb + nb) % nb;
          code /= 3;
        }
        for (int d = Dim - 1; d >= 0; --d)
          k = k * static_cast<std::size_t>(nb) + static_cast<std::size_t>(cc(d));
        for (auto jj : grid[k]) {
          const auto j = static_cast<std::size_t>(jj);
          Vec<Dim> l = s.x[j] - x;
          for (int d = 0; d < Dim; ++d) l(d) -= L * std::round(l(d) / L);
          const double rs = r + s.rad[j];
          if (l.squaredNorm() < rs * rs) { ok = false; break; }
        }
      }
      if (ok) {
        Eigen::Matrix<int, Dim, 1> c2;
        grid[bin_of(x, c2)].push_back(static_cast<std::int32_t>(s.size()));
        s.add(x, r, p.density);
      }
    }
    if (!ok) throw std::runtime_error("random placement failed: lower the initial solid fraction");
  }
}

/// Snapshot of the system at a candidate measured state.
template <int Dim>
struct Snap {
  bool valid = false;
  std::int64_t step = 0;
  double strain = 0, q = 0;
  double servo_int[3] = {0, 0, 0};
  System<Dim> sys;
};

template <int Dim>
class Run {
 public:
  enum Phase : std::int32_t { Compaction = 0, Loading = 1, Done = 2 };
  static constexpr int vert = Dim - 1;  ///< vertical axis (y in 2D, z in 3D)

  Params P;
  System<Dim> sys;
  std::string dir;  ///< output folder of this dimension
  double dt = 0, tc = 0, dbar = 1;
  // progress (checkpointed)
  Phase phase = Compaction;
  std::int64_t step = 0, load_step0 = 0, load_steps = 0, sample_every = 100;
  double H0v = 1, V0 = 1, V_place = 1;
  double servo_int[3] = {0, 0, 0};
  Snap<Dim> zero, peak;
  bool peak_frozen = false;
  std::vector<HistoryRow> history, compaction;
  bool quiet = false;

  Run(const Params& p, std::string out_dir) : P(p), dir(std::move(out_dir)) {
    dt = time_step(P, Dim);
    tc = contact_time(P, Dim);
  }

  std::string checkpoint_path() const { return dir + "/checkpoint.bin"; }
  /// Format tag: version plus the layouts of the raw records (same build/machine kind only).
  static std::string format_tag() {
    return "rollkin-dem-checkpoint-3 " + std::to_string(Dim) + " " +
           std::to_string(sizeof(Entry<Dim>)) + " " + std::to_string(sizeof(HistoryRow));
  }

  void setup() {
    place_random<Dim>(sys, P, P.seed * 1000003ULL + Dim);
    sys.law = {P.kn, P.kt, 0.0, P.gamma_n, P.gamma_t};
    sys.dt = dt;
    sys.skin = P.skin;
    sys.drag = P.compaction_drag / tc;
    sys.spatial_sort();
    sys.prepare();
    V_place = sys.volume();
    dbar = 0;
    for (double r : sys.rad) dbar += 2 * r;
    dbar /= static_cast<double>(sys.size());
    load_steps = static_cast<std::int64_t>(
        std::llround(-P.final_strain / (P.strain_rate * dt)));
    sample_every = std::max<std::int64_t>(1, load_steps / P.history_points);
  }

  // ---- measures ----
  double pressure() const { return sys.stress.trace() / Dim; }
  double lateral() const {
    double s = 0;
    for (int d = 0; d < Dim - 1; ++d) s += sys.stress(d, d);
    return s / (Dim - 1);
  }
  double deviator() const { return sys.stress(vert, vert) - lateral(); }
  double strain() const { return phase == Compaction ? 0.0 : sys.H(vert, vert) / H0v - 1.0; }
  double void_ratio() const { return sys.volume() / sys.solid_volume() - 1.0; }
  HistoryRow row_now(double vref) const {
    HistoryRow r;
    r.step = step;
    r.strain = strain();
    r.q_over_p0 = deviator() / P.p0;
    r.p_over_p0 = pressure() / P.p0;
    r.vol_strain = sys.volume() / vref - 1.0;
    r.void_ratio = void_ratio();
    r.contacts = static_cast<std::int64_t>(sys.n_contacts);
    r.force_imbalance = sys.force_imbalance();
    return r;
  }

  // ---- servo ----
  /// Cell rate for the next step from the current stress.
  void set_rates() {
    Vec<Dim> rate = Vec<Dim>::Zero();
    // modulus scale of the packing: a per-step gain G corrects about G of the stress error
    const double modulus = P.kn / (P.p0 * (Dim == 3 ? dbar : 1.0));
    const double k = P.servo_gain / (modulus * dt);
    if (phase == Compaction) {
      const double rmax = P.compaction_rate / tc;
      for (int d = 0; d < Dim; ++d) {
        const double e = sys.stress(d, d) / P.p0 - 1.0;
        rate(d) = std::clamp(4 * k * e, -rmax, rmax);  // elastic, frictionless: faster
      }
    } else {
      rate(vert) = -P.strain_rate * H0v / sys.H(vert, vert);
      const double rmax = P.servo_max_rate * P.strain_rate;
      for (int d = 0; d < Dim - 1; ++d) {
        const double e = sys.stress(d, d) / P.p0 - 1.0;
        double ctrl = e;
        if (P.servo_ti > 0) {
          servo_int[d] += e / P.servo_ti;
          ctrl += servo_int[d];
        }
        rate(d) = std::clamp(k * ctrl, -rmax, rmax);
      }
    }
    sys.Hdot = rate.asDiagonal() * sys.H;
  }

  // ---- checkpoints ----
  void save_checkpoint() const {
    Writer w;
    w.str(format_tag());
    w.str(P.physics_signature(Dim));
    w.pod(phase); w.pod(step); w.pod(load_step0); w.pod(load_steps); w.pod(sample_every);
    w.pod(H0v); w.pod(V0); w.pod(V_place); w.pod(dbar); w.pod(servo_int); w.pod(peak_frozen);
    for (const Snap<Dim>* s : {&zero, &peak}) {
      w.pod(s->valid); w.pod(s->step); w.pod(s->strain); w.pod(s->q); w.pod(s->servo_int);
      if (s->valid) save_system(w, s->sys);
    }
    w.vec(history);
    w.vec(compaction);
    save_system(w, sys);
    w.commit(checkpoint_path());
  }
  void load_checkpoint() {
    Reader r(checkpoint_path());
    std::string magic, sig;
    r.str(magic);
    if (magic != format_tag())
      throw std::runtime_error("not a checkpoint of this build of the driver: " +
                               checkpoint_path());
    r.str(sig);
    if (sig != P.physics_signature(Dim))
      throw ParameterError("--resume: the parameters differ from those of the checkpoint in " +
                           dir);
    r.pod(phase); r.pod(step); r.pod(load_step0); r.pod(load_steps); r.pod(sample_every);
    r.pod(H0v); r.pod(V0); r.pod(V_place); r.pod(dbar); r.pod(servo_int); r.pod(peak_frozen);
    for (Snap<Dim>* s : {&zero, &peak}) {
      r.pod(s->valid); r.pod(s->step); r.pod(s->strain); r.pod(s->q); r.pod(s->servo_int);
      if (s->valid) load_system(r, s->sys);
    }
    r.vec(history);
    r.vec(compaction);
    load_system(r, sys);
  }

  // ---- output ----
  static void write_rows(const std::string& path, const std::vector<HistoryRow>& rows) {
    std::ofstream f(path, std::ios::trunc);
    f << "step,strain,q_over_p0,p_over_p0,vol_strain,void_ratio,contacts,force_imbalance\n";
    for (const auto& r : rows) append_row(f, r);
  }
  static void append_row(std::ostream& f, const HistoryRow& r) {
    f << r.step << ',' << std::setprecision(9) << r.strain << ',' << r.q_over_p0 << ','
      << r.p_over_p0 << ',' << r.vol_strain << ',' << r.void_ratio << ',' << r.contacts << ','
      << std::setprecision(4) << r.force_imbalance << '\n';
  }

  // ---- status line ----
  using Clock = std::chrono::steady_clock;
  Clock::time_point t_last = Clock::now(), t_start = Clock::now();
  std::int64_t step_last = 0;
  void status(bool force = false) {
    if (quiet) return;
    const auto now = Clock::now();
    const double el = std::chrono::duration<double>(now - t_last).count();
    if (!force && el < P.status_every) return;
    const double sps = el > 0 ? static_cast<double>(step - step_last) / el : 0;
    std::ostringstream s;
    s << "[" << Dim << "D " << (phase == Compaction ? "compact" : "load") << "] step " << step;
    if (phase == Compaction)
      s << " p/p0 " << std::setprecision(4) << pressure() / P.p0 << " e "
        << std::setprecision(4) << void_ratio();
    else
      s << " strain " << std::fixed << std::setprecision(4) << strain() << " q/p0 "
        << std::setprecision(3) << deviator() / P.p0 << " p/p0 " << pressure() / P.p0
        << std::defaultfloat;
    s << " z " << std::setprecision(3) << 2.0 * static_cast<double>(sys.n_contacts) /
                                              static_cast<double>(sys.size())
      << " imb " << std::setprecision(2) << sys.force_imbalance() << " | "
      << static_cast<long long>(sps) << " steps/s";
    if (phase == Loading && sps > 0) {
      const double left = static_cast<double>(load_step0 + load_steps - step) / sps;
      s << " ETA " << static_cast<long long>(left) << " s";
    }
    std::cerr << s.str() << std::endl;
    t_last = now;
    step_last = step;
  }

  // ---- phases ----
  /// Frictionless compaction until the stress is p0 (all axes) and the packing is in balance.
  void compact() {
    const std::int64_t check = 200;
    std::int64_t n = 0;
    while (phase == Compaction) {
      set_rates();
      sys.diag = (step + 1) % check == 0;
      sys.step();
      ++step;
      ++n;
      if (step % check == 0) {
        double err = 0;
        for (int d = 0; d < Dim; ++d) err = std::max(err, std::abs(sys.stress(d, d) / P.p0 - 1));
        compaction.push_back(row_now(V_place));
        const bool done = err < P.compaction_tol_p &&
                          sys.force_imbalance() < P.compaction_tol_imb;
        if (done || step >= P.compaction_max_steps) {
          if (!done && !quiet)
            std::cerr << "warning: compaction stopped at max steps (stress error " << err
                      << ", imbalance " << sys.force_imbalance() << ")\n";
          start_loading();
          break;
        }
        status();
        if (step % P.checkpoint_every < check) save_checkpoint();
      }
    }
  }

  void start_loading() {
    write_rows(dir + "/compaction.csv", compaction);
    sys.Hdot.setZero();
    sys.spatial_sort();
    sys.law.mu = P.mu;
    sys.drag = P.loading_drag / tc;
    for (auto& wv : sys.v) wv.setZero();
    for (auto& wv : sys.w) wv.setZero();
    sys.prepare();
    phase = Loading;
    H0v = sys.H(vert, vert);
    V0 = sys.volume();
    load_step0 = step;
    zero.valid = true;
    zero.step = step;
    zero.strain = 0;
    zero.q = deviator();
    zero.sys = sys;
    for (int d = 0; d < 3; ++d) servo_int[d] = 0;
    history.clear();
    history.push_back(row_now(V0));
    write_rows(dir + "/history.csv", history);
    save_checkpoint();
  }

  void load() {
    std::ofstream hist(dir + "/history.csv", std::ios::app);
    const std::int64_t end = load_step0 + load_steps;
    const std::int64_t stop =
        P.max_loading_steps >= 0 ? std::min(end, load_step0 + P.max_loading_steps) : end;
    while (phase == Loading && step < stop) {
      set_rates();
      sys.diag = (step + 1 - load_step0) % sample_every == 0 || step + 1 == end;
      sys.step();
      ++step;
      if ((step - load_step0) % sample_every == 0 || step == end) {
        const HistoryRow r = row_now(V0);
        history.push_back(r);
        append_row(hist, r);
        track_peak(r);
        status();
      }
      if ((step - load_step0) % P.checkpoint_every == 0 && step < end) {
        hist.flush();
        save_checkpoint();
      }
    }
    hist.flush();
    if (step >= end) phase = Done;
  }

  void track_peak(const HistoryRow& r) {
    if (peak_frozen) return;
    if (!peak.valid || r.q_over_p0 > peak.q / P.p0) {
      peak.valid = true;
      peak.step = step;
      peak.strain = r.strain;
      peak.q = r.q_over_p0 * P.p0;
      for (int d = 0; d < 3; ++d) peak.servo_int[d] = servo_int[d];
      peak.sys = sys;
    } else if (r.q_over_p0 < (1 - P.peak_drop) * peak.q / P.p0 &&
               r.strain < peak.strain - P.peak_past) {
      peak_frozen = true;
      if (!quiet)
        std::cerr << "[" << Dim << "D] peak confirmed at strain " << peak.strain << ", q/p0 "
                  << peak.q / P.p0 << "\n";
    }
  }

  /// Re-run a small strain increment from a saved state and fill the StateIncrement.
  StateIncrement<Dim> measure(const char* label, const System<Dim>& start, std::int64_t step0,
                              const double* sint) {
    // a private run object continuing from the snapshot (same servo, same dynamics)
    Run<Dim> r(P, dir);
    r.quiet = true;
    r.sys = start;
    r.phase = Loading;
    r.step = step0;
    r.H0v = H0v;
    r.V0 = V0;
    r.dbar = dbar;
    for (int d = 0; d < 3; ++d) r.servo_int[d] = sint[d];
    StateIncrement<Dim> s;
    s.label = label;
    s.strain = r.strain();
    s.mean_diameter = dbar;
    s.p0 = P.p0;
    s.q_over_p0 = r.deviator() / P.p0;
    s.void_ratio = r.void_ratio();
    s.cell = start.H;
    const std::size_t n = start.size();
    const Mat<Dim> L = start.Hdot * start.H.inverse();
    s.x = start.x;
    s.radius = start.rad;
    s.velocity.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.velocity[i] = start.v[i] + L * start.x[i];
    s.spin = start.w;
    for (std::size_t i = 0; i < n; ++i)
      for (auto k = static_cast<std::size_t>(start.row[i]);
           k < static_cast<std::size_t>(start.row[i + 1]); ++k) {
        const Entry<Dim>& e = start.entries[k];
        if (!e.h.touching) continue;
        ContactRecord<Dim> c;
        c.i = static_cast<std::int32_t>(i);
        c.j = e.j;
        c.image = e.image().template cast<int>();
        const Vec<Dim> l = start.x[static_cast<std::size_t>(e.j)] + start.H * e.image() - start.x[i];
        const Vec<Dim> nn = l.normalized();
        const Vec<Dim>& fj = start.jside[static_cast<std::size_t>(e.slot)].f;
        c.force_n = fj.dot(nn) * nn;
        c.force_t = fj - c.force_n;
        c.sliding = e.h.sliding != 0;
        s.contacts.push_back(c);
      }
    const auto nsteps = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::llround(-P.d_eps / (P.strain_rate * dt))));
    s.du.assign(n, Vec<Dim>::Zero());
    s.dtheta.assign(n, Rot<Dim>::Zero());
    r.sys.acc_du = &s.du;
    r.sys.acc_rot = &s.dtheta;
    for (std::int64_t k = 0; k < nsteps; ++k) {
      r.set_rates();
      r.sys.step();
    }
    r.sys.acc_du = nullptr;
    r.sys.acc_rot = nullptr;
    s.d_cell = r.sys.H - start.H;
    // increment of the same (engineering) vertical strain as `strain`: d(H_vv)/H_vv,0, as the
    // paper's d(eps_22) (its steady-state rates are reproduced with it, not with dH/H)
    s.d_eps = s.d_cell(vert, vert) / H0v;
    return s;
  }

  /// Linear-regression slope of y against x over rows with strain <= from (late part).
  static double slope(const std::vector<HistoryRow>& h, double from, double HistoryRow::*y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
    for (const auto& r : h)
      if (r.strain <= from) {
        sx += r.strain; sy += r.*y; sxx += r.strain * r.strain; sxy += r.strain * (r.*y); m += 1;
      }
    if (m < 3) return 0;
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
  }
};

}  // namespace dem

namespace dem {

/// Counts of a measured state computed by the engine (for states.csv and consistency checks).
struct StateCounts {
  std::size_t contacts = 0, effective = 0, particles = 0;
};
template <int Dim>
StateCounts count_state(const StateIncrement<Dim>& s) {
  StateCounts c;
  c.particles = s.x.size();
  c.contacts = s.contacts.size();
  std::vector<int> z(s.x.size(), 0);
  for (const auto& k : s.contacts) {
    ++z[static_cast<std::size_t>(k.i)];
    ++z[static_cast<std::size_t>(k.j)];
  }
  for (int zi : z) c.effective += zi >= 2 ? 1 : 0;
  return c;
}

/// Outcome of a run in one dimension.
struct RunResult {
  bool finished = false;
  double ns_per_particle_step = 0;
  std::int64_t loading_steps_timed = 0;
  std::vector<std::string> state_lines;
};

/// Run (or resume) the whole protocol in one dimension, writing into dir.
template <int Dim>
RunResult run_dimension(const Params& P, const std::string& dir, std::ostream& table_os) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  Run<Dim> run(P, dir);
  RunResult res;
  const bool resumed = P.resume && fs::exists(run.checkpoint_path());
  if (resumed) {
    run.load_checkpoint();
    Run<Dim>::write_rows(dir + "/history.csv", run.history);
    std::cerr << "[" << Dim << "D] resumed from " << run.checkpoint_path() << " at step "
              << run.step << "\n";
  } else {
    if (P.resume) std::cerr << "[" << Dim << "D] no checkpoint in " << dir << ": starting anew\n";
    run.setup();
    run.save_checkpoint();
  }
  std::cerr << "[" << Dim << "D] " << run.sys.size() << (Dim == 2 ? " disks" : " spheres")
            << ", D-bar (sample mean diameter) " << run.dbar << ", dt " << run.dt
            << " (stability limit " << stability_limit(P, Dim) << "), loading steps "
            << run.load_steps << ", threads "
#ifdef _OPENMP
            << omp_get_max_threads()
#else
            << 1
#endif
            << "\n";
  if (run.phase == Run<Dim>::Compaction) {
    run.compact();
    std::cerr << "[" << Dim << "D] compacted at step " << run.step << ": p/p0 "
              << run.pressure() / P.p0 << ", void ratio " << run.void_ratio() << ", contacts "
              << run.sys.n_contacts << ", imbalance " << run.sys.force_imbalance() << "\n";
  }
  if (run.phase == Run<Dim>::Loading) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const std::int64_t s0 = run.step;
    run.load();
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    res.loading_steps_timed = run.step - s0;
    if (res.loading_steps_timed > 0) {
      res.ns_per_particle_step = el * 1e9 / static_cast<double>(res.loading_steps_timed) /
                                 static_cast<double>(run.sys.size());
      std::cerr << "[" << Dim << "D] loading: " << res.loading_steps_timed << " steps in " << el
                << " s = " << res.ns_per_particle_step << " ns/particle-step wall ("
                << cpu * 1e9 / static_cast<double>(res.loading_steps_timed) /
                       static_cast<double>(run.sys.size())
                << " CPU, all threads), " << run.sys.n_contacts << " contacts, "
                << run.sys.entries.size() << " list entries, " << run.sys.builds
                << " list builds so far\n";
    }
    if (run.phase != Run<Dim>::Done) {
      run.save_checkpoint();
      return res;  // stopped early (max_loading_steps)
    }
    run.save_checkpoint();
  }
  res.finished = true;
  if (P.no_analysis) return res;

  // steady state: the end of the run; stationarity reported over the last quarter of the strain
  const double late = 0.75 * P.final_strain;
  const double sq = Run<Dim>::slope(run.history, late, &HistoryRow::q_over_p0);
  const double sv = Run<Dim>::slope(run.history, late, &HistoryRow::vol_strain);
  std::cerr << "[" << Dim << "D] over strain <= " << late << ": d(q/p0)/d(strain) = " << sq
            << ", d(vol_strain)/d(strain) = " << sv << " (steady if both ~0)\n";

  Snap<Dim> steady;
  steady.valid = true;
  steady.step = run.step;
  steady.strain = run.strain();
  for (int d = 0; d < 3; ++d) steady.servo_int[d] = run.servo_int[d];
  steady.sys = run.sys;
  if (!run.peak.valid) run.peak = run.zero;
  if (!run.peak_frozen)
    std::cerr << "[" << Dim << "D] warning: no clear peak (q never dropped by "
              << P.peak_drop * 100 << "% below its maximum); using the maximum\n";

  std::ofstream sf(dir + "/states.csv", std::ios::trunc);
  sf << "label,step,strain,d_eps,q_over_p0,void_ratio,contacts,effective_particles,"
        "coordination_2M_over_N,effective_coordination_2M_over_Nbar,mean_diameter,"
        "q_slope_late,vol_slope_late\n";
#if DEM_HAVE_ANALYSIS
  std::vector<StateSummary> rows;
#endif
  const Snap<Dim>* snaps[3] = {&run.zero, &run.peak, &steady};
  const char* labels[3] = {"zero", "peak", "steady"};
  for (int k = 0; k < 3; ++k) {
    const StateIncrement<Dim> s =
        run.measure(labels[k], snaps[k]->sys, snaps[k]->step, snaps[k]->servo_int);
    const StateCounts c = count_state(s);
    std::ostringstream line;
    line << labels[k] << ',' << snaps[k]->step << ',' << std::setprecision(6) << s.strain << ','
         << s.d_eps << ',' << s.q_over_p0 << ',' << s.void_ratio << ',' << c.contacts << ','
         << c.effective << ',' << 2.0 * static_cast<double>(c.contacts) / static_cast<double>(c.particles)
         << ',' << (c.effective ? 2.0 * static_cast<double>(c.contacts) / static_cast<double>(c.effective) : 0.0)
         << ',' << s.mean_diameter << ',' << sq << ',' << sv;
    sf << line.str() << '\n';
    res.state_lines.push_back(line.str());
#if DEM_HAVE_ANALYSIS
    rows.push_back(analyse_state<Dim>(s, dir));
#endif
  }
#if DEM_HAVE_ANALYSIS
  write_tables(rows, Dim, dir, table_os);
#else
  table_os << "(analysis.hpp not available: states written to " << dir << "/states.csv)\n";
  for (const auto& l : res.state_lines) table_os << "  " << l << '\n';
#endif
  return res;
}

}  // namespace dem

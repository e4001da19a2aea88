#pragma once
// The test protocol of the driver (seed paper section 3): random placement -> frictionless
// isotropic compaction to p0 -> friction on -> vertical compression at constant strain rate
// with servo-controlled lateral stress p0. The zero and peak states are snapshotted as the run
// goes (the steady state is its end); each measured state is re-run over a small strain
// increment to get du and dtheta. All of the progress is checkpointed (the system's records:
// system_checkpoint.hpp; what a measured state takes from the system: measured_state.hpp).
#include "checkpoint.hpp"
#include "insitu.hpp"
#include "measured_state.hpp"
#include "params_derived.hpp"
#include "placement.hpp"
#include "report.hpp"
#include "servo.hpp"
#include "snapshot.hpp"
#include "system.hpp"
#include "system_checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace dem {

/// The contact law of a run's parameters: frictionless (mu = mu_r = mu_tw = 0) during the
/// compaction, the limits of the options during the loading (validate() checked them).
inline ContactLaw contact_law(const Params& P, bool loading) {
  ContactLaw law;
  law.kn = P.kn;
  law.kt = P.kt;
  law.gamma_n = P.gamma_n;
  law.gamma_t = P.gamma_t;
  law.kr = P.k_roll;
  law.gamma_r = P.gamma_roll;
  law.ktw = P.k_twist;
  law.gamma_tw = P.gamma_twist;
  law.mu = loading ? P.mu : 0.0;
  law.mu_r = loading ? P.mu_roll : 0.0;
  law.mu_tw = loading ? P.mu_twist : 0.0;
  using rollkin::HistoryTransport;
  law.transport = P.transport == "classical" ? HistoryTransport::classical
                  : P.transport == "project" ? HistoryTransport::project
                                             : HistoryTransport::exact;
  law.rolling = P.rolling_measure == "type1" ? rollkin::RollingSpringMeasure::type1
                                             : rollkin::RollingSpringMeasure::type3;
  law.twist_arm = P.twist_arm == "reff" ? rollkin::TwistArm::effective_radius
                                        : rollkin::TwistArm::contact_radius;
  return law;
}

/// The protocol in one dimension: its system, its progress, and the phases.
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
  /// servo_feedthrough at the last check of the compaction (derived from the state: not
  /// saved, recomputed when a checkpoint is read, which is written at a check)
  Vec<Dim> servo_feed = Vec<Dim>::Zero();
  Snap<Dim> zero, peak;
  bool peak_frozen = false;
  std::vector<HistoryRow> history, compaction;
  bool quiet = false;
  InSituSums insitu;  ///< the --measure-every-step probe's sums (not checkpointed)
  StatusLine status_line;

  Run(const Params& p, std::string out_dir) : P(p), dir(std::move(out_dir)) {
    dt = time_step(P, Dim);
    tc = contact_time(P, Dim);
    for (System<Dim>* s : {&sys, &zero.sys, &peak.sys}) set_shape(*s, P);  // before a checkpoint is read
  }

  std::string checkpoint_path() const { return dir + "/checkpoint.bin"; }
  /// Format tag: version plus the layouts of the raw records (same build/machine kind only).
  static std::string format_tag() {
    return "rollkin-dem-checkpoint-5 " + std::to_string(Dim) + " " +
           std::to_string(sizeof(Entry<Dim>)) + " " + std::to_string(sizeof(HistoryRow));
  }

  /// Placement and the system's parameters for the compaction.
  void setup() {
    place_random<Dim>(sys, P, placement_seed(P.seed, Dim));
    sys.law = contact_law(P, false);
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
  /// Largest gain x servo_feed of the compaction servo (the loop factor of the period-2 mode
  /// without the particles' own response).
  static constexpr double kServoLoop = 0.5;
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
        // elastic, frictionless: faster (4 k), capped where the rate of one step, through
        // the dashpots (servo_feed), would move the stress the next step reads by more than
        // kServoLoop of the error: the loop then rings with period 2 steps (the 300 spheroids
        // of docs/shapes-study.md did from 4 k x feed = 0.65; spheres and disks stay below
        // 0.26, where the cap does not act)
        const double g = std::min(4 * k, kServoLoop / std::max(servo_feed(d), 1e-300));
        rate(d) = std::clamp(g * e, -rmax, rmax);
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
  /// Continues from the checkpoint; throws (and changes nothing on disk) if it is not one of
  /// this build, is truncated or damaged, or was made with other physical parameters.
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
    if (phase == Compaction) servo_feed = servo_feedthrough(sys, P.p0);
  }

  // ---- status line ----
  /// What the status line shows now.
  Progress progress() const {
    Progress p;
    p.dim = Dim;
    p.compaction = phase == Compaction;
    p.step = step;
    p.p_over_p0 = pressure() / P.p0;
    p.void_ratio = void_ratio();
    p.strain = strain();
    p.q_over_p0 = deviator() / P.p0;
    p.coordination =
        2.0 * static_cast<double>(sys.n_contacts) / static_cast<double>(sys.size());
    p.imbalance = sys.force_imbalance();
    p.steps_left = load_step0 + load_steps - step;
    return p;
  }
  /// A status line if P.status_every seconds have passed since the last one (or if forced).
  void status(bool force = false) {
    if (quiet || !(force || status_line.due(P.status_every))) return;
    status_line.print(progress());
  }

  // ---- phases ----
  /// Frictionless compaction until the stress is p0 (all axes) and the packing is in balance.
  void compact() {
    const std::int64_t check = 200;
    while (phase == Compaction) {
      set_rates();
      sys.diag = (step + 1) % check == 0;
      sys.step();
      ++step;
      if (step % check == 0) {
        servo_feed = servo_feedthrough(sys, P.p0);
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

  /// Friction on, velocities zeroed, the zero state snapshotted, the loading's history begun.
  void start_loading() {
    write_history_csv(dir + "/compaction.csv", compaction);
    sys.Hdot.setZero();
    sys.spatial_sort();
    sys.law = contact_law(P, true);
    sys.drag = P.loading_drag / tc;
    for (auto& wv : sys.v) wv.setZero();
    for (auto& wv : sys.w) wv.setZero();
    for (auto& lv : sys.Lmom) lv.setZero();  // ellipsoids: their spins are L's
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
    write_history_csv(dir + "/history.csv", history);
    save_checkpoint();
  }

  /// Vertical compression to the final strain (or P.max_loading_steps), history appended.
  void load() {
    std::ofstream hist(dir + "/history.csv", std::ios::app);
    const std::int64_t end = load_step0 + load_steps;
    const std::int64_t stop =
        P.max_loading_steps >= 0 ? std::min(end, load_step0 + P.max_loading_steps) : end;
    while (phase == Loading && step < stop) {
      set_rates();
      sys.diag = (step + 1 - load_step0) % sample_every == 0 || step + 1 == end;
      sys.step();
      if (P.measure_every_step) probe_every_contact(sys, insitu);
      ++step;
      if ((step - load_step0) % sample_every == 0 || step == end) {
        const HistoryRow r = row_now(V0);
        history.push_back(r);
        append_history_row(hist, r);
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

  /// Keeps the state of the largest q until the peak is confirmed (q fell peak_drop below it,
  /// peak_past of strain later).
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

  /// Re-runs a small strain increment from a saved state (same servo, same dynamics, in a
  /// private Run: this one is not disturbed) and returns the measured state.
  StateIncrement<Dim> measure(const char* label, const System<Dim>& start, std::int64_t step0,
                              const double* sint) const {
    Run<Dim> r(P, dir);
    r.quiet = true;
    r.sys = start;
    r.phase = Loading;
    r.step = step0;
    r.H0v = H0v;
    r.V0 = V0;
    r.dbar = dbar;
    for (int d = 0; d < 3; ++d) r.servo_int[d] = sint[d];
    StateIncrement<Dim> s = r.state_now(label);
    const auto nsteps = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::llround(-P.d_eps / (P.strain_rate * dt))));
    s.du.assign(start.size(), Vec<Dim>::Zero());
    s.dtheta.assign(start.size(), Rot<Dim>::Zero());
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

 private:
  /// The current state as the start of a measured increment (no increments yet).
  StateIncrement<Dim> state_now(const char* label) const {
    StateIncrement<Dim> s;
    s.label = label;
    s.strain = strain();
    s.mean_diameter = dbar;
    s.p0 = P.p0;
    s.q_over_p0 = deviator() / P.p0;
    s.void_ratio = void_ratio();
    set_state_geometry(s, sys);
    const Mat<Dim> L = sys.Hdot * sys.H.inverse();
    s.velocity.resize(sys.size());
    for (std::size_t i = 0; i < sys.size(); ++i) s.velocity[i] = sys.v[i] + L * sys.x[i];
    s.spin = sys.w;
    return s;
  }
};

}  // namespace dem

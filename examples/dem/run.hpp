#pragma once
// The driver's whole job in one dimension: start (or resume) the protocol, compact, load (timed),
// then measure the zero, peak and steady states and write their analysis and the tables.
#include "analysis.hpp"
#include "measure.hpp"
#include "params_derived.hpp"
#include "protocol.hpp"
#include "report.hpp"
#include "snapshot.hpp"
#include "table.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dem {

/// Outcome of a run in one dimension.
struct RunResult {
  bool finished = false;                ///< the loading reached the final strain
  double ns_per_particle_step = 0;      ///< wall time of the loading steps of this call
  std::int64_t loading_steps_timed = 0;
};

namespace detail {

/// Resumes from the checkpoint of a --resume run (if there is one) or places the particles;
/// then says what is being run.
template <int Dim>
void start_or_resume(Run<Dim>& run) {
  const Params& P = run.P;
  if (P.resume && std::filesystem::exists(run.checkpoint_path())) {
    run.load_checkpoint();
    write_history_csv(run.dir + "/history.csv", run.history);
    std::cerr << "[" << Dim << "D] resumed from " << run.checkpoint_path() << " at step "
              << run.step << "\n";
  } else {
    if (P.resume)
      std::cerr << "[" << Dim << "D] no checkpoint in " << run.dir << ": starting anew\n";
    run.setup();
    run.save_checkpoint();
  }
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
#else
  const int threads = 1;
#endif
  std::cerr << "[" << Dim << "D] " << run.sys.size()
            << (run.sys.ovals      ? " ovals"
                : run.sys.ellipses ? (Dim == 2 ? " ellipses" : " ellipsoids")
                : Dim == 2       ? " disks"
                                 : " spheres")
            << (run.sys.ellipses ? ", mean bounding diameter (2 x the largest semi-axis) "
                                 : ", D-bar (sample mean diameter) ")
            << run.dbar << ", dt " << run.dt
            << " (stability limit " << stability_limit(P, Dim) << "), loading steps "
            << run.load_steps << ", threads " << threads << "\n";
}

/// Loads (to the end or to P.max_loading_steps), timing the loading steps; checkpoints after.
template <int Dim>
void timed_loading(Run<Dim>& run, RunResult& res) {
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
              << " CPU, all threads), " << run.sys.n_contacts
              << " contacts, " << run.sys.list.entries.size() << " list entries, "
              << run.sys.list.builds << " list builds so far\n";
    const InSituSums& m = run.insitu;
    if (m.steps > 0)
      std::cerr << "[" << Dim << "D] in-situ: " << m.measured << " decompositions ("
                << m.failed << " not ok, checksum " << m.sum_abs << ") in " << m.seconds
                << " s of the " << el << " s = " << 100 * m.seconds / el
                << " % of the loading; the steps alone: " << 100 * m.seconds / (el - m.seconds)
                << " % added\n";
  }
  run.save_checkpoint();
}

/// Measures the zero, peak and steady states of a finished run: states.csv, the per-state
/// analysis files and the tables (printed to table_os).
template <int Dim>
void measure_states(Run<Dim>& run, std::ostream& table_os) {
  const Params& P = run.P;
  // steady state: the end of the run; stationarity reported over the last quarter of the strain
  const double late = 0.75 * P.final_strain;
  const double sq = late_slope(run.history, late, &HistoryRow::q_over_p0);
  const double sv = late_slope(run.history, late, &HistoryRow::vol_strain);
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

  std::ofstream sf(run.dir + "/states.csv", std::ios::trunc);
  sf << kStatesCsvHeader;
  std::vector<StateSummary> rows;
  const Snap<Dim>* snaps[3] = {&run.zero, &run.peak, &steady};
  const char* labels[3] = {"zero", "peak", "steady"};
  for (int k = 0; k < 3; ++k) {
    const StateIncrement<Dim> s =
        run.measure(labels[k], snaps[k]->sys, snaps[k]->step, snaps[k]->servo_int);
    sf << states_csv_line(s, snaps[k]->step, fabric(s.x.size(), s.contacts), sq, sv) << '\n';
    rows.push_back(analyse_state<Dim>(s, run.dir));
  }
  TableOptions topt;
  if (run.sys.ellipses) {  // the paper's disk values beside, for comparison
    std::ostringstream a;
    a << P.aspect;
    topt.title = Dim == 2 ? "Table 1 layout (2D biaxial compression, " +
                                std::string(run.sys.ovals ? "four-arc ovals" : "ellipses") +
                                " of aspect " + a.str() + ")"
          : P.axes.empty() ? "Table 2 layout (3D triaxial compression, spheroids of aspect " + a.str() + ")"
                           : "Table 2 layout (3D triaxial compression, ellipsoids of axes " + P.axes + ")";
  }
  write_tables(rows, Dim, run.dir, table_os, topt);
}

}  // namespace detail

/// Runs (or resumes) the whole protocol in one dimension, writing into dir and printing the
/// tables to table_os.
template <int Dim>
RunResult run_dimension(const Params& P, const std::string& dir, std::ostream& table_os) {
  std::filesystem::create_directories(dir);
  Run<Dim> run(P, dir);
  RunResult res;
  detail::start_or_resume(run);
  if (run.phase == Run<Dim>::Compaction) {
    run.compact();
    std::cerr << "[" << Dim << "D] compacted at step " << run.step << ": p/p0 "
              << run.pressure() / P.p0 << ", void ratio " << run.void_ratio() << ", contacts "
              << run.sys.n_contacts << ", imbalance " << run.sys.force_imbalance() << "\n";
  }
  if (run.phase == Run<Dim>::Loading) {
    detail::timed_loading(run, res);
    if (run.phase != Run<Dim>::Done) return res;  // stopped early (max_loading_steps)
  }
  res.finished = true;
  if (!P.no_analysis)
    detail::measure_states(run, table_os);
  return res;
}

}  // namespace dem

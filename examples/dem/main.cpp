// rollkin example DEM driver: biaxial (disks) and triaxial (spheres) compression of periodic
// packings, reproducing Kuhn & Bagi's rolling study (seed paper section 3). See docs/driver.md.
#include "params_validate.hpp"
#include "run.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

/// Options override the preset only when given (on the command line or in the config file).
struct Overrides {
  std::vector<std::pair<CLI::Option*, std::function<void(dem::Params&)>>> list;
  dem::Params user;
  template <class T>
  void add(CLI::App& app, const std::string& name, T dem::Params::*m, const std::string& help) {
    CLI::Option* o = app.add_option(name, user.*m, help);
    list.emplace_back(o, [this, m](dem::Params& p) { p.*m = user.*m; });
  }
  void flag(CLI::App& app, const std::string& name, bool dem::Params::*m, const std::string& help) {
    CLI::Option* o = app.add_flag(name, user.*m, help);
    list.emplace_back(o, [this, m](dem::Params& p) { p.*m = user.*m; });
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rollkin example DEM driver: compaction + biaxial/triaxial compression, rolling "
               "statistics at the zero, peak and steady states"};
  std::string preset = "quick";
  app.add_option("--preset", preset, "quick (default: 2D + 3D, a few minutes), seed-2d, seed-3d, tiny");
  app.set_config("--config", "", "read options from an INI/TOML file (key = value)");
  Overrides ov;
  using P = dem::Params;
  ov.add(app, "--dim", &P::dim, "2, 3, or 0 for both");
  ov.add(app, "--n2", &P::n2, "number of disks");
  ov.add(app, "--n3", &P::n3, "number of spheres");
  ov.add(app, "--seed", &P::seed, "random seed");
  ov.add(app, "--kn", &P::kn, "normal stiffness");
  ov.add(app, "--kt", &P::kt, "tangential stiffness");
  ov.add(app, "--mu", &P::mu, "friction coefficient during loading");
  ov.add(app, "--gamma-n", &P::gamma_n, "normal contact damping (force = gamma_n m_eff v_n)");
  ov.add(app, "--gamma-t", &P::gamma_t, "tangential contact damping");
  ov.add(app, "--mu-roll", &P::mu_roll,
         "rolling friction during loading: the rolling moment is capped at mu_roll F_n R* (0: off)");
  ov.add(app, "--k-roll", &P::k_roll, "rolling spring stiffness (force/length, as kt; the moment is R* n x f_roll); 0: off");
  ov.add(app, "--gamma-roll", &P::gamma_roll, "rolling dashpot: force = gamma-roll m_eff v_roll (1/time, as gamma-t)");
  ov.add(app, "--mu-twist", &P::mu_twist,
         "twisting friction during loading: the twisting moment is capped at mu_twist F_n a (0: off)");
  ov.add(app, "--k-twist", &P::k_twist, "twisting spring stiffness (moment per radian); 3D only");
  ov.add(app, "--gamma-twist", &P::gamma_twist, "twisting dashpot: moment = gamma-twist m_eff dtheta_twist/dt (length^2/time)");
  ov.add(app, "--rolling-measure", &P::rolling_measure,
         "rolling spring increment: type3 (objective, eq. (11)) or type1 (R* dtheta_rel x n, LAMMPS-like)");
  ov.add(app, "--transport", &P::transport,
         "history transport over a step: exact (objective), classical (2nd order) or project (LAMMPS)");
  ov.add(app, "--twist-arm", &P::twist_arm, "arm a of the twisting limit: contact (contact radius) or reff (R*)");
  ov.add(app, "--density", &P::density, "particle density");
  ov.add(app, "--shape", &P::shape,
         "particle shape: disk (default; spheres in 3D), ellipse or oval (2D, four-arc ovals) or "
         "ellipsoid (3D, prolate spheroids) (docs/shapes.md)");
  ov.add(app, "--aspect", &P::aspect,
         "ellipses, ovals, spheroids: aspect ratio a/b in [1, 3] (the disk's area, the sphere's "
         "volume)");
  ov.add(app, "--axes", &P::axes,
         "triaxial ellipsoids: semi-axes in proportion a:b:c (e.g. 2:1.5:1; largest/smallest <= 3; "
         "the sphere's volume), instead of --aspect");
  app.get_option("--axes")->excludes(app.get_option("--aspect"));
  ov.add(app, "--p0", &P::p0, "confining pressure");
  ov.add(app, "--d2-min", &P::d2_min, "smallest disk diameter / nominal mean");
  ov.add(app, "--d2-max", &P::d2_max, "largest disk diameter / nominal mean");
  ov.add(app, "--d3-min", &P::d3_min, "smallest sphere diameter / nominal mean");
  ov.add(app, "--d3-max", &P::d3_max, "largest sphere diameter / nominal mean");
  ov.add(app, "--dt", &P::dt, "time step (0: dt-factor x stability limit)");
  ov.add(app, "--dt-factor", &P::dt_factor, "time step as a fraction of the stability limit");
  ov.add(app, "--skin", &P::skin, "Verlet skin");
  ov.add(app, "--phi0-2", &P::phi0_2, "solid fraction of the random placement (2D)");
  ov.add(app, "--phi0-3", &P::phi0_3, "solid fraction of the random placement (3D)");
  ov.add(app, "--compaction-rate", &P::compaction_rate, "max compaction strain rate x t_c");
  ov.add(app, "--compaction-drag", &P::compaction_drag, "global damping x t_c during compaction");
  ov.add(app, "--compaction-tol-p", &P::compaction_tol_p, "stress tolerance ending the compaction");
  ov.add(app, "--compaction-tol-imb", &P::compaction_tol_imb, "force imbalance ending the compaction");
  ov.add(app, "--compaction-max-steps", &P::compaction_max_steps, "step limit of the compaction");
  ov.add(app, "--strain-rate", &P::strain_rate, "vertical engineering strain rate (1/time)");
  ov.add(app, "--final-strain", &P::final_strain, "final vertical engineering strain (< 0)");
  ov.add(app, "--loading-drag", &P::loading_drag, "global damping x t_c during loading");
  ov.add(app, "--servo-gain", &P::servo_gain, "servo gain per step (relative to the elastic modulus kn/(p0 D^(d-2)))");
  ov.add(app, "--servo-ti", &P::servo_ti, "lateral servo integral time in steps (0: off)");
  ov.add(app, "--servo-max-rate", &P::servo_max_rate, "max lateral rate / strain rate");
  ov.add(app, "--d-eps", &P::d_eps, "vertical strain increment at the measured states (< 0)");
  ov.add(app, "--peak-drop", &P::peak_drop, "relative drop of q confirming the peak");
  ov.add(app, "--peak-past", &P::peak_past, "strain past the maximum confirming the peak");
  ov.add(app, "--out,-o", &P::out, "output folder (gets 2d/ and 3d/ subfolders)");
  ov.add(app, "--history-points", &P::history_points, "rows of history.csv");
  ov.add(app, "--checkpoint-every", &P::checkpoint_every, "steps between checkpoints");
  ov.add(app, "--status-every", &P::status_every, "seconds between status lines");
  ov.add(app, "--threads", &P::threads,
         "OpenMP threads (0: the idle cores); results are the same for any count");
  ov.add(app, "--max-loading-steps", &P::max_loading_steps, "stop the loading after N steps (benchmark)");
  ov.flag(app, "--resume", &P::resume, "continue from the last checkpoint in the output folder");
  ov.flag(app, "--no-analysis", &P::no_analysis, "skip the measured states");
  ov.flag(app, "--measure-every-step", &P::measure_every_step,
          "decompose every contact after every loading step (in-situ cost; outputs unchanged)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  dem::Params p;
  try {
    dem::apply_preset(preset, p);
    for (auto& [opt, apply] : ov.list)
      if (opt->count() > 0) apply(p);
    dem::validate(p);
  } catch (const dem::ParameterError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
#ifdef _OPENMP
  if (p.threads > 0) {
    omp_set_num_threads(p.threads);
  } else {
    // auto: the idle cores (results do not depend on the thread count, and OpenMP barriers
    // on an oversubscribed machine cost far more than they gain)
    const int procs = omp_get_num_procs();
    double load = 0;
    std::ifstream la("/proc/loadavg");
    if (!(la >> load)) load = 0;
    const int idle = static_cast<int>(std::floor(static_cast<double>(procs) - load + 0.5));
    omp_set_num_threads(std::clamp(idle, 1, procs));
  }
#else
  if (p.threads > 1) std::cerr << "note: built without OpenMP, running on 1 thread\n";
#endif
  try {
    const bool both = p.dim == 0;
    if (both || p.dim == 2) dem::run_dimension<2>(p, p.out + "/2d", std::cout);
    if (both || p.dim == 3) dem::run_dimension<3>(p, p.out + "/3d", std::cout);
  } catch (const dem::ParameterError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

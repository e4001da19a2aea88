// The objectivity audit of docs/objectivity-audit.md: every peer model's history update
// (tests/audit/peer_models.hpp) through rollkin's trajectory checker, printed as the page's
// Markdown table; `--csv FILE` also writes the defects per time step and per step for the figure
// (docs/figures/make_objectivity_figure.py). Build and run from the repository root:
//
//   g++ -std=c++17 -O2 -I include -I tests -isystem /usr/include/eigen3
//       tests/audit/objectivity_audit.cpp -o /tmp/objectivity_audit    (one line)
//   /tmp/objectivity_audit --csv docs/figures/objectivity_audit.csv
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "audit/any_model.hpp"
#include "audit/law_models.hpp"
#include "audit/peer_models.hpp"

namespace {
namespace rt = rollkin::check;
using audit::Frame;
using audit::Inc;

struct Row {
  const char* model;
  const char* update;
};

std::ofstream csv;

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", v);
  return b;
}

// One function for every model (audit::erase): compiled once.
void row(const Row& r, const audit::AnyModel& coded, const audit::AnyModel& alone) {
  const rt::TrajectoryOptions o;  // 100 steps over T = 1 at the coarsest dt, 3 halvings, observer 3x
  const auto a = rt::trajectory_check(coded, o);
  const auto b = rt::trajectory_check(alone, o);
  const auto& w = a.worst();
  // the fitted order: the lowest over the trajectories that are not exact (for a non-objective
  // model, that of its worst trajectory)
  const auto order = [](const rt::TrajectoryReport& x) {
    if (x.verdict == rt::ObjectivityVerdict::exact) return std::string("–");
    char buf[32];
    double v = x.verdict == rt::ObjectivityVerdict::not_objective ? x.worst().order : x.order;
    if (std::fabs(v) < 0.005) v = 0.0;  // no "-0.00"
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return std::string(buf);
  };
  std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", r.model, r.update,
              g3(w.defect.front()).c_str(), g3(w.defect.back()).c_str(), w.trajectory.c_str(),
              order(a).c_str(), rt::name(a.verdict), g3(b.worst().defect.front()).c_str(),
              order(b).c_str(), rt::name(b.verdict));
  if (csv) {
    for (std::size_t i = 0; i < w.dt.size(); ++i)
      csv << "dt,\"" << r.model << "\"," << w.dt[i] << ',' << w.defect[i] << '\n';
    for (const auto& res : a.results)
      if (res.trajectory == "spheres, mixed")
        for (std::size_t k = 0; k < res.per_step.size(); ++k)
          csv << "step,\"" << r.model << "\"," << k + 1 << ',' << res.per_step[k] << '\n';
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--csv") == 0) {
    csv.open(argv[2]);
    csv << "kind,model,x,defect\n";
  }
  std::printf("| model | what its update does | defect, dt = T/100 | defect, dt = T/800 | worst trajectory | "
              "order | verdict | update alone: defect, dt = T/100 | update alone: order | update alone: verdict |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  row({"control: never rotated", "adds objective increments to a vector that is never turned"},
      audit::erase(audit::NeverRotated<Inc::coded>{}), audit::erase(audit::NeverRotated<Inc::exact>{}));
  row({"LAMMPS `gran/hooke/history`", "shear += vtr dt (vtr with the radii, not the lever arms), then projected onto the new tangent plane"},
      audit::erase(audit::LammpsHookeHistory<Inc::coded>{}), audit::erase(audit::LammpsHookeHistory<Inc::exact>{}));
  row({"LAMMPS `pair granular` (`linear_history`, `rolling sds`, `twisting marshall`)",
       "tangential and rolling histories projected and rescaled to their old length, then += vtr dt (radii), vrl dt; "
       "twist scalar += (relrot·n) dt"},
      audit::erase(audit::LammpsGranular<Inc::coded>{}), audit::erase(audit::LammpsGranular<Inc::exact>{}));
  row({"LIGGGHTS `rolling_friction epsd2` (`epsd`, `epsd3` alike)", "torque += kr (relative spin, tangential part) dt; never rotated"},
      audit::erase(audit::LiggghtsEpsd2<Inc::coded>{}), audit::erase(audit::LiggghtsEpsd2<Inc::exact>{}));
  row({"YADE `ScGeom::rotate` (shear force; incremental bending and twist moments)",
       "x −= x × (n_old × n); x −= x × (½ dt (ω1+ω2)·n_old n_old); then incremented"},
      audit::erase(audit::YadeIncremental<Inc::coded>{}), audit::erase(audit::YadeIncremental<Inc::exact>{}));
  row({"YADE `ScGeom6D` bending and twist (total form)",
       "relative orientation since first contact, q1 q1₀* q2₀ q2*, split along the current n"},
      audit::erase(audit::YadeTotal{}), audit::erase(audit::YadeTotal{}));
  row({"Luding rolling spring (MercuryDPM `FrictionInteraction`)",
       "spring += (2 Reff relrot × n − (spring·v_rel/d) n) dt: follows the tilt of n to first order, never the spin about n"},
      audit::erase(audit::MercuryRolling<Inc::coded>{}), audit::erase(audit::MercuryRolling<Inc::exact>{}));
  row({"example driver's earlier law (b3aecdb)",
       "Cayley rotation by ½(n_old × n + ½ dt (ωi+ωj)·n n), normal part dropped, then += vt dt"},
      audit::erase(audit::DriverCayley<Inc::coded>{}), audit::erase(audit::DriverCayley<Inc::exact>{}));
  row({"rollkin `frame_rotation(n_old, n, frame_spin)`",
       "least rotation n_old → n, then the mean spin about the mid-step normal (all three springs)"},
      audit::erase(audit::Rollkin<Inc::coded, Frame::spin>{}), audit::erase(audit::Rollkin<Inc::exact, Frame::spin>{}));
  row({"rollkin `frame_rotation(n_old, n, dθ^p, dθ^q)` + `finite_deformation`, `relative_rotation_increment`",
       "geodesic mean of the bodies' step rotations, then onto n; exact finite-step increments"},
      audit::erase(audit::Rollkin<Inc::exact, Frame::step>{}), audit::erase(audit::Rollkin<Inc::exact, Frame::step>{}));
  row({"LAMMPS's `vtr` (radii) with rollkin's exact transport (tangential spring)",
       "rollkin's step-rotation frame, incremented by LAMMPS's vtr dt: isolates the sliding rate"},
      audit::erase(audit::ExactTransportLammpsRate<true>{}), audit::erase(audit::Rollkin<Inc::exact, Frame::step>{}));
  using H = rollkin::HistoryTransport;
  row({"rollkin law `spring_update`, `HistoryTransport::exact`",
       "springs carried by the step-rotation frame; increments eq. (1) at the end of the step, Type 3 rolling, eq. (6) twist"},
      audit::erase(audit::RollkinLaw<H::exact>{}), audit::erase(audit::RollkinLaw<H::exact>{}));
  row({"rollkin law `spring_update`, `HistoryTransport::classical`",
       "least rotation n_old → n, then the mean spin (`frame_spin`); the same increments"},
      audit::erase(audit::RollkinLaw<H::classical>{}), audit::erase(audit::RollkinLaw<H::classical>{}));
  row({"rollkin law `spring_update`, `HistoryTransport::project`, Type 1 rolling",
       "LAMMPS `pair granular`'s project and rescale; rates with the lever arms, R_eff (dθ^rel × n) rolling"},
      audit::erase(audit::RollkinLaw<H::project, rollkin::RollingSpringMeasure::type1>{}),
      audit::erase(audit::RollkinLaw<H::project, rollkin::RollingSpringMeasure::type1>{}));
  return 0;
}

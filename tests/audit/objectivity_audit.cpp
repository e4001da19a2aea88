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

template <class Coded, class Alone>
void row(const Row& r, const Coded& coded, const Alone& alone) {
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
      audit::NeverRotated<Inc::rate>{}, audit::NeverRotated<Inc::exact>{});
  row({"LAMMPS `gran/hooke/history`", "shear += vtr dt, then projected onto the new tangent plane"},
      audit::LammpsHookeHistory<Inc::rate>{}, audit::LammpsHookeHistory<Inc::exact>{});
  row({"LAMMPS `pair granular` (`linear_history`, `rolling sds`, `twisting marshall`)",
       "tangential and rolling histories projected and rescaled to their old length, then += vtr dt, vrl dt; "
       "twist scalar += (relrot·n) dt"},
      audit::LammpsGranular<Inc::rate>{}, audit::LammpsGranular<Inc::exact>{});
  row({"LIGGGHTS `rolling_friction epsd2`", "torque += kr (relative spin, tangential part) dt; never rotated"},
      audit::LiggghtsEpsd2<Inc::rate>{}, audit::LiggghtsEpsd2<Inc::exact>{});
  row({"YADE `ScGeom::rotate` (shear force; incremental bending and twist moments)",
       "x −= x × (n_old × n); x −= x × (½ dt (ω1+ω2)·n_old n_old); then incremented"},
      audit::YadeIncremental<Inc::rate>{}, audit::YadeIncremental<Inc::exact>{});
  row({"YADE `ScGeom6D` bending and twist (total form)",
       "relative orientation since first contact, q1 q1₀* q2₀ q2*, split along the current n"},
      audit::YadeTotal{}, audit::YadeTotal{});
  row({"Luding rolling velocity, unprojected spring", "spring += Reff (relrot × n) dt; never projected or turned"},
      audit::LudingUnprojected<Inc::rate>{}, audit::LudingUnprojected<Inc::exact>{});
  row({"example driver (`contact_law.hpp`)",
       "Cayley rotation by ½(n_old × n + ½ dt (ωi+ωj)·n n), normal part dropped, then += vt dt"},
      audit::DriverCayley<Inc::rate>{}, audit::DriverCayley<Inc::exact>{});
  row({"rollkin `frame_rotation(n_old, n, frame_spin)`",
       "least rotation n_old → n, then the mean spin about the mid-step normal (all three springs)"},
      audit::Rollkin<Inc::rate, Frame::spin>{}, audit::Rollkin<Inc::exact, Frame::spin>{});
  row({"rollkin `frame_rotation(n_old, n, dθ^p, dθ^q)` + `finite_deformation`, `relative_rotation_increment`",
       "geodesic mean of the bodies' step rotations, then onto n; exact finite-step increments"},
      audit::Rollkin<Inc::exact, Frame::step>{}, audit::Rollkin<Inc::exact, Frame::step>{});
  return 0;
}

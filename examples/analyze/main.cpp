// rollkin-analyze: rollkin's per-contact measures, mode coordinates and statistics from LAMMPS
// text dumps (or the generic CSV pair), written as the driver writes its measured states:
// contacts_<label>.csv, particles_<label>.csv/.vtp, contacts_<label>.vtp, state_<label>.json,
// states.pvd, table.csv, table.md, and the table on stdout. See docs/lammps.md.
//
// Every input is read and checked before anything is written; each file is written atomically.
#include "build_state.hpp"
#include "particles.hpp"

#include "analysis.hpp"  // examples/dem: the driver's analysis (measure.hpp, tables, VTK)
#include "table.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Options {
  std::string out;
  std::string dim = "auto";
  double strain_rate = 1;
  double mean_diameter = 0;
  std::vector<double> box_rate, cell_rate;
  std::string velocities = "full";
  double dt = 0;
  bool no_modes = false;
  bool quiet = false;
  int precision = 17;  // significant digits of the output CSVs
  // lammps
  std::string atoms, contacts, atoms2;
  std::vector<std::int64_t> steps;
  std::optional<std::int64_t> step2;
  std::vector<std::string> pair_columns, force_columns;
  // csv
  std::string particles, particles2, csv_contacts, label = "csv";
  std::vector<double> box, tilt, cell;
  std::string periodic;
};

/// A 3 × 3 matrix from 9 numbers, row by row.
Eigen::Matrix3d row_major(const std::vector<double>& v) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = v[static_cast<std::size_t>(3 * r + c)];
  return m;
}

std::string json_str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string json_num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Ḣ from 3 numbers (xx yy zz) or 6 (xx yy zz yz xz xy, LAMMPS's h_rate order).
Eigen::Matrix3d box_rate_matrix(const std::vector<double>& r) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  if (r.empty()) return m;
  if (r.size() != 3 && r.size() != 6)
    throw CLI::ValidationError("--box-rate", "takes 3 numbers (xx yy zz) or 6 (xx yy zz yz xz xy)");
  m(0, 0) = r[0];
  m(1, 1) = r[1];
  m(2, 2) = r[2];
  if (r.size() == 6) {
    m(1, 2) = r[3];
    m(0, 2) = r[4];
    m(0, 1) = r[5];
  }
  return m;
}

analyze::Box csv_box(const Options& o) {
  analyze::Box b;
  if (!o.cell.empty()) {  // a general cell (YADE's O.cell.hSize), origin 0
    if (!o.box.empty() || !o.tilt.empty()) throw CLI::ValidationError("--cell", "replaces --box and --tilt");
    b.known = true;
    b.H = row_major(o.cell);
    b.triclinic = true;
    if (!(b.H.determinant() > 0))
      throw CLI::ValidationError("--cell", "the cell vectors (columns) must be right-handed and independent");
    for (char c : o.periodic) {
      if (c < 'x' || c > 'z') throw CLI::ValidationError("--periodic", "takes axes among x, y, z");
      b.periodic[static_cast<std::size_t>(c - 'x')] = true;
    }
    return b;
  }
  if (o.box.empty()) {
    if (!o.periodic.empty()) throw CLI::ValidationError("--periodic", "needs --box");
    return b;
  }
  if (o.box.size() != 4 && o.box.size() != 6)
    throw CLI::ValidationError("--box", "takes xlo xhi ylo yhi [zlo zhi]");
  b.known = true;
  const double zlo = o.box.size() == 6 ? o.box[4] : -0.5, zhi = o.box.size() == 6 ? o.box[5] : 0.5;
  b.lo = Eigen::Vector3d(o.box[0], o.box[2], zlo);
  b.H = Eigen::Vector3d(o.box[1] - o.box[0], o.box[3] - o.box[2], zhi - zlo).asDiagonal();
  if (!o.tilt.empty()) {
    if (o.tilt.size() != 3) throw CLI::ValidationError("--tilt", "takes xy xz yz");
    b.H(0, 1) = o.tilt[0];
    b.H(0, 2) = o.tilt[1];
    b.H(1, 2) = o.tilt[2];
    b.triclinic = true;
  }
  for (int a = 0; a < 3; ++a)
    if (!(b.H(a, a) > 0)) throw CLI::ValidationError("--box", "every hi must exceed its lo");
  for (char c : o.periodic) {
    if (c < 'x' || c > 'z') throw CLI::ValidationError("--periodic", "takes axes among x, y, z");
    b.periodic[static_cast<std::size_t>(c - 'x')] = true;
  }
  return b;
}

/// One state to analyse: its input and its label.
struct Job {
  analyze::Particles atoms;
  std::unique_ptr<analyze::Particles> atoms2;
  analyze::Pairs pairs;
  std::string label;
};

template <int Dim>
int run(const Options& o, std::vector<Job>& jobs) {
  analyze::Conventions conv;
  conv.velocities =
      o.velocities == "fluctuating" ? analyze::Velocities::fluctuating : analyze::Velocities::full;
  if (!o.cell_rate.empty() && !o.box_rate.empty())
    throw CLI::ValidationError("--cell-rate", "replaces --box-rate");
  conv.box_rate = o.cell_rate.empty() ? box_rate_matrix(o.box_rate) : row_major(o.cell_rate);
  conv.strain_rate = o.strain_rate;
  conv.mean_diameter = o.mean_diameter;
  conv.dt = o.dt;

  // Everything is read and built first: bad input stops before any file is written.
  std::vector<analyze::BuiltState<Dim>> built;
  for (Job& j : jobs) built.push_back(analyze::build_state<Dim>(j.atoms, j.atoms2.get(), j.pairs, conv));

  std::vector<dem::StateSummary> rows;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    analyze::BuiltState<Dim>& b = built[k];
    b.state.label = j.label.c_str();
    dem::AnalysisOptions opt;
    opt.measure.modes = !o.no_modes;
    opt.digits = o.precision;
    opt.ids = b.ids;
    opt.pvd_time = b.time;
    const bool incr = b.increments;
    std::ostringstream rate;
    rate << "[" << json_num(conv.box_rate(0, 0)) << ", " << json_num(conv.box_rate(1, 1)) << ", "
         << json_num(conv.box_rate(2, 2)) << ", " << json_num(conv.box_rate(1, 2)) << ", "
         << json_num(conv.box_rate(0, 2)) << ", " << json_num(conv.box_rate(0, 1)) << "]";
    std::ostringstream cell_rate;  // all 9, row by row (a general --cell-rate)
    for (int e = 0; e < 9; ++e) cell_rate << (e ? ", " : "[") << json_num(conv.box_rate(e / 3, e % 3));
    cell_rate << "]";
    opt.json = {
        {"source", "{\"atoms\": " + json_str(j.atoms.file) + ", \"contacts\": " +
                       json_str(j.pairs.file) +
                       (j.atoms2 ? ", \"atoms2\": " + json_str(j.atoms2->file) : std::string()) +
                       "}"},
        {"step", std::to_string(j.atoms.step)},
        {"p", json_str(j.pairs.p_rule)},
        {"measures", json_str(incr ? "increments over the two snapshots (geometry of the first)"
                                   : "rates (velocities of one snapshot)")},
        {"velocities",
         json_str(incr ? "not used (increments from the unwrapped positions)"
                  : conv.velocities == analyze::Velocities::fluctuating
                      ? "fluctuating: each centre moves at v + L x, L = Hdot H^-1 (dl/dt = dv + L l)"
                      : "full: v as dumped; an image shifted by H m moves at v + Hdot m")},
        {"box_rate", incr ? std::string("null") : rate.str()},
        {"cell_rate", incr ? std::string("null") : cell_rate.str()},
        {"normalisation", json_str(incr ? "Types 2, 3 / (Dbar * strain_rate * dt); Type 1, twist "
                                          "/ (strain_rate * dt)"
                                        : "Types 2, 3 / (Dbar * strain_rate); Type 1, twist / "
                                          "strain_rate")},
        {"strain_rate", json_num(conv.strain_rate)},
        {"dt", incr ? json_num(b.dt_total) : std::string("null")},
        {"pairs_not_touching", std::to_string(b.not_touching)},
        {"modes", json_str(o.no_modes ? "off"
                                      : "decompose: normal, sliding and Type 3 rolling on (t1, n x "
                                        "t1) with t1 = tangent_basis(n) (columns t1_*), twist, "
                                        "rigid dw_c and dOmega (Option C)")}};
    rows.push_back(dem::analyse_state(b.state, o.out, opt));
    const std::string warning = analyze::not_touching_warning(b);
    if (!warning.empty()) std::cerr << "rollkin-analyze: " << j.label << ": " << warning << "\n";
    if (!o.quiet)
      std::cerr << "rollkin-analyze: " << j.label << ": " << b.state.contacts.size()
                << " contacts (" << b.not_touching << " pairs not touching, skipped) among "
                << b.state.x.size() << " particles\n";
  }
  dem::TableOptions t;
  t.title = "rollkin-analyze (" + std::string(Dim == 2 ? "disks" : "spheres") + ")";
  std::ostringstream sub;
  const bool incr = built.front().increments;
  sub << ": " << (incr ? "increments" : "rates") << " normalised by D̄·ε and ε, ε = "
      << (incr ? "strain rate × Δt" : "strain rate") << " (strain rate " << conv.strain_rate
      << ")";
  t.subtitle = sub.str();
  t.paper = false;
  t.digits = o.precision;
  t.notes = "Notes: " + jobs.front().pairs.p_rule +
            ".\nStatistics over the contacts; std is the population standard deviation; the "
            "strain and q/p0 of a state are not known from a dump (left out).\n";
  dem::outside_driver_rows(t, incr);
  std::ostream none(nullptr);  // --quiet: the table goes to the files only
  dem::write_tables(rows, Dim, o.out, o.quiet ? none : std::cout, t);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rollkin-analyze: rollkin's contact modes and statistics from LAMMPS dumps or the "
               "generic CSV pair (docs/lammps.md)"};
  app.require_subcommand(1);
  Options o;
  app.add_option("--out", o.out, "output folder (created)")->required();
  app.add_option("--dim", o.dim, "2, 3 or auto (2 if every z, vz, omegax, omegay is 0)")
      ->check(CLI::IsMember({"auto", "2", "3"}));
  app.add_option("--strain-rate", o.strain_rate,
                 "rates are divided by it (lengths also by D̄); default 1")
      ->check([](const std::string& s) {
        return std::stod(s) != 0 ? std::string() : std::string("must be non-zero");
      });
  app.add_option("--mean-diameter", o.mean_diameter, "D̄ (default: the particles' mean diameter)")
      ->check(CLI::PositiveNumber);
  app.add_option("--box-rate", o.box_rate,
                 "dH/dt: 3 or 6 values xx yy zz [yz xz xy], LAMMPS's h_rate order (not --tilt's "
                 "xy xz yz); rates only")
      ->expected(3, 6);
  app.add_option("--cell-rate", o.cell_rate,
                 "dH/dt as 9 numbers row by row, any 3 x 3 (YADE: velGrad * prevHSize); rates only")
      ->expected(9);
  app.add_option("--velocities", o.velocities,
                 "full (fix deform remap v, or no deformation) or fluctuating (remap x: v + L x)")
      ->check(CLI::IsMember({"full", "fluctuating"}));
  app.add_option("--dt", o.dt, "time per step, for two snapshots (else ITEM: TIME)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--no-modes", o.no_modes, "leave the mode coordinates out of the contacts CSV");
  app.add_option("--precision", o.precision,
                 "significant digits of the CSVs written (default 17: every value reads back exactly)")
      ->check(CLI::Range(1, 17));
  app.add_flag("--quiet", o.quiet, "print nothing but errors and warnings (the files are written)");
  app.fallthrough();

  CLI::App* lmp = app.add_subcommand("lammps", "LAMMPS text dumps");
  lmp->add_option("--atoms", o.atoms, "dump custom: id radius|diameter x y z [ix iy iz] vx vy vz "
                                      "omegax omegay omegaz")
      ->required()
      ->check(CLI::ExistingFile);
  lmp->add_option("--contacts", o.contacts,
                  "dump local of compute property/local patom1 patom2 [cutoff radius] (any "
                  "dump_modify label). None touching is an error, more than 5 % not touching a "
                  "warning")
      ->required()
      ->check(CLI::ExistingFile);
  lmp->add_option("--step", o.steps, "timestep(s) to analyse (default: the file's only one)");
  lmp->add_option("--atoms2", o.atoms2, "second snapshot for increments (default: --atoms)")
      ->check(CLI::ExistingFile);
  lmp->add_option("--step2", o.step2, "timestep of the second snapshot: increments, not rates");
  lmp->add_option("--pair-columns", o.pair_columns, "the two id columns: patom1,patom2 (q, p)")
      ->delimiter(',')
      ->expected(2);
  lmp->add_option("--force-columns", o.force_columns,
                  "three columns with the force on patom1 from patom2 (pair/local fx fy fz)")
      ->delimiter(',')
      ->expected(3);

  CLI::App* csv = app.add_subcommand("csv", "the generic CSV pair (any DEM code)");
  csv->add_option("--particles", o.particles, "id,radius,x,y[,z],vx,vy[,vz],omegaz|omegax,omegay,omegaz")
      ->required()
      ->check(CLI::ExistingFile);
  csv->add_option("--contacts", o.csv_contacts,
                  "id_p,id_q[,ix,iy[,iz]][,fx,fy[,fz]]; an image needs --box. None touching is "
                  "an error, more than 5 % not touching a warning")
      ->required()
      ->check(CLI::ExistingFile);
  csv->add_option("--particles2", o.particles2,
                  "second snapshot (continuous positions) --dt later: increments")
      ->check(CLI::ExistingFile);
  csv->add_option("--box", o.box, "xlo xhi ylo yhi [zlo zhi]")->expected(4, 6);
  csv->add_option("--tilt", o.tilt, "xy xz yz (the order of a LAMMPS dump header; not --box-rate's)")->expected(3);
  csv->add_option("--cell", o.cell,
                  "the cell H as 9 numbers row by row, columns = cell vectors, origin 0, any 3 x 3 "
                  "(YADE: O.cell.hSize); instead of --box and --tilt")
      ->expected(9);
  csv->add_option("--periodic", o.periodic, "periodic axes, e.g. xyz or xy");
  csv->add_option("--label", o.label, "name of the state in the file names (default csv)");

  // A subcommand's option given before the subcommand: say where it goes (CLI11 would report it
  // as missing from the subcommand, or as unexpected).
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "lammps" || arg == "csv") break;
    const std::string name = arg.substr(0, arg.find('='));
    if (name.rfind("--", 0) != 0 || app.get_option_no_throw(name) != nullptr) continue;
    std::string subs;
    for (CLI::App* sub : {lmp, csv})
      if (sub->get_option_no_throw(name) != nullptr) subs += (subs.empty() ? "'" : " or '") + sub->get_name() + "'";
    if (!subs.empty()) {
      std::cerr << "rollkin-analyze: " << name << " is an option of the subcommand (" << subs
                << "): put it after the subcommand's name (rollkin-analyze --out DIR [general "
                   "options] SUBCOMMAND " << name << " ...)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    std::vector<Job> jobs;
    const bool want2d = o.dim == "2";
    const bool allow2d = o.dim != "3";
    if (lmp->parsed()) {
      const bool incr = o.step2.has_value();
      if (incr && o.steps.size() > 1)
        throw CLI::ValidationError("--step2", "takes one --step (the first snapshot)");
      if (incr && !(o.box_rate.empty() && o.cell_rate.empty()))
        throw CLI::ValidationError("--box-rate", "is for rates (one snapshot); increments use "
                                                 "the two boxes");
      std::vector<std::optional<std::int64_t>> steps;
      for (std::int64_t s : o.steps) steps.emplace_back(s);
      if (steps.empty()) steps.emplace_back(std::nullopt);
      for (const auto& st : steps) {
        Job j;
        j.atoms = analyze::lammps_particles(o.atoms, st, !incr, allow2d);
        j.pairs = analyze::lammps_pairs(o.contacts, st, o.pair_columns, o.force_columns);
        if (incr)
          j.atoms2 = std::make_unique<analyze::Particles>(analyze::lammps_particles(
              o.atoms2.empty() ? o.atoms : o.atoms2, o.step2, false, allow2d));
        j.label = "step_" + std::to_string(j.atoms.step);
        jobs.push_back(std::move(j));
      }
    } else {
      const analyze::Box box = csv_box(o);
      const bool incr = !o.particles2.empty();
      Job j;
      j.atoms = analyze::csv_particles(o.particles, box, !incr);
      j.pairs = analyze::csv_pairs(o.csv_contacts);
      if (incr) {
        j.atoms2 =
            std::make_unique<analyze::Particles>(analyze::csv_particles(o.particles2, box, false));
        j.atoms2->step = j.atoms.step + 1;  // a CSV pair is one interval of --dt (CSVs carry no step)
      }
      j.label = o.label;
      jobs.push_back(std::move(j));
    }
    const bool two = want2d || (o.dim == "auto" && jobs.front().atoms.z_zero);
    if (o.dim == "auto" && !o.quiet)
      std::cerr << "rollkin-analyze: " << (two ? "2D (every z, vz, omegax, omegay is 0)" : "3D")
                << "\n";
    return two ? run<2>(o, jobs) : run<3>(o, jobs);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "rollkin-analyze: " << e.what() << "\n";
    return 2;
  }
}

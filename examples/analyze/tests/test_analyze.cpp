// Tests of rollkin-analyze's input side (ctest analyze.*): the LAMMPS dump and CSV readers,
// each broken input with its own message (file, line, problem); the periodic image and the
// velocity conventions of build_state; and, with the LAMMPS fixture runs ([lammps], ctest
// lammps.direct3d / lammps.direct2d), the in-situ statistics against direct rollkin calls on the
// same dumps, read here by a parser of their own.
#include "build_state.hpp"
#include "csv_table.hpp"
#include "lammps_dump.hpp"
#include "particles.hpp"

#include "analysis.hpp"  // examples/dem: contact_input
#include "measure.hpp"

#include <rollkin/rollkin.hpp>

#include "support/catch.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / "rollkin_analyze_tests";
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

/// The message of the InputError that f throws ("" if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const analyze::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kBox = "ITEM: BOX BOUNDS pp pp pp\n0 10\n0 10\n0 10\n";

std::string atoms_dump(long step, const std::string& rows, const std::string& columns =
                           "id radius x y z vx vy vz omegax omegay omegaz",
                       const char* box = kBox) {
  long n = 0;
  for (char c : rows) n += c == '\n';
  std::ostringstream os;
  os << "ITEM: TIMESTEP\n" << step << "\nITEM: NUMBER OF ATOMS\n" << n << "\n" << box
     << "ITEM: ATOMS " << columns << "\n" << rows;
  return os.str();
}

std::string pairs_dump(long step, const std::string& rows, const char* box = kBox) {
  long n = 0;
  for (char c : rows) n += c == '\n';
  std::ostringstream os;
  os << "ITEM: TIMESTEP\n" << step << "\nITEM: NUMBER OF ENTRIES\n" << n << "\n" << box
     << "ITEM: ENTRIES c_pa[1] c_pa[2]\n" << rows;
  return os.str();
}

// Two touching spheres (radii 0.5, 0.4, overlap 0.05) and a third apart.
const std::string kRows =
    "1 0.5 1 5 5 0.1 0 0 0 0 0.2\n"
    "2 0.4 1.85 5 5 0 0.1 0 0 0.3 0\n"
    "3 0.5 7 7 7 0 0 0 0 0 0\n";

}  // namespace

// ---------------------------------------------------------------------------------------------
// Broken inputs: each stops with its own message naming the file and the line.

TEST_CASE("analyze: a well-formed pair of dumps reads", "[analyze][reader]") {
  const std::string a = write("ok_atoms.dump", atoms_dump(5, kRows));
  const std::string c = write("ok_pairs.dump", pairs_dump(5, "2 1\n"));
  const analyze::Particles p = analyze::lammps_particles(a, std::nullopt, true, false);
  const analyze::Pairs q = analyze::lammps_pairs(c, std::nullopt, {}, {});
  REQUIRE(p.size() == 3);
  CHECK(p.step == 5);
  CHECK(p.line[1] == 11);
  CHECK(p.radius[1] == 0.4);
  REQUIRE(q.size() == 1);
  CHECK(q.p[0] == 1);  // patom2 is p (LAMMPS's j)
  CHECK(q.q[0] == 2);
  const auto s = analyze::build_state<3>(p, nullptr, q, {});
  REQUIRE(s.state.contacts.size() == 1);
  CHECK(s.state.contacts[0].i == 0);
  CHECK(s.state.contacts[0].j == 1);
  CHECK(s.state.mean_diameter == Catch::Approx((1.0 + 0.8 + 1.0) / 3));
}

TEST_CASE("analyze: a dump local with a dump_modify label reads as ENTRIES", "[analyze][reader]") {
  const std::string a = write("l_atoms.dump", atoms_dump(5, kRows));
  std::string text = pairs_dump(5, "2 1\n");
  for (const std::string from : {"NUMBER OF ENTRIES", "ITEM: ENTRIES"}) {
    const std::string to = from[0] == 'N' ? "NUMBER OF PAIRS" : "ITEM: PAIRS";
    text.replace(text.find(from), from.size(), to);
  }
  REQUIRE(text.find("ENTRIES") == std::string::npos);
  const analyze::Pairs q = analyze::lammps_pairs(write("l_pairs.dump", text), std::nullopt, {}, {});
  REQUIRE(q.size() == 1);
  CHECK(q.p[0] == 1);
  CHECK(q.q[0] == 2);
  const analyze::Particles p = analyze::lammps_particles(a, std::nullopt, true, false);
  CHECK(analyze::build_state<3>(p, nullptr, q, {}).state.contacts.size() == 1);
  // A line of another label is still refused.
  std::string other = text;
  other.replace(other.find("ITEM: PAIRS"), 11, "ITEM: BONDS");
  CHECK(error_of([&] {
          analyze::lammps_pairs(write("l_other.dump", other), std::nullopt, {}, {});
        }).find("l_other.dump:9: unexpected line in a dump header") != std::string::npos);
}

TEST_CASE("analyze: ITEM: UNITS and ITEM: TIME before ITEM: TIMESTEP, as LAMMPS writes them",
          "[analyze][reader]") {
  // dump_modify units yes time yes: UNITS once before the first snapshot, TIME before each.
  const std::string text = "ITEM: UNITS\nsi\nITEM: TIME\n0.25\n" + atoms_dump(5, kRows) +
                           "ITEM: TIME\n0.5\n" + atoms_dump(6, kRows);
  const std::string path = write("u_atoms.dump", text);
  const analyze::Particles p5 = analyze::lammps_particles(path, 5, true, false);
  const analyze::Particles p6 = analyze::lammps_particles(path, 6, false, false);
  CHECK(p5.step == 5);
  CHECK(p5.time == 0.25);
  CHECK(p6.time == 0.5);
  CHECK(p5.size() == 3);
  CHECK(error_of([&] {
          analyze::lammps_particles(write("u_bad.dump", "ITEM: TIME\nx\n" + atoms_dump(5, kRows)),
                                    5, true, false);
        }).find("u_bad.dump:2: column 'time'") != std::string::npos);
}

TEST_CASE("analyze: broken dumps, each with its message", "[analyze][reader]") {
  const std::string good_pairs = write("b_pairs.dump", pairs_dump(5, "2 1\n"));
  auto atoms = [&](const std::string& name, const std::string& text) {
    const std::string path = write(name, text);
    return error_of([&] {
      const analyze::Particles p = analyze::lammps_particles(path, std::nullopt, true, false);
      const analyze::Pairs q = analyze::lammps_pairs(good_pairs, std::nullopt, {}, {});
      analyze::build_state<3>(p, nullptr, q, {});
    });
  };
  SECTION("missing column") {
    const std::string m =
        atoms("b1.dump", atoms_dump(5, "1 0.5 1 5 5 0 0 0 0 0\n", "id radius x y z vx vy vz omegax omegay"));
    CHECK(m.find("b1.dump:9: no column 'omegaz' in 'ITEM: ATOMS'") != std::string::npos);
    const std::string r = atoms("b1r.dump", atoms_dump(5, "1 1 5 5\n", "id x y z"));
    CHECK(r.find("b1r.dump:9: no radius or diameter column") != std::string::npos);
  }
  SECTION("NaN and infinity") {
    CHECK(atoms("b2.dump", atoms_dump(5, "1 0.5 1 5 5 nan 0 0 0 0 0\n"))
              .find("b2.dump:10: column 'vx' is NaN") != std::string::npos);
    CHECK(atoms("b2i.dump", atoms_dump(5, "1 0.5 1 5 5 0 0 0 0 -inf 0\n"))
              .find("b2i.dump:10: column 'omegay' is infinite") != std::string::npos);
    CHECK(atoms("b2t.dump", atoms_dump(5, "1 0.5 1 5 5 0 0 0 0 0x 0\n"))
              .find("b2t.dump:10: column 'omegay': '0x' is not a number") != std::string::npos);
  }
  SECTION("truncated file and truncated line") {
    std::string t = atoms_dump(5, kRows);
    t = t.substr(0, t.size() - 15);  // cuts the third atom line to "3 0.5 7 7"
    CHECK(atoms("b3.dump", t).find("b3.dump:12: 4 values, but 'ITEM: ATOMS' (line 9) names 11 "
                                   "columns (truncated line?)") != std::string::npos);
    std::string u = atoms_dump(5, kRows);
    u = u.substr(0, u.rfind("3 0.5"));
    CHECK(atoms("b3b.dump", u).find("b3b.dump:11: truncated: the snapshot of step 5 (line 1) "
                                    "announces 3 rows, the file ends after 2") != std::string::npos);
    CHECK(atoms("b3c.dump", "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n")
              .find("b3c.dump:3: truncated after the count item") != std::string::npos);
  }
  SECTION("not a dump, or of the wrong kind") {
    CHECK(atoms("b4.dump", "id,radius\n1,0.5\n").find("b4.dump:1: expected 'ITEM: TIMESTEP'") !=
          std::string::npos);
    CHECK(atoms("b4b.dump", pairs_dump(5, "2 1\n"))
              .find("b4b.dump:9: this is a dump of ENTRIES, expected 'ITEM: ATOMS'") !=
          std::string::npos);
  }
  SECTION("overlapping dumps: a step that appears twice, with different sizes") {
    const std::string two = atoms_dump(5, kRows) + atoms_dump(5, "1 0.5 1 5 5 0 0 0 0 0 0\n");
    const std::string path = write("b5.dump", two);
    CHECK(error_of([&] { analyze::lammps_particles(path, 5, true, false); })
              .find("b5.dump:13: timestep 5 appears again (first at line 1 with 3 rows, here "
                    "1): overlapping dumps") != std::string::npos);
    const std::string several = write("b5b.dump", atoms_dump(5, kRows) + atoms_dump(6, kRows));
    CHECK(error_of([&] { analyze::lammps_particles(several, std::nullopt, true, false); })
              .find("b5b.dump:13: the file holds several snapshots (steps 5, 6, ...); choose one "
                    "with --step") != std::string::npos);
    CHECK(error_of([&] { analyze::lammps_particles(several, 7, true, false); })
              .find("b5b.dump: no snapshot of timestep 7 (first step 5, last 6)") !=
          std::string::npos);
    CHECK(analyze::lammps_particles(several, 6, true, false).step == 6);
  }
  SECTION("a duplicate atom id, a radius <= 0") {
    CHECK(atoms("b6.dump", atoms_dump(5, "1 0.5 1 5 5 0 0 0 0 0 0\n2 0.4 1.85 5 5 0 0 0 0 0 0\n"
                                         "1 0.5 7 7 7 0 0 0 0 0 0\n"))
              .find("b6.dump:12: atom id 1 appears twice (also line 10)") != std::string::npos);
    CHECK(atoms("b6r.dump", atoms_dump(5, "1 0 1 5 5 0 0 0 0 0 0\n"))
              .find("b6r.dump:10: radius must be > 0") != std::string::npos);
  }
}

TEST_CASE("analyze: contacts that do not fit the atoms", "[analyze][reader]") {
  const std::string a = write("c_atoms.dump", atoms_dump(5, kRows));
  auto with_pairs = [&](const std::string& name, const std::string& text) {
    const std::string c = write(name, text);
    return error_of([&] {
      const analyze::Particles p = analyze::lammps_particles(a, std::nullopt, true, false);
      const analyze::Pairs q = analyze::lammps_pairs(c, std::nullopt, {}, {});
      analyze::build_state<3>(p, nullptr, q, {});
    });
  };
  CHECK(with_pairs("c1.dump", pairs_dump(5, "2 1\n9 1\n"))
            .find("c1.dump:11: atom id 9 is not in " + a + " (step 5)") != std::string::npos);
  CHECK(with_pairs("c2.dump", pairs_dump(6, "2 1\n"))
            .find("c2.dump:1: mismatched steps: the contacts are of step 6, the atoms") !=
        std::string::npos);
  CHECK(with_pairs("c3.dump", pairs_dump(5, "2 1\n", "ITEM: BOX BOUNDS pp pp pp\n0 10\n0 10.5\n0 10\n"))
            .find("c3.dump:5: mismatched boxes") != std::string::npos);
  // two snapshots with different atoms
  const std::string b = write("c4.dump", atoms_dump(6, "1 0.5 1 5 5 0 0 0 0 0 0\n", "id radius xu yu zu vx vy vz omegax omegay omegaz"));
  const std::string au = write("c4a.dump", atoms_dump(5, kRows, "id radius xu yu zu vx vy vz omegax omegay omegaz"));
  const std::string pairs = write("c4p.dump", pairs_dump(5, "2 1\n"));
  analyze::Conventions conv;
  conv.dt = 0.001;
  CHECK(error_of([&] {
          const analyze::Particles p1 = analyze::lammps_particles(au, std::nullopt, true, false);
          const analyze::Particles p2 = analyze::lammps_particles(b, std::nullopt, false, false);
          analyze::build_state<3>(p1, &p2, analyze::lammps_pairs(pairs, std::nullopt, {}, {}), conv);
        }).find("c4.dump:1: the second snapshot (step 6) has 1 atoms, the first") !=
        std::string::npos);
}

TEST_CASE("analyze: the generic CSV pair", "[analyze][reader]") {
  const std::string p = write("p.csv",
                              "# particles\nid,radius,x,y,vx,vy,omegaz,extra\n"
                              "10,0.5,1,1,0.1,0,0.2,x\n11,0.5,1.95,1,0,0,0,y\n");
  const std::string c = write("c.csv", "id_p,id_q\n10,11\n");
  analyze::Box box;
  const analyze::Particles a = analyze::csv_particles(p, box, true);
  const analyze::Pairs q = analyze::csv_pairs(c);
  CHECK(a.z_zero);
  const auto s = analyze::build_state<2>(a, nullptr, q, {});
  REQUIRE(s.state.contacts.size() == 1);
  CHECK(s.state.du[0].x() == 0.1);
  CHECK(s.state.dtheta[0](0) == 0.2);
  CHECK(error_of([&] { analyze::csv_pairs(write("c_bad.csv", "id_p,idq\n10,11\n")); })
            .find("c_bad.csv:1: no column 'id_q' (the header has: id_p,idq)") != std::string::npos);
  CHECK(error_of([&] { analyze::csv_particles(write("p_bad.csv", "id,radius,x,y,vx,vy,omegaz\n1,0.5,1\n"), box, true); })
            .find("p_bad.csv:2: 3 values, but the header (line 1) names 7 columns (truncated "
                  "line?)") != std::string::npos);
}

TEST_CASE("analyze: images without a box, and pairs that do not touch", "[analyze][reader]") {
  // 10 and 11 touch inside; 10 and 12 touch only through the image ix = -1 of a box 0..10.
  const std::string p = write("t.csv", "id,radius,x,y,vx,vy,omegaz\n10,0.5,0.5,1,0,0,0\n"
                                       "11,0.5,1.45,1,0,0,0\n12,0.5,9.55,1,0,0,0\n");
  analyze::Box none;
  const analyze::Particles a = analyze::csv_particles(p, none, true);
  const analyze::Pairs img = analyze::csv_pairs(write("t_img.csv", "id_p,id_q,ix,iy\n10,11,0,0\n"
                                                                   "10,12,-1,0\n"));
  CHECK(error_of([&] { analyze::build_state<2>(a, nullptr, img, {}); })
            .find("t_img.csv:3: an image (ix iy iz) is given but no box: give the cell with "
                  "--box") != std::string::npos);
  // With the box, both touch and nothing is skipped.
  analyze::Box box;
  box.known = true;
  box.H = Eigen::Vector3d(10, 10, 1).asDiagonal();
  box.lo = Eigen::Vector3d(0, 0, -0.5);
  box.periodic = {{true, true, false}};
  const analyze::Particles ab = analyze::csv_particles(p, box, true);
  const auto ok = analyze::build_state<2>(ab, nullptr, img, {});
  CHECK(ok.state.contacts.size() == 2);
  CHECK(ok.not_touching == 0);
  CHECK(analyze::not_touching_warning(ok).empty());
  // None touching: an error.
  const analyze::Pairs far = analyze::csv_pairs(write("t_far.csv", "id_p,id_q\n11,12\n"));
  CHECK(error_of([&] { analyze::build_state<2>(a, nullptr, far, {}); })
            .find("t_far.csv: none of the 1 listed contacts touch") != std::string::npos);
  // One of two (50 %) not touching: counted, and a warning; 1 of 20 (5 %) is not warned of.
  const analyze::Pairs half = analyze::csv_pairs(write("t_half.csv", "id_p,id_q\n10,11\n11,12\n"));
  const auto h = analyze::build_state<2>(a, nullptr, half, {});
  CHECK(h.state.contacts.size() == 1);
  CHECK(h.not_touching == 1);
  CHECK(analyze::not_touching_warning(h).find("WARNING: 1 of the 2 listed pairs (more than 5 %) "
                                              "do not touch") != std::string::npos);
  std::string rows = "id_p,id_q\n11,12\n";
  for (int k = 0; k < 19; ++k) rows += "10,11\n";
  const auto few = analyze::build_state<2>(a, nullptr, analyze::csv_pairs(write("t_few.csv", rows)), {});
  CHECK(few.not_touching == 1);
  CHECK(analyze::not_touching_warning(few).empty());
  rows += "11,12\n";  // 2 of 21 > 5 %
  const auto more = analyze::build_state<2>(a, nullptr, analyze::csv_pairs(write("t_more.csv", rows)), {});
  CHECK(analyze::not_touching_warning(more).find("2 of the 21") != std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Geometry and conventions.

TEST_CASE("analyze: the periodic image nearest to p, orthogonal and triclinic", "[analyze]") {
  analyze::Box b;
  b.known = true;
  b.periodic = {true, true, false};
  b.H << 10, 2, 0, 0, 8, 0, 0, 0, 10;  // xy tilt 2
  bool found = false;
  // q near the top edge, p near the bottom: q's image below (m = (0, -1, 0)) touches p.
  const dem::Vec<3> d(0.5 - 0.2, 7.6 - 0.1, 0.0);  // x_q - x_p
  const Eigen::Vector3i m = analyze::detail::nearest_image<3>(b, d, false, found);
  CHECK(found);
  CHECK(m == Eigen::Vector3i(0, -1, 0));
  CHECK((d + b.H * m.cast<double>()).norm() == Catch::Approx(std::hypot(0.3 - 2, -0.5)));
  // z is not periodic: never shifted
  CHECK(analyze::detail::nearest_image<3>(b, dem::Vec<3>(0, 0, 9.5), false, found).z() == 0);
  // a particle touching its own image
  const Eigen::Vector3i self = analyze::detail::nearest_image<3>(b, dem::Vec<3>::Zero(), true, found);
  CHECK(found);
  CHECK(!self.isZero());
}

TEST_CASE("analyze: a contact across the periodic boundary gives the measures of the same "
          "pair inside the box, with the box's rate in the image velocity",
          "[analyze]") {
  // Box [0,10]^3 deforming at Hdot = diag(0.8, 0, 0); p = atom 2 near x = 10, q = atom 1 near
  // x = 0. "full" velocities: q's image moves at v1 + Hdot (1, 0, 0).
  const char* rows =
      "1 0.5 0.45 5 5 0.02 -0.01 0.03 0.1 -0.2 0.3\n"
      "2 0.4 9.6 5.05 4.97 0 0.1 -0.02 -0.3 0.05 0.2\n";
  const analyze::Particles across =
      analyze::lammps_particles(write("x_atoms.dump", atoms_dump(1, rows)), std::nullopt, true, false);
  const analyze::Pairs pair =
      analyze::lammps_pairs(write("x_pairs.dump", pairs_dump(1, "1 2\n")), std::nullopt, {}, {});
  analyze::Conventions conv;
  conv.box_rate(0, 0) = 0.8;
  const auto s = analyze::build_state<3>(across, nullptr, pair, conv);
  REQUIRE(s.state.contacts.size() == 1);
  CHECK(s.state.contacts[0].image == Eigen::Vector3i(1, 0, 0));
  const dem::ContactMeasures<3> m =
      dem::measure_contact(dem::contact_input(s.state, s.state.contacts[0]));
  // The same pair inside the box: q at 10.45, moving at v1 + (0.8, 0, 0).
  dem::ContactInput<3> in;
  in.x_p = dem::Vec<3>(9.6, 5.05, 4.97);
  in.x_q = dem::Vec<3>(10.45, 5, 5);
  in.r_p = 0.4;
  in.r_q = 0.5;
  in.du_p = dem::Vec<3>(0, 0.1, -0.02);
  in.du_q = dem::Vec<3>(0.02 + 0.8, -0.01, 0.03);
  in.dtheta_p = dem::Vec<3>(-0.3, 0.05, 0.2);
  in.dtheta_q = dem::Vec<3>(0.1, -0.2, 0.3);
  const dem::ContactMeasures<3> ref = dem::measure_contact(in);
  CHECK(m.def_n == Catch::Approx(ref.def_n).epsilon(1e-12));
  CHECK((m.def_t - ref.def_t).norm() < 1e-12);
  CHECK((m.type3 - ref.type3).norm() < 1e-12);
  CHECK(m.twist == Catch::Approx(ref.twist).epsilon(1e-12));
  CHECK(m.def_n > 0.7);  // the box rate separates the pair
  // "fluctuating" velocities (remap x): every centre moves at v + L x; the pair's relative
  // velocity gains L l (here L = diag(0.08, 0, 0), l = (0.85, -0.05, 0.03)).
  conv.velocities = analyze::Velocities::fluctuating;
  const auto f = analyze::build_state<3>(across, nullptr, pair, conv);
  const dem::ContactMeasures<3> mf = dem::measure_contact(dem::contact_input(f.state, f.state.contacts[0]));
  in.du_q = dem::Vec<3>(0.02 + 0.08 * 10.45, -0.01, 0.03);
  in.du_p = dem::Vec<3>(0.08 * 9.6, 0.1, -0.02);
  const dem::ContactMeasures<3> reff = dem::measure_contact(in);
  CHECK(mf.def_n == Catch::Approx(reff.def_n).epsilon(1e-12));
  CHECK((mf.type3 - reff.type3).norm() < 1e-12);
}

TEST_CASE("analyze: increments from two snapshots of a steady motion are the rates times dt",
          "[analyze]") {
  // Atom 1 translates and spins steadily; atom 2 is at rest. Unwrapped positions via image
  // flags: atom 1 crosses the boundary between the snapshots (ix 0 -> 1).
  const std::string cols = "id radius x y z ix iy iz vx vy vz omegax omegay omegaz";
  const double dt = 0.01, steps = 10, v = 0.5;
  std::ostringstream r1, r2;
  r1 << "1 0.5 9.96 5 5 0 0 0 " << v << " 0 0 0 0 0.3\n2 0.5 0.9 5 5 0 0 0 0 0 0 0 0 0\n";
  const double x2 = 9.96 + v * dt * steps - 10;  // wrapped
  r2.precision(17);
  r2 << "1 0.5 " << x2 << " 5 5 1 0 0 " << v << " 0 0 0 0 0.3\n2 0.5 0.9 5 5 0 0 0 0 0 0 0 0 0\n";
  const analyze::Particles a = analyze::lammps_particles(write("i1.dump", atoms_dump(0, r1.str(), cols)), std::nullopt, true, false);
  const analyze::Particles b = analyze::lammps_particles(write("i2.dump", atoms_dump(10, r2.str(), cols)), std::nullopt, false, false);
  const analyze::Pairs c = analyze::lammps_pairs(write("i_pairs.dump", pairs_dump(0, "2 1\n")), std::nullopt, {}, {});
  analyze::Conventions conv;
  conv.dt = dt;
  const auto s = analyze::build_state<3>(a, &b, c, conv);
  CHECK(s.increments);
  CHECK(s.dt_total == Catch::Approx(0.1));
  CHECK(s.state.du[0].x() == Catch::Approx(v * 0.1).epsilon(1e-12));
  CHECK(s.state.du[1].norm() == 0.0);
  CHECK(s.state.dtheta[0].z() == Catch::Approx(0.03).epsilon(1e-12));
  CHECK(s.state.d_eps == Catch::Approx(0.1));  // strain rate 1 times dt
  REQUIRE(s.state.contacts.size() == 1);  // across x at the first snapshot: 9.96 and 0.9 + 10
  CHECK(s.state.contacts[0].image == Eigen::Vector3i(1, 0, 0));  // p = atom 1, q = 2 + (10, 0, 0)
}

// ---------------------------------------------------------------------------------------------
// [lammps]: the in-situ vector against direct rollkin calls on the fixture's dumps, read by a
// parser of this file (not analyze's). ROLLKIN_LAMMPS_TEST_WORK is the tests' work folder.

namespace direct {

struct Snapshot {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  std::vector<std::vector<double>> rows;
};

/// The snapshot of `step` in a dump written by lammps_tests.py (known column layout).
Snapshot read(const std::string& path, long step) {
  std::ifstream in(path);
  REQUIRE(in);
  std::string line;
  while (std::getline(in, line)) {
    if (line != "ITEM: TIMESTEP") continue;
    std::getline(in, line);
    const long st = std::stol(line);
    std::getline(in, line);  // NUMBER OF
    std::getline(in, line);
    const long n = std::stol(line);
    std::getline(in, line);  // BOX BOUNDS
    const bool tri = line.find("xy") != std::string::npos;
    double lo[3], hi[3], t[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      std::getline(in, line);
      std::istringstream ls(line);
      ls >> lo[a] >> hi[a];
      if (tri) ls >> t[a];
    }
    if (tri) {  // bounding box -> box (xy xz yz)
      lo[0] -= std::min({0.0, t[0], t[1], t[0] + t[1]});
      hi[0] -= std::max({0.0, t[0], t[1], t[0] + t[1]});
      lo[1] -= std::min(0.0, t[2]);
      hi[1] -= std::max(0.0, t[2]);
    }
    std::getline(in, line);  // ATOMS / ENTRIES
    Snapshot s;
    s.H << hi[0] - lo[0], t[0], t[1], 0, hi[1] - lo[1], t[2], 0, 0, hi[2] - lo[2];
    for (long r = 0; r < n; ++r) {
      std::getline(in, line);
      std::istringstream ls(line);
      std::vector<double> v;
      double x;
      while (ls >> x) v.push_back(x);
      s.rows.push_back(v);
    }
    if (st == step) return s;
  }
  FAIL("no step " << step << " in " << path);
  return {};
}

template <int Dim>
void check_against_insitu(const std::string& dir) {
  using V = Eigen::Matrix<double, Dim, 1>;
  std::ifstream cf(dir + "/case.txt");
  REQUIRE(cf);
  std::string key;
  double rate = 1;
  std::string remap;
  Eigen::Matrix3d Hdot = Eigen::Matrix3d::Zero();
  while (cf >> key) {
    if (key == "rate") cf >> rate;
    if (key == "remap") cf >> remap;
    if (key == "box_rate") cf >> Hdot(0, 0) >> Hdot(1, 1) >> Hdot(2, 2) >> Hdot(1, 2) >> Hdot(0, 2) >> Hdot(0, 1);
  }
  std::vector<double> vec;
  {
    std::ifstream vf(dir + "/vec_r.txt");
    double x;
    while (vf >> x) vec.push_back(x);
  }
  REQUIRE(vec.size() == 13);
  const long step = 300;
  const Snapshot atoms = read(dir + "/atoms.dump", step);  // id radius x y z ix iy iz v omega
  const Snapshot pairs = read(dir + "/pairs.dump", step);  // patom1 patom2
  std::map<long, std::size_t> row;
  double dsum = 0;
  for (std::size_t k = 0; k < atoms.rows.size(); ++k) {
    row[long(atoms.rows[k][0])] = k;
    dsum += 2 * atoms.rows[k][1];
  }
  const double n_atoms = double(atoms.rows.size()), dbar = dsum / n_atoms;
  const Eigen::Matrix<double, Dim, Dim> H = atoms.H.topLeftCorner<Dim, Dim>();
  std::vector<double> t3, t1, tw;
  std::map<long, int> count;
  for (const std::vector<double>& pr : pairs.rows) {
    const std::vector<double>& q = atoms.rows[row.at(long(pr[0]))];  // patom1: LAMMPS's i
    const std::vector<double>& p = atoms.rows[row.at(long(pr[1]))];  // patom2: j
    const V xp = Eigen::Map<const Eigen::Vector3d>(&p[2]).head<Dim>();
    const V xq0 = Eigen::Map<const Eigen::Vector3d>(&q[2]).head<Dim>();
    // the nearest image of q (every periodic shift of -1, 0, 1 around the rounded one)
    const V s = H.inverse() * (xq0 - xp);
    V best = xq0;
    Eigen::Matrix<double, Dim, 1> mbest = Eigen::Matrix<double, Dim, 1>::Zero();
    double len = 1e300;
    for (int c = 0; c < (Dim == 3 ? 27 : 9); ++c) {
      Eigen::Matrix<double, Dim, 1> m;
      int code = c;
      for (int a = 0; a < Dim; ++a, code /= 3) m(a) = -std::round(s(a)) + (code % 3 - 1);
      const V x = xq0 + H * m;
      if ((x - xp).norm() < len) {
        len = (x - xp).norm();
        best = x;
        mbest = m;
      }
    }
    const double rp = p[1], rq = q[1];
    if (!(len < rp + rq)) continue;  // not touching
    const V n = (best - xp) / len;
    const double delta = rp + rq - len;
    const V xc = xp + (rp - delta / 2) * n;
    const auto contact = rollkin::make_contact(xp, best, xc, n, rollkin::sphere_curvature(rp, n),
                                               rollkin::sphere_curvature(rq, n));
    REQUIRE(contact.ok());
    V vq = Eigen::Map<const Eigen::Vector3d>(&q[8]).head<Dim>();
    const V vp = Eigen::Map<const Eigen::Vector3d>(&p[8]).head<Dim>();
    if (remap == "v") vq += Hdot.topLeftCorner<Dim, Dim>() * mbest;  // the image's velocity
    ++count[long(pr[0])];
    ++count[long(pr[1])];
    if constexpr (Dim == 3) {
      const auto m = rollkin::make_motion(vp, vq, Eigen::Map<const Eigen::Vector3d>(&p[11]),
                                          Eigen::Map<const Eigen::Vector3d>(&q[11]));
      REQUIRE(m.ok());
      t3.push_back(rollkin::rolling_type3(contact.value(), m.value()).value().norm() / (dbar * rate));
      t1.push_back(rollkin::rolling_type1_cross_n(contact.value(), m.value()).norm() / rate);
      tw.push_back(std::abs(rollkin::twist(contact.value(), m.value())) / rate);
    } else {
      const auto m = rollkin::make_motion(vp, vq, p[13], q[13]);
      REQUIRE(m.ok());
      t3.push_back(rollkin::rolling_type3(contact.value(), m.value()).value().norm() / (dbar * rate));
      t1.push_back(rollkin::rolling_type1_cross_n(contact.value(), m.value()).norm() / rate);
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / double(v.size());
  };
  auto stdev = [&](const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / double(v.size()));
  };
  long effective = 0;
  for (const auto& kv : count) effective += kv.second >= 2;
  const double contacts = double(t3.size());
  CAPTURE(Dim, contacts);
  CHECK(vec[0] == contacts);
  CHECK(vec[1] == n_atoms);
  CHECK(vec[2] == double(effective));
  CHECK(vec[3] == Catch::Approx(2 * contacts / n_atoms).epsilon(1e-14));
  CHECK(vec[5] == Catch::Approx(mean(t3)).epsilon(1e-10));
  CHECK(vec[6] == Catch::Approx(stdev(t3)).epsilon(1e-10));
  CHECK(vec[7] == Catch::Approx(mean(t1)).epsilon(1e-10));
  CHECK(vec[8] == Catch::Approx(stdev(t1)).epsilon(1e-10));
  if (Dim == 3) {
    CHECK(vec[9] == Catch::Approx(mean(tw)).epsilon(1e-10));
    CHECK(vec[10] == Catch::Approx(stdev(tw)).epsilon(1e-10));
  } else {
    CHECK(vec[9] == 0.0);
  }
}

std::string work() {
  const char* w = std::getenv("ROLLKIN_LAMMPS_TEST_WORK");
  REQUIRE(w != nullptr);
  return w;
}

}  // namespace direct

TEST_CASE("lammps 3D: the in-situ statistics equal direct rollkin calls on the dumps",
          "[lammps][direct3d]") {
  direct::check_against_insitu<3>(direct::work() + "/setup3d");
}

TEST_CASE("lammps 2D: the in-situ statistics equal direct rollkin calls on the dumps",
          "[lammps][direct2d]") {
  direct::check_against_insitu<2>(direct::work() + "/setup2d");
}

// Tests of the DEM driver's analysis output (analysis.hpp, table.hpp, vtk.hpp): the VTK XML files
// read back, the tables, and bad input.
#include <Eigen/Core>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "analysis_test_support.hpp"
#include "support/catch.hpp"
#include "table.hpp"

using namespace analysis_test;

TEST_CASE("analysis: the VTK XML files are well formed and complete, the .pvd is updated",
          "[analysis][dem][vtk]") {
  auto s = empty_state<2>(10.0, "zero");
  add_particle<2>(s, {0.5, 1.0}, 0.5);
  add_particle<2>(s, {1.49, 1.0}, 0.5);
  add_particle<2>(s, {9.7, 1.0}, 0.35);
  add_contact<2>(s, 0, 1);
  add_contact<2>(s, 2, 0, Eigen::Vector2i(1, 0));
  s.contacts[1].sliding = true;
  s.contacts[1].force_t = Eigen::Vector2d(0, 0.25);
  s.velocity[1] = Eigen::Vector2d(0.1, 0.2);
  s.spin[1](0) = 0.3;
  s.dtheta[0](0) = 1e-3;
  const std::string dir = fresh_dir("vtk");
  dem::analyse_state(s, dir);
  s.label = "peak";
  s.strain = -0.01;
  dem::analyse_state(s, dir);

  std::size_t np = 0, nc = 0;
  auto parts = read_vtp(dir + "/particles_zero.vtp", np, nc);
  CHECK(np == 3);
  CHECK(nc == 3);
  CHECK(parts["radius"] == std::vector<double>{0.5, 0.5, 0.35});
  CHECK(parts["velocity"][3] == Catch::Approx(0.1));
  CHECK(parts["velocity"][5] == Catch::Approx(0.0));  // z = 0 in 2D
  CHECK(parts["spin"][5] == Catch::Approx(0.3));      // 2D spin about e3
  CHECK(parts["contacts"] == std::vector<double>{2, 1, 1});
  CHECK(parts["Points"][2] == 0.0);

  auto cont = read_vtp(dir + "/contacts_zero.vtp", np, nc);
  CHECK(np == 4);
  CHECK(nc == 2);
  for (const char* name :
       {"force_n", "force_t", "fn", "ft", "sliding", "overlap", "normal", "deformation_normal",
        "deformation_tangential", "type1_cross_n", "type2", "type3", "type3_rate", "status_ok"})
    CHECK(cont.count(name) == 1);
  CHECK(cont.count("twist") == 0);  // 2D
  CHECK(cont["sliding"] == std::vector<double>{0, 1});
  CHECK(cont["ft"][1] == Catch::Approx(0.25));
  CHECK(cont["status_ok"] == std::vector<double>{1, 1});
  CHECK(cont["Points"][9] == Catch::Approx(0.5 + 10.0));  // image of particle 0 at x + 10 e1
  CHECK(cont["overlap"][1] == Catch::Approx(0.05));
  CHECK(cont["offsets"] == std::vector<double>{2, 4});

  const std::vector<XmlElement> pvd = parse_xml(slurp(dir + "/states.pvd"));
  std::vector<std::string> files;
  for (const XmlElement& e : pvd)
    if (e.name == "DataSet") files.push_back(e.attr.at("file"));
  CHECK(files == std::vector<std::string>{"particles_zero.vtp", "contacts_zero.vtp",
                                          "particles_peak.vtp", "contacts_peak.vtp"});
  // Re-analysing a state replaces its entries instead of duplicating them.
  dem::analyse_state(s, dir);
  files.clear();
  for (const XmlElement& e : parse_xml(slurp(dir + "/states.pvd")))
    if (e.name == "DataSet") files.push_back(e.attr.at("file"));
  CHECK(files.size() == 4);

  // Metadata for the plotting script.
  const std::string json = slurp(dir + "/state_peak.json");
  CHECK(json.find("\"mean_diameter\": 1") != std::string::npos);
  CHECK(json.find("\"d_eps\": -0.001") != std::string::npos);
  CHECK(json.find("\"dim\": 2") != std::string::npos);
}

TEST_CASE("analysis: the minimal XML checker rejects broken documents", "[analysis][vtk]") {
  // Guards the checker itself, so a broken writer cannot pass by accident.
  CHECK_NOTHROW(parse_xml("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/><c>1 2</c></a>\n"));
  CHECK_THROWS(parse_xml("<a><b></a></b>"));          // crossed tags
  CHECK_THROWS(parse_xml("<a><b></b>"));              // unclosed root
  CHECK_THROWS(parse_xml("<a x=1></a>"));             // unquoted attribute
  CHECK_THROWS(parse_xml("<a x=\"1\"y=\"2\"></a>"));  // attributes run together
  CHECK_THROWS(parse_xml("<a></a><b></b>"));          // two roots
  CHECK_THROWS(parse_xml("<a x=\"1\" x=\"2\"/>"));    // duplicate attribute
  CHECK_THROWS(numbers("1 2 nan?"));
}

TEST_CASE("analysis: tables - rows, counts and CSV", "[analysis][dem][table]") {
  std::vector<dem::StateSummary> rows(2);
  rows[0].label = "zero";
  rows[0].dim = 3;
  rows[0].contacts = 11410;
  rows[0].particles = 4096;
  rows[0].effective_particles = 3700;
  rows[0].coordination = 2.0 * 11410 / 4096;
  rows[0].effective_coordination = 2.0 * 11410 / 3700;
  rows[0].void_ratio = 0.509;
  rows[0].type3.mean_mag = 0.24;
  rows[0].twist.std_mag = 0.5;
  rows[1] = rows[0];
  rows[1].label = "peak";
  rows[1].strain = -0.003;
  rows[1].type1.abs_mean = 0.3;
  const std::string dir = fresh_dir("table3d");
  std::ostringstream os;
  dem::write_tables(rows, 3, dir, os);
  const std::string text = os.str();
  CHECK(text.find("Table 2") != std::string::npos);
  CHECK(text.find("2M/N") != std::string::npos);
  CHECK(text.find("Mean(|dθ^twist·n|)/dε") != std::string::npos);
  CHECK(text.find("5.57") != std::string::npos);  // ours (2M/N = 5.571) and the paper's
  CHECK(text.find("11410") != std::string::npos);

  const Csv t = read_csv(dir + "/table.csv");
  CHECK(t.header == std::vector<std::string>{"key", "quantity", "zero", "peak"});
  std::map<std::string, std::size_t> at;
  for (std::size_t r = 0; r < t.rows.size(); ++r) at[t.rows[r].at("key")] = r;
  for (const char* key :
       {"strain", "contacts", "effective_particles", "coordination", "effective_coordination",
        "void_ratio", "type3_abs_mean", "type3_mean_mag", "type3_std_mag", "type2_mean_mag",
        "t2t3_max", "twist_abs_mean", "twist_std_mag", "type1_abs_mean", "type1_std_mag",
        "fast_fraction", "slow_fraction", "not_ok"})
    CHECK(at.count(key) == 1);
  CHECK(t.num(at["contacts"], "zero") == 11410);
  CHECK(t.num(at["coordination"], "zero") ==
        Catch::Approx(2.0 * t.num(at["contacts"], "zero") / t.num(at["particles"], "zero")));
  CHECK(t.num(at["effective_coordination"], "peak") ==
        Catch::Approx(2.0 * t.num(at["contacts"], "peak") / t.num(at["effective_particles"], "peak")));
  CHECK(t.num(at["strain"], "peak") == Catch::Approx(-0.003));
  CHECK(t.num(at["type1_abs_mean"], "peak") == Catch::Approx(0.3));
  CHECK(t.num(at["type1_abs_mean"], "zero") == Catch::Approx(0.0));
  CHECK(t.num(at["twist_std_mag"], "zero") == Catch::Approx(0.5));
  CHECK(dem::table_value(rows[0], "type3_mean_mag") == Catch::Approx(0.24));
  CHECK(slurp(dir + "/table.md").find("| 0.24 |") != std::string::npos);

  // 2D tables have no twist / Type 1 rows; a 3D row in a 2D table is an error.
  std::ostringstream os2;
  CHECK_THROWS_AS(dem::write_tables(rows, 2, dir, os2), std::invalid_argument);
  for (auto& r : rows) r.dim = 2;
  dem::write_tables(rows, 2, fresh_dir("table2d"), os2);
  CHECK(os2.str().find("Table 1") != std::string::npos);
  CHECK(os2.str().find("twist") == std::string::npos);
  const Csv t2 =
      read_csv(fs::temp_directory_path().string() + "/rollkin_test_analysis_table2d/table.csv");
  for (const auto& r : t2.rows) CHECK(r.at("key").rfind("twist", 0) == std::string::npos);
}

TEST_CASE("analysis: a consistent summary from analyse_state feeds write_tables",
          "[analysis][dem][table]") {
  auto s = empty_state<2>(10.0, "zero");
  add_particle<2>(s, {1.0, 1.0}, 0.5);
  add_particle<2>(s, {1.99, 1.0}, 0.5);
  add_particle<2>(s, {1.0, 1.99}, 0.5);
  add_particle<2>(s, {5.0, 5.0}, 0.5);
  add_contact<2>(s, 0, 1);
  add_contact<2>(s, 0, 2);
  s.dtheta[1](0) = 2e-3;
  const std::string dir = fresh_dir("table_e2e");
  std::vector<dem::StateSummary> rows{dem::analyse_state(s, dir)};
  std::ostringstream os;
  dem::write_tables(rows, 2, dir, os);
  const Csv t = read_csv(dir + "/table.csv");
  std::map<std::string, std::size_t> at;
  for (std::size_t r = 0; r < t.rows.size(); ++r) at[t.rows[r].at("key")] = r;
  CHECK(t.num(at["contacts"], "zero") == 2);
  CHECK(t.num(at["particles"], "zero") == 4);
  CHECK(t.num(at["effective_particles"], "zero") == 1);
  CHECK(t.num(at["coordination"], "zero") == Catch::Approx(1.0));
  CHECK(t.num(at["effective_coordination"], "zero") == Catch::Approx(4.0));
  // Table mean of |Type 3| equals the mean of the per-contact rates in the contacts CSV.
  const Csv c = read_csv(dir + "/contacts_zero.csv");
  const double mean_rate = 0.5 * (c.num(0, "type3_rate") + c.num(1, "type3_rate"));
  CHECK(mean_rate > 0.1);
  CHECK(t.num(at["type3_mean_mag"], "zero") == Catch::Approx(mean_rate));
}

TEST_CASE("analysis: bad input stops with a clear error", "[analysis][dem]") {
  auto s = empty_state<2>(10.0, "bad");
  add_particle<2>(s, {1.0, 1.0}, 0.5);
  add_particle<2>(s, {1.99, 1.0}, 0.5);
  add_contact<2>(s, 0, 1);
  const std::string dir = fresh_dir("bad");
  auto zero_deps = s;
  zero_deps.d_eps = 0;
  CHECK_THROWS_AS(dem::analyse_state(zero_deps, dir), std::invalid_argument);
  auto bad_index = s;
  bad_index.contacts[0].j = 7;
  CHECK_THROWS_AS(dem::analyse_state(bad_index, dir), std::invalid_argument);
  auto short_du = s;
  short_du.du.pop_back();
  CHECK_THROWS_AS(dem::analyse_state(short_du, dir), std::invalid_argument);
  // Coincident centres: reported as a non-ok contact, not a crash.
  auto coincident = s;
  coincident.x[1] = coincident.x[0];
  const dem::StateSummary r = dem::analyse_state(coincident, dir);
  CHECK(r.not_ok == 1);
  CHECK(r.type3.count == 0);
  // A record whose particles do not touch (e.g. a wrong image) is flagged, not measured.
  auto apart = s;
  apart.contacts[0].image = Eigen::Vector2i(1, 0);
  const dem::StateSummary ra = dem::analyse_state(apart, dir);
  CHECK(ra.not_ok == 1);
  CHECK(ra.contacts == 1);
  CHECK(ra.type3.count == 0);
  CHECK(read_csv(dir + "/contacts_bad.csv").rows.at(0).at("status") == "geometry:separated");
}

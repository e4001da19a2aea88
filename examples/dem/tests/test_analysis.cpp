// Tests of the DEM driver's analysis (measure.hpp through analysis.hpp, table.hpp, vtk.hpp):
// hand-built states with known answers (rigid motions, meshing gears, sphere rolling on a sphere,
// a pair across the periodic boundary), the table rows, and the VTK XML files read back.
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "support/catch.hpp"

namespace fs = std::filesystem;
using dem::StateIncrement;

namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

/// A fresh, empty output directory under the system temp dir.
std::string fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("rollkin_test_analysis_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Splits one CSV line (double quotes may enclose commas).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (c == '"') {
      if (quoted && k + 1 < line.size() && line[k + 1] == '"') {
        out.back() += '"';
        ++k;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

/// A CSV file as a header plus rows of named fields.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  double num(std::size_t r, const std::string& col) const {
    REQUIRE(r < rows.size());
    const auto it = rows[r].find(col);
    INFO("column " << col);
    REQUIRE(it != rows[r].end());
    return std::stod(it->second);
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream f(path);
  INFO("reading " << path);
  REQUIRE(f.good());
  Csv csv;
  std::string line;
  REQUIRE(std::getline(f, line));
  csv.header = split_csv(line);
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> v = split_csv(line);
    REQUIRE(v.size() == csv.header.size());
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < v.size(); ++k) row[csv.header[k]] = v[k];
    csv.rows.push_back(row);
  }
  return csv;
}

// A minimal XML reader: checks well-formedness (matching tags, quoted attributes, one root,
// nothing but whitespace/text outside elements) and returns the elements with their text.
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attr;
  std::string text;
  std::string parent;
};

std::vector<XmlElement> parse_xml(const std::string& doc) {
  std::vector<XmlElement> all;
  std::vector<std::size_t> stack;
  std::size_t k = 0, roots = 0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error("XML not well formed at byte " + std::to_string(k) + ": " + why);
  };
  while (k < doc.size()) {
    const std::size_t lt = doc.find('<', k);
    const std::string text = doc.substr(k, lt == std::string::npos ? std::string::npos : lt - k);
    if (stack.empty()) {
      if (text.find_first_not_of(" \t\r\n") != std::string::npos) fail("text outside the root");
    } else {
      all[stack.back()].text += text;
    }
    if (lt == std::string::npos) break;
    const std::size_t gt = doc.find('>', lt);
    if (gt == std::string::npos) fail("unterminated tag");
    std::string tag = doc.substr(lt + 1, gt - lt - 1);
    k = gt + 1;
    if (!tag.empty() && tag[0] == '?') {
      if (tag.back() != '?') fail("bad processing instruction");
      continue;
    }
    if (!tag.empty() && tag[0] == '/') {
      if (stack.empty() || all[stack.back()].name != tag.substr(1))
        fail("mismatched </" + tag.substr(1) + ">");
      stack.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    XmlElement e;
    std::size_t p = tag.find_first_of(" \t\r\n");
    e.name = tag.substr(0, p);
    if (e.name.empty()) fail("empty tag name");
    while (p != std::string::npos && p < tag.size()) {
      p = tag.find_first_not_of(" \t\r\n", p);
      if (p == std::string::npos) break;
      const std::size_t eq = tag.find('=', p);
      if (eq == std::string::npos || eq + 1 >= tag.size() || tag[eq + 1] != '"')
        fail("unquoted attribute in <" + e.name + ">");
      const std::size_t close = tag.find('"', eq + 2);
      if (close == std::string::npos) fail("unterminated attribute");
      const std::string key = tag.substr(p, eq - p);
      if (e.attr.count(key)) fail("duplicate attribute " + key);
      e.attr[key] = tag.substr(eq + 2, close - eq - 2);
      if (e.attr[key].find('<') != std::string::npos) fail("'<' in attribute");
      p = close + 1;
      if (p < tag.size() && !std::isspace(static_cast<unsigned char>(tag[p])))
        fail("no space between attributes");
    }
    if (stack.empty()) ++roots;
    e.parent = stack.empty() ? "" : all[stack.back()].name;
    all.push_back(e);
    if (!self_closing) stack.push_back(all.size() - 1);
  }
  if (!stack.empty()) fail("unclosed <" + all[stack.back()].name + ">");
  if (roots != 1) fail("expected exactly one root element");
  return all;
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream is(text);
  std::vector<double> v;
  double x;
  while (is >> x) v.push_back(x);
  if (!is.eof()) throw std::runtime_error("non-numeric DataArray content");
  return v;
}

/// Parses a .vtp, checks every DataArray's size against the piece's counts, and returns the
/// arrays by name (points as "Points", cells' connectivity/offsets as "connectivity"/"offsets").
std::map<std::string, std::vector<double>> read_vtp(const std::string& path, std::size_t& npts,
                                                    std::size_t& ncells) {
  const std::vector<XmlElement> els = parse_xml(slurp(path));
  REQUIRE(els.at(0).name == "VTKFile");
  REQUIRE(els.at(0).attr.at("type") == "PolyData");
  const XmlElement* piece = nullptr;
  for (const XmlElement& e : els)
    if (e.name == "Piece") piece = &e;
  REQUIRE(piece != nullptr);
  npts = std::stoul(piece->attr.at("NumberOfPoints"));
  const std::size_t nverts = std::stoul(piece->attr.at("NumberOfVerts"));
  const std::size_t nlines = std::stoul(piece->attr.at("NumberOfLines"));
  ncells = nverts + nlines;
  std::map<std::string, std::vector<double>> arrays;
  for (const XmlElement& e : els) {
    if (e.name != "DataArray") continue;
    const std::vector<double> v = numbers(e.text);
    const std::string name = e.attr.at("Name");
    INFO("array " << name << " in " << e.parent);
    const std::size_t comps =
        e.attr.count("NumberOfComponents") ? std::stoul(e.attr.at("NumberOfComponents")) : 1;
    if (e.parent == "PointData" || e.parent == "Points") {
      CHECK(v.size() == npts * comps);
    } else if (e.parent == "CellData") {
      CHECK(v.size() == ncells * comps);
    } else if (name == "offsets") {
      CHECK(v.size() == ncells);
    } else if (name == "connectivity") {
      CHECK(v.size() == (nlines ? 2 * nlines : nverts));
      for (double id : v) CHECK((id >= 0 && id < double(npts)));
    } else {
      FAIL("DataArray in an unexpected place: " << e.parent);
    }
    arrays[name] = v;
  }
  return arrays;
}

template <int Dim>
StateIncrement<Dim> empty_state(double box, const char* label) {
  StateIncrement<Dim> s;
  s.label = label;
  s.strain = -0.003;
  s.d_eps = -1e-3;
  s.mean_diameter = 1.0;
  s.p0 = 1.0;
  s.q_over_p0 = 0.5;
  s.void_ratio = 0.2;
  s.cell = box * dem::Mat<Dim>::Identity();
  s.d_cell.setZero();
  return s;
}

template <int Dim>
void add_particle(StateIncrement<Dim>& s, const dem::Vec<Dim>& x, double r) {
  s.x.push_back(x);
  s.radius.push_back(r);
  s.velocity.push_back(dem::Vec<Dim>::Zero());
  s.spin.push_back(dem::Rot<Dim>::Zero());
  s.du.push_back(dem::Vec<Dim>::Zero());
  s.dtheta.push_back(dem::Rot<Dim>::Zero());
}

template <int Dim>
void add_contact(StateIncrement<Dim>& s, int i, int j,
                 Eigen::Matrix<int, Dim, 1> image = Eigen::Matrix<int, Dim, 1>::Zero()) {
  dem::ContactRecord<Dim> c;
  c.i = i;
  c.j = j;
  c.image = image;
  const dem::Vec<Dim> l = s.x[static_cast<std::size_t>(j)] +
                          s.cell * image.template cast<double>() - s.x[static_cast<std::size_t>(i)];
  c.force_n = 2.0 * l.normalized();
  s.contacts.push_back(c);
}

/// Reference 2D formulas of theory §8 (disks, centre reference points, given contact point).
struct Ref2D {
  double type3, type2, def_t;
};
Ref2D ref2d(double rp_len, double rq_len, double lever_p, double lever_q, double dth_p,
            double dth_q, double dut_rel /* (du^q - du^p)·t */) {
  const double kp = 1 / rp_len, kq = 1 / rq_len;
  const double a = lever_p, b = -lever_q;  // a = r^p·n, b = r^q·n
  const double w = dth_q - dth_p;
  const double d_t = dut_rel + dth_q * b - dth_p * a;  // perp(r)·t = r·n for r ∥ n
  Ref2D r;
  r.def_t = d_t;
  r.type3 = (w + 0.5 * (kq - kp) * d_t) / (kp + kq);
  r.type2 = 0.5 * (dth_p * a + dth_q * b - dut_rel * (a + b) / (a - b));
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("analysis 2D: a rigid motion of three touching disks gives zero objective modes",
          "[analysis][dem]") {
  auto s = empty_state<2>(10.0, "rigid");
  // Triangle of disks with small overlaps, plus a rattler without contacts.
  const double r0 = 0.5, r1 = 0.6, r2 = 0.55;
  const double d01 = 1.09, d02 = 1.04, d12 = 1.14;  // overlaps 0.01 each
  const double ax = (d01 * d01 + d02 * d02 - d12 * d12) / (2 * d01);
  add_particle<2>(s, {2.0, 2.0}, r0);
  add_particle<2>(s, {2.0 + d01, 2.0}, r1);
  add_particle<2>(s, {2.0 + ax, 2.0 + std::sqrt(d02 * d02 - ax * ax)}, r2);
  add_particle<2>(s, {7.0, 7.0}, 0.5);
  add_contact<2>(s, 0, 1);
  add_contact<2>(s, 0, 2);
  add_contact<2>(s, 2, 1);
  const Eigen::Vector2d w(1e-3, -2e-3), x0(3.0, 1.0);
  const double omega = 3e-3;
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    const Eigen::Vector2d r = s.x[p] - x0;
    s.du[p] = w + omega * Eigen::Vector2d(-r.y(), r.x());
    s.dtheta[p](0) = omega;
  }
  const std::string dir = fresh_dir("rigid2d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);

  CHECK(sum.dim == 2);
  CHECK(sum.contacts == 3);
  CHECK(sum.particles == 4);
  CHECK(sum.effective_particles == 3);
  CHECK(sum.coordination == Catch::Approx(1.5));
  CHECK(sum.effective_coordination == Catch::Approx(2.0));
  CHECK(sum.not_ok == 0);
  CHECK(sum.type3.count == 3);
  CHECK(sum.type3.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type2.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.t2t3_max == Catch::Approx(0).margin(1e-12));
  CHECK(sum.slow_fraction == Catch::Approx(1.0));
  CHECK(sum.fast_fraction == Catch::Approx(0.0));
  CHECK(sum.twist.count == 0);  // no twist in 2D

  const Csv c = read_csv(dir + "/contacts_rigid.csv");
  REQUIRE(c.rows.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    for (const char* col : {"def_n", "def_t_x", "def_t_y", "type1xn_x", "type1xn_y", "type2_x",
                            "type2_y", "type3_x", "type3_y"})
      CHECK(c.num(k, col) == Catch::Approx(0).margin(1e-14));
    CHECK(c.num(k, "overlap") == Catch::Approx(0.01));
    CHECK(c.rows[k].at("status") == "ok");
  }
  // The particle file carries the coordination of each particle.
  const Csv p = read_csv(dir + "/particles_rigid.csv");
  REQUIRE(p.rows.size() == 4);
  CHECK(p.num(0, "contacts") == 2);
  CHECK(p.num(3, "contacts") == 0);
}

TEST_CASE("analysis 2D: a non-rigid motion is not reported as zero (the rigid test can fail)",
          "[analysis][dem]") {
  auto s = empty_state<2>(10.0, "nonrigid");
  add_particle<2>(s, {2.0, 2.0}, 0.5);
  add_particle<2>(s, {3.0, 2.0}, 0.5);
  add_contact<2>(s, 0, 1);
  s.dtheta[0](0) = 1e-3;  // p rotates alone: rolling + sliding
  const dem::StateSummary sum = dem::analyse_state(s, fresh_dir("nonrigid2d"));
  CHECK(sum.type3.mean_mag > 1e-2);
}

TEST_CASE("analysis 2D: meshing gears of theory 11.1 give Type 3 = -a w and Type 2 = +a w",
          "[analysis][dem]") {
  // p: disk a = 1 at (0,0) ... shifted into the cell; q: disk b = 2 three units to the right.
  auto s = empty_state<2>(20.0, "gears");
  s.d_eps = -0.01;
  s.mean_diameter = 2.0;  // != 1, so a missing D̄ normalisation shows
  add_particle<2>(s, {5.0, 5.0}, 1.0);
  add_particle<2>(s, {8.0, 5.0}, 2.0);
  add_contact<2>(s, 0, 1);
  const double omega = 0.01;
  s.dtheta[0](0) = omega;
  s.dtheta[1](0) = -0.5 * omega;
  const std::string dir = fresh_dir("gears2d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  const Csv c = read_csv(dir + "/contacts_gears.csv");
  REQUIRE(c.rows.size() == 1);
  CHECK(c.num(0, "n_x") == Catch::Approx(1.0));
  CHECK(c.num(0, "xc_x") == Catch::Approx(6.0));  // touching: contact point on p's surface
  CHECK(c.num(0, "def_n") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "def_t_y") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type3_x") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type3_y") == Catch::Approx(-0.01));
  CHECK(c.num(0, "type2_y") == Catch::Approx(+0.01));
  CHECK(c.num(0, "type1xn_y") == Catch::Approx(-0.015));  // dθ^rel (e3 × n)
  CHECK(c.num(0, "type3_rate") == Catch::Approx(0.5));    // 0.01 / (D̄ |dε|) = 0.01 / 0.02
  CHECK(c.num(0, "type2_rate") == Catch::Approx(0.5));
  CHECK(sum.type3.mean_mag == Catch::Approx(0.5));
  CHECK(sum.type3.abs_mean == Catch::Approx(0.5));
  CHECK(sum.type3.std_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type2.mean_mag == Catch::Approx(0.5));
  CHECK(sum.type2.abs_mean == Catch::Approx(0.5));
  CHECK(sum.t2t3_max == Catch::Approx(0).margin(1e-12));
  CHECK(sum.not_ok == 0);
}

TEST_CASE("analysis 2D: statistics of two gear pairs (mean vector, magnitudes, fractions)",
          "[analysis][dem]") {
  auto s = empty_state<2>(20.0, "two");
  s.d_eps = -0.01;
  s.mean_diameter = 1.0;
  add_particle<2>(s, {2.0, 2.0}, 1.0);
  add_particle<2>(s, {5.0, 2.0}, 2.0);
  add_particle<2>(s, {2.0, 10.0}, 1.0);
  add_particle<2>(s, {5.0, 10.0}, 2.0);
  add_contact<2>(s, 0, 1);
  add_contact<2>(s, 2, 3);
  s.dtheta[0](0) = 0.002;  // Type 3 = (0, -0.002): rate 0.2 (slow)
  s.dtheta[1](0) = -0.001;
  s.dtheta[2](0) = -0.07;  // Type 3 = (0, +0.07): rate 7 (fast)
  s.dtheta[3](0) = 0.035;
  const dem::StateSummary sum = dem::analyse_state(s, fresh_dir("two2d"));
  CHECK(sum.type3.count == 2);
  CHECK(sum.type3.abs_mean == Catch::Approx(3.4));  // |((0,-0.2) + (0,7)) / 2|
  CHECK(sum.type3.mean_mag == Catch::Approx(3.6));
  CHECK(sum.type3.std_mag == Catch::Approx(3.4));  // population std of {0.2, 7}
  CHECK(sum.type2.abs_mean == Catch::Approx(3.4));
  CHECK(sum.fast_fraction == Catch::Approx(0.5));
  CHECK(sum.slow_fraction == Catch::Approx(0.5));
  CHECK(sum.effective_particles == 0);  // every particle has one contact
  CHECK(sum.effective_coordination == 0.0);
  CHECK(sum.coordination == Catch::Approx(1.0));
}

TEST_CASE("analysis 2D: overlapping gears - mid-overlap contact point, Type 2 vs Type 3 gap",
          "[analysis][dem]") {
  auto s = empty_state<2>(20.0, "overlap");
  s.d_eps = -0.01;
  const double a = 1.0, b = 2.0, dist = 2.9;  // δ = 0.1
  add_particle<2>(s, {5.0, 5.0}, a);
  add_particle<2>(s, {5.0 + dist, 5.0}, b);
  add_contact<2>(s, 0, 1);
  s.dtheta[0](0) = 0.01;
  s.dtheta[1](0) = -0.005;
  s.du[1] = Eigen::Vector2d(0, 2e-4);  // plus some sliding
  const std::string dir = fresh_dir("overlap2d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  const double delta = a + b - dist;
  const Ref2D ref = ref2d(a, b, a - delta / 2, b - delta / 2, 0.01, -0.005, 2e-4);
  const Csv c = read_csv(dir + "/contacts_overlap.csv");
  CHECK(c.num(0, "overlap") == Catch::Approx(delta));
  CHECK(c.num(0, "xc_x") == Catch::Approx(5.0 + a - delta / 2));
  CHECK(c.num(0, "def_t_y") == Catch::Approx(ref.def_t));
  CHECK(c.num(0, "type3_y") == Catch::Approx(ref.type3));
  CHECK(c.num(0, "type2_y") == Catch::Approx(ref.type2));
  const double gap = std::abs(ref.type2 + ref.type3) / (s.mean_diameter * 0.01);
  REQUIRE(gap > 1e-3);  // O(δ) disagreement, visible
  CHECK(sum.t2t3_max == Catch::Approx(gap));
  CHECK(sum.t2t3_mean == Catch::Approx(gap));
  CHECK(sum.t2t3_rel == Catch::Approx(std::abs(ref.type2 + ref.type3) / std::abs(ref.type3)));
}

TEST_CASE("analysis 3D: sphere rolling on a sphere with twist, theory 11.2 and 11.6",
          "[analysis][dem]") {
  auto s = empty_state<3>(10.0, "roll3d");
  s.d_eps = -1e-3;
  s.mean_diameter = 2.0;  // rolling is divided by D̄|dε|, twist and Type 1 by |dε| only
  add_particle<3>(s, {2.0, 2.0, 2.0}, 1.0);
  add_particle<3>(s, {2.0, 2.0, 3.5}, 0.5);
  add_contact<3>(s, 0, 1);
  const double dx = 1e-3;
  s.du[1] = Eigen::Vector3d(dx, 0, 0);
  s.dtheta[1] = Eigen::Vector3d(0, dx / 0.5, 3e-3);
  const std::string dir = fresh_dir("roll3d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  const Csv c = read_csv(dir + "/contacts_roll3d.csv");
  REQUIRE(c.rows.size() == 1);
  CHECK(c.num(0, "type3_x") == Catch::Approx(dx / 1.5));
  CHECK(c.num(0, "type3_y") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type3_z") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type2_x") == Catch::Approx(-dx / 1.5));
  CHECK(c.num(0, "type1xn_x") == Catch::Approx(2e-3));
  CHECK(c.num(0, "twist") == Catch::Approx(3e-3));
  for (const char* col : {"def_n", "def_t_x", "def_t_y", "def_t_z"})
    CHECK(c.num(0, col) == Catch::Approx(0).margin(1e-15));
  CHECK(sum.type3.mean_mag == Catch::Approx(dx / 1.5 / 2e-3));
  CHECK(sum.twist.count == 1);
  CHECK(sum.twist.abs_mean == Catch::Approx(3.0));  // 3e-3 / |dε|
  CHECK(sum.twist.mean_mag == Catch::Approx(3.0));
  CHECK(sum.type1.mean_mag == Catch::Approx(2.0));  // |dθ^rel × n| / |dε|
  CHECK(sum.t2t3_max == Catch::Approx(0).margin(1e-12));
}

TEST_CASE("analysis 3D: rigid rotation of a periodic cell with a boundary contact gives zero modes",
          "[analysis][dem]") {
  auto s = empty_state<3>(10.0, "rigid3d");
  add_particle<3>(s, {9.6, 5.0, 5.0}, 0.5);
  add_particle<3>(s, {0.45, 5.2, 4.9}, 0.4);  // its image at x + 10 e1 touches particle 0
  add_particle<3>(s, {9.6, 5.0, 5.93}, 0.45);
  add_particle<3>(s, {0.4, 5.0, 5.93}, 0.4);
  add_contact<3>(s, 0, 1, Eigen::Vector3i(1, 0, 0));
  add_contact<3>(s, 0, 2);
  add_contact<3>(s, 2, 3, Eigen::Vector3i(1, 0, 0));
  const Eigen::Vector3d w(1e-3, -2e-3, 5e-4), Om(2e-3, -1e-3, 3e-3), x0(1, 2, 3);
  Eigen::Matrix3d Wx;
  Wx << 0, -Om.z(), Om.y(), Om.z(), 0, -Om.x(), -Om.y(), Om.x(), 0;
  s.d_cell = Wx * s.cell;  // the cell rotates with the observer
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    s.du[p] = w + Om.cross(s.x[p] - x0);
    s.dtheta[p] = Om;
  }
  const std::string dir = fresh_dir("rigid3d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  CHECK(sum.not_ok == 0);
  CHECK(sum.type3.count == 3);
  CHECK(sum.type3.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type2.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.twist.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type1.mean_mag == Catch::Approx(0).margin(1e-12));
  const Csv c = read_csv(dir + "/contacts_rigid3d.csv");
  for (std::size_t k = 0; k < c.rows.size(); ++k)
    for (const char* col : {"def_n", "def_t_x", "def_t_y", "def_t_z"})
      CHECK(c.num(k, col) == Catch::Approx(0).margin(1e-14));
  // Without the cell's rotation the boundary contacts are deformed (d_cell·image matters).
  s.d_cell.setZero();
  const dem::StateSummary bad = dem::analyse_state(s, fresh_dir("rigid3d_bad"));
  CHECK(bad.type3.mean_mag > 1e-3);
}

TEMPLATE_TEST_CASE_SIG("analysis: a contact across the periodic boundary equals the interior pair",
                       "[analysis][dem]", ((int Dim), Dim), 2, 3) {
  using V = dem::Vec<Dim>;
  using I = Eigen::Matrix<int, Dim, 1>;
  // State A: q's image across the upper x boundary (and, in 3D, the lower z boundary).
  auto a = empty_state<Dim>(10.0, "across");
  a.cell(1, 0) = 0.7;  // a sheared cell: the image shift is cell·image, not box·image
  V xp = V::Constant(5.0), xq = V::Constant(5.0);
  I img = I::Zero();
  xp(0) = 9.7;
  xq(0) = 0.3;
  xq(1) = 5.15 - 0.7;
  img(0) = 1;
  if constexpr (Dim == 3) {
    xp(2) = 0.2;
    xq(2) = 9.9;
    img(2) = -1;
  }
  add_particle<Dim>(a, xp, 0.4);
  add_particle<Dim>(a, xq, 0.3);
  add_contact<Dim>(a, 0, 1, img);
  a.d_cell = -1e-3 * a.cell;
  a.d_cell(1, 1) = 5e-4 * 10.0;
  a.du[0] = V::Constant(1e-4);
  a.du[1] = V::Constant(-2e-4);
  a.dtheta[0] = dem::Rot<Dim>::Constant(3e-4);
  a.dtheta[1] = dem::Rot<Dim>::Constant(-1e-4);
  // State B: the same pair translated into the interior, q's image motion written out.
  auto b = a;
  b.label = "inside";
  const V shift = a.cell * img.template cast<double>();
  const V t = V::Constant(-4.0);
  b.x[0] = a.x[0] + t;
  b.x[1] = a.x[1] + shift + t;
  b.du[1] = a.du[1] + a.d_cell * img.template cast<double>();
  b.contacts[0].image = I::Zero();
  const std::string dir = fresh_dir("periodic" + std::to_string(Dim));
  const dem::StateSummary sa = dem::analyse_state(a, dir);
  const dem::StateSummary sb = dem::analyse_state(b, dir);
  const Csv ca = read_csv(dir + "/contacts_across.csv"),
            cb = read_csv(dir + "/contacts_inside.csv");
  REQUIRE(ca.rows.size() == 1);
  CHECK(ca.num(0, "overlap") == Catch::Approx(0.7 - (shift + xq - xp).norm()));
  CHECK(ca.num(0, "overlap") > 0);
  for (const std::string& col : ca.header) {
    if (col == "status" || col.rfind("image", 0) == 0 || col.rfind("xc", 0) == 0) continue;
    INFO("column " << col);
    CHECK(ca.num(0, col) == Catch::Approx(cb.num(0, col)).margin(1e-15));
  }
  CHECK(ca.num(0, "xc_x") == Catch::Approx(cb.num(0, "xc_x") - t(0)));
  CHECK(sa.type3.mean_mag > 0.01);  // a non-trivial motion
  CHECK(sa.type3.mean_mag == Catch::Approx(sb.type3.mean_mag));
  CHECK(sa.type2.mean_mag == Catch::Approx(sb.type2.mean_mag));
  CHECK(sa.t2t3_max == Catch::Approx(sb.t2t3_max));
  // Dropping the image's cell motion changes the answer: the d_cell·image term is needed.
  auto c = a;
  c.label = "nocell";
  c.d_cell.setZero();
  const dem::StateSummary sc = dem::analyse_state(c, dir);
  CHECK(std::abs(sc.type3.mean_mag - sa.type3.mean_mag) > 1e-3);
  // The contact line goes to the image position, not to the wrapped particle.
  std::size_t np = 0, nc = 0;
  auto arr = read_vtp(dir + "/contacts_across.vtp", np, nc);
  REQUIRE(np == 2);
  REQUIRE(nc == 1);
  const V img_pos = xq + shift;
  for (int k = 0; k < Dim; ++k)
    CHECK(arr["Points"][3 + static_cast<std::size_t>(k)] == Catch::Approx(img_pos(k)));
}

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

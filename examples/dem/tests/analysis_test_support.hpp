#pragma once
// Helpers of the DEM driver's analysis tests: fresh output folders, CSV and XML/VTK readers that
// check what they read, hand-built measured states, and the reference 2D formulas.
#include <Eigen/Core>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "driver_test_support.hpp"
#include "support/catch.hpp"

namespace analysis_test {

namespace fs = std::filesystem;
using dem::StateIncrement;

// ---------------------------------------------------------------------------------------------
// Helpers

/// A fresh, empty output directory under the system temp dir.
inline std::string fresh_dir(const std::string& name) {
  return dem_test::fresh_temp_dir("rollkin_test_analysis_" + name);
}

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Splits one CSV line (double quotes may enclose commas).
inline std::vector<std::string> split_csv(const std::string& line) {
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

inline Csv read_csv(const std::string& path) {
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

inline std::vector<XmlElement> parse_xml(const std::string& doc) {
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

inline std::vector<double> numbers(const std::string& text) {
  std::istringstream is(text);
  std::vector<double> v;
  double x;
  while (is >> x) v.push_back(x);
  if (!is.eof()) throw std::runtime_error("non-numeric DataArray content");
  return v;
}

/// Parses a .vtp, checks every DataArray's size against the piece's counts, and returns the
/// arrays by name (points as "Points", cells' connectivity/offsets as "connectivity"/"offsets").
inline std::map<std::string, std::vector<double>> read_vtp(const std::string& path, std::size_t& npts,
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
inline Ref2D ref2d(double rp_len, double rq_len, double lever_p, double lever_q, double dth_p,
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

}  // namespace analysis_test

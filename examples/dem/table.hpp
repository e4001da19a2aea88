#pragma once
/// @file table.hpp
/// @brief One summary row per measured state (`StateSummary`) and the paper-style tables
/// (seed Table 1 for disks, Table 2 for spheres): an aligned text table, `table.csv` and
/// `table.md` (the latter beside the paper's values).
///
/// The statistics and their normalisations are measure.hpp's (RollingStats): rolling (Types 2,
/// 3; lengths) divided by D̄ |dε|, twist dθ^rel·n and Type 1 rolling dθ^rel×n (rotations,
/// dimensionless) by |dε|. The seed prints "/D̄/dε" for Type 1 (Table 2 rows g–i); that is only
/// dimensionally consistent in units with D̄ = 1. Its values are ≈ 4 × rows b (D̄/R* ≈ 4 for
/// near-equal spheres), which confirms the dimensionless reading. Statistics are over the
/// contacts where the measure was computed (rollkin status ok); "std" is the population
/// standard deviation (divide by the count).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "atomic_file.hpp"
#include "measure.hpp"

namespace dem {

/// One column of the paper's tables: a measured state, its fabric and its rolling statistics
/// (measure.hpp).
struct StateSummary : Fabric, RollingStats {
  std::string label;         ///< "zero", "peak", "steady"
  int dim = 0;               ///< 2 (disks) or 3 (spheres)
  double strain = 0;         ///< vertical strain at the start of the increment (compression < 0)
  double d_eps = 0;          ///< vertical strain increment (signed)
  double mean_diameter = 0;  ///< D̄
  double p0 = 0;
  double q_over_p0 = 0;
  double void_ratio = 0;
};

namespace detail {

/// Display width of a UTF-8 string (code points, minus combining marks U+0300–U+036F).
inline std::size_t display_width(const std::string& s) {
  std::size_t w = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(s[k]);
    if ((c & 0xC0) == 0x80) continue;  // continuation byte
    if ((c == 0xCC) ||
        (c == 0xCD && k + 1 < s.size() && static_cast<unsigned char>(s[k + 1]) <= 0xAF))
      continue;  // combining diacritical mark
    ++w;
  }
  return w;
}

inline std::string pad_right(const std::string& s, std::size_t w) {
  const std::size_t d = display_width(s);
  return d >= w ? s : s + std::string(w - d, ' ');
}
inline std::string pad_left(const std::string& s, std::size_t w) {
  const std::size_t d = display_width(s);
  return d >= w ? s : std::string(w - d, ' ') + s;
}

enum class Fmt { integer, fixed4, sig3, sig4 };

inline std::string format_value(double v, Fmt f) {
  if (!std::isfinite(v)) return "nan";
  char buf[64];
  switch (f) {
    case Fmt::integer:
      std::snprintf(buf, sizeof buf, "%.0f", v);
      break;
    case Fmt::fixed4:
      std::snprintf(buf, sizeof buf, "%.4f", v);
      break;
    case Fmt::sig3:
      std::snprintf(buf, sizeof buf, "%.3g", v);
      break;
    default:
      std::snprintf(buf, sizeof buf, "%.4g", v);
      break;
  }
  return buf;
}

/// A CSV value with `digits` significant digits (17: every double reads back exactly).
inline std::string csv_value(double v, int digits = 10) {
  if (!std::isfinite(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// Escapes '|' for a Markdown table cell.
inline std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '|') ? std::string("\\|") : std::string(1, c);
  return o;
}

inline std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

/// One row of the tables.
struct TableRow {
  const char* key;    ///< machine key (first column of table.csv)
  const char* label;  ///< human label
  int dims;           ///< 0: both, 2 or 3: only that dimension
  Fmt fmt;
  std::function<double(const StateSummary&)> get;
  const char* paper2d;  ///< seed Table 1 values "zero|peak|steady" (nullptr: none)
  const char* paper3d;  ///< seed Table 2 values
};

inline const std::vector<TableRow>& table_rows() {
  using S = StateSummary;
  static const std::vector<TableRow> rows = {
      {"strain", "Vertical strain", 0, Fmt::fixed4, [](const S& s) { return s.strain; },
       "0|0.003|0.549", "0|0.003|0.549"},
      {"d_eps", "Strain increment dε", 0, Fmt::sig3, [](const S& s) { return s.d_eps; }, nullptr,
       nullptr},
      {"q_over_p0", "Deviator stress q/p0", 0, Fmt::sig4, [](const S& s) { return s.q_over_p0; },
       nullptr, nullptr},
      {"particles", "Number of particles, N", 0, Fmt::integer,
       [](const S& s) { return double(s.particles); }, "10816|10816|10816", "4096|4096|4096"},
      {"contacts", "Number of contacts, M", 0, Fmt::integer,
       [](const S& s) { return double(s.contacts); }, "20640|17460|15960", "11410|8330|8210"},
      {"effective_particles", "Number effective particles, N̄ (≥2 contacts)", 0, Fmt::integer,
       [](const S& s) { return double(s.effective_particles); }, "10120|9860|9720",
       "3700|3550|3660"},
      {"coordination", "Avg. coord. no., 2M/N", 0, Fmt::sig3,
       [](const S& s) { return s.coordination; }, "3.82|3.23|2.95", "5.57|4.06|4.01"},
      {"effective_coordination", "Avg. eff. coord. no., 2M/N̄", 0, Fmt::sig3,
       [](const S& s) { return s.effective_coordination; }, "4.08|3.54|3.29", "6.17|4.69|4.49"},
      {"void_ratio", "Void ratio, e", 0, Fmt::fixed4, [](const S& s) { return s.void_ratio; },
       "0.1727|0.1727|0.2362", "0.509|0.515|0.693"},
      {"type3_abs_mean", "a) |Mean(du^roll3)|/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.type3.abs_mean; }, "0.0013|0.014|0.059", "0.0009|0.066|0.051"},
      {"type3_mean_mag", "b) Mean(|du^roll3|)/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.type3.mean_mag; }, "0.26|2.74|14.8", "0.24|5.05|11.2"},
      {"type3_std_mag", "c) Std(|du^roll3|)/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.type3.std_mag; }, "0.23|4.08|31.2", "0.15|7.08|10.1"},
      {"type2_abs_mean", "a) |Mean(du^roll2)|/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.type2.abs_mean; }, "0.0013|0.014|0.059", "0.0009|0.066|0.051"},
      {"type2_mean_mag", "b) Mean(|du^roll2|)/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.type2.mean_mag; }, "0.26|2.74|14.8", "0.24|5.05|11.2"},
      {"type2_std_mag", "c) Std(|du^roll2|)/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.type2.std_mag; }, "0.23|4.08|31.2", "0.15|7.08|10.1"},
      {"t2t3_max", "Type 2 vs 3: max |T2+T3|/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.t2t3_max; }, nullptr, nullptr},
      {"t2t3_mean", "Type 2 vs 3: mean |T2+T3|/(D̄dε)", 0, Fmt::sig3,
       [](const S& s) { return s.t2t3_mean; }, nullptr, nullptr},
      {"t2t3_rel", "Type 2 vs 3: Σ|T2+T3| / Σ|T3|", 0, Fmt::sig3,
       [](const S& s) { return s.t2t3_rel; }, nullptr, nullptr},
      {"t3_t1_ratio", "Shape: Σ|T3| / Σ R_eff|T1×n|", 0, Fmt::sig4,
       [](const S& s) { return s.t3_t1_ratio; }, nullptr, nullptr},
      {"t2t3_angle", "Shape: angle T2 vs −T3 (deg, |T3|-weighted)", 0, Fmt::sig3,
       [](const S& s) { return s.t2t3_angle; }, nullptr, nullptr},
      {"twist_abs_mean", "d) |Mean(dθ^twist·n)|/dε", 3, Fmt::sig3,
       [](const S& s) { return s.twist.abs_mean; }, nullptr, "0.006|0.214|0.147"},
      {"twist_mean_mag", "e) Mean(|dθ^twist·n|)/dε", 3, Fmt::sig3,
       [](const S& s) { return s.twist.mean_mag; }, nullptr, "0.56|12.2|27.5"},
      {"twist_std_mag", "f) Std(|dθ^twist·n|)/dε", 3, Fmt::sig3,
       [](const S& s) { return s.twist.std_mag; }, nullptr, "0.50|22.4|31.7"},
      {"type1_abs_mean", "g) |Mean(dθ^roll1×n)|/dε", 3, Fmt::sig3,
       [](const S& s) { return s.type1.abs_mean; }, nullptr, "0.003|0.300|0.319"},
      {"type1_mean_mag", "h) Mean(|dθ^roll1×n|)/dε", 3, Fmt::sig3,
       [](const S& s) { return s.type1.mean_mag; }, nullptr, "0.98|20.8|46.2"},
      {"type1_std_mag", "i) Std(|dθ^roll1×n|)/dε", 3, Fmt::sig3,
       [](const S& s) { return s.type1.std_mag; }, nullptr, "0.67|31.6|44.3"},
      {"fast_fraction", "Fraction |du^roll3| > 5 D̄dε", 0, Fmt::sig3,
       [](const S& s) { return s.fast_fraction; }, "|≈0.17|", nullptr},
      {"slow_fraction", "Fraction |du^roll3| < 0.5 D̄dε", 0, Fmt::sig3,
       [](const S& s) { return s.slow_fraction; }, "|<0.33|", nullptr},
      {"not_ok", "Contacts with rollkin status != ok", 0, Fmt::integer,
       [](const S& s) { return double(s.not_ok); }, nullptr, nullptr},
  };
  return rows;
}

inline std::vector<std::string> split_bar(const char* s) {
  std::vector<std::string> out(3);
  if (!s) return out;
  std::string str(s);
  std::size_t k = 0;
  for (std::size_t part = 0; part < 3; ++part) {
    const std::size_t e = str.find('|', k);
    out[part] = str.substr(k, e == std::string::npos ? std::string::npos : e - k);
    if (e == std::string::npos) break;
    k = e + 1;
  }
  return out;
}

}  // namespace detail

/// Notes printed under the tables (how to read the paper's columns).
inline constexpr const char* table_notes =
    "Notes: strains are signed (compression < 0); the paper prints its strains positive (and the\n"
    "same 0, 0.003, 0.549 in both tables, docs/theory.md §12, row 11). The paper gives one set of\n"
    "values for Types 2 and 3 (equal and opposite for disks/spheres); here both are computed,\n"
    "their gap is O(overlap) (mid-overlap contact point, docs/theory.md §4). Twist and Type 1 are\n"
    "divided by |dε| only (dimensionless; the paper's \"/D̄/dε\" for Type 1 holds in units with\n"
    "D̄ = 1).\n";

/// Value of the table row `key` for one summary (throws std::out_of_range on unknown keys).
inline double table_value(const StateSummary& s, const std::string& key) {
  for (const detail::TableRow& r : detail::table_rows())
    if (key == r.key) return r.get(s);
  throw std::out_of_range("no table row '" + key + "'");
}

/// How write_tables labels its tables. The defaults are the driver's: the paper's table name,
/// its values beside ours and table_notes.
struct TableOptions {
  std::string title;                ///< heading (empty: "Table 1 (...)" or "Table 2 (...)")
  std::string subtitle = ", reproduced with rollkin (rates normalised by |dε|; see table.hpp)";
  bool paper = true;                ///< print the paper's values beside ours
  std::string notes = table_notes;  ///< printed under the tables
  int digits = 10;                  ///< significant digits of table.csv (17: round trip)
  /// Rows by key (first column of table.csv): other labels, and rows left out.
  std::vector<std::pair<std::string, std::string>> labels;
  std::vector<std::string> omit;
};

/// The rows of a table of states measured outside the driver (a dump, a Python array): the first
/// row names what normalises the others — the strain rate (rates) or the increment dε = strain
/// rate × Δt (increments) — and the strain and q/p0 of a state, which such input does not give,
/// are left out.
inline void outside_driver_rows(TableOptions& t, bool increments) {
  t.omit = {"strain", "q_over_p0"};
  t.labels = {{"d_eps", increments ? "Strain increment dε = strain rate × Δt"
                                   : "Strain rate (the dε of the rows below)"}};
}

/// Prints the paper-style table (rows = quantities, columns = states, then the paper's values
/// for zero | peak | steady) to `os`, and writes `out_dir/table.csv` (key, quantity, one column
/// per state; full precision) and `out_dir/table.md` (Markdown, with the paper's values).
/// Both files are formatted before either is written.
inline void write_tables(const std::vector<StateSummary>& rows, int dim, const std::string& out_dir,
                         std::ostream& os, const TableOptions& opt = {}) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("write_tables: dim must be 2 or 3");
  for (const StateSummary& s : rows)
    if (s.dim != 0 && s.dim != dim)
      throw std::invalid_argument("write_tables: state '" + s.label + "' has dim " +
                                  std::to_string(s.dim) + ", table is " + std::to_string(dim) +
                                  "D");
  std::filesystem::create_directories(out_dir);
  std::vector<const detail::TableRow*> sel;
  for (const detail::TableRow& r : detail::table_rows())
    if ((r.dims == 0 || r.dims == dim) && std::find(opt.omit.begin(), opt.omit.end(), r.key) == opt.omit.end())
      sel.push_back(&r);
  const auto label = [&opt](const detail::TableRow* r) {
    for (const auto& [key, text] : opt.labels)
      if (key == r->key) return text;
    return std::string(r->label);
  };
  const std::string title = !opt.title.empty() ? opt.title
                            : dim == 2        ? "Table 1 (2D biaxial compression, disks)"
                                              : "Table 2 (3D triaxial compression, spheres)";

  // Aligned text table.
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head{"State"};
  for (const StateSummary& s : rows) head.push_back(s.label);
  if (opt.paper) head.push_back("paper: zero | peak | steady");
  cells.push_back(head);
  for (const detail::TableRow* r : sel) {
    std::vector<std::string> line{label(r)};
    for (const StateSummary& s : rows) line.push_back(detail::format_value(r->get(s), r->fmt));
    const char* paper = dim == 2 ? r->paper2d : r->paper3d;
    std::string p;
    if (paper) {
      const std::vector<std::string> v = detail::split_bar(paper);
      p = (v[0].empty() ? "–" : v[0]) + " | " + (v[1].empty() ? "–" : v[1]) + " | " +
          (v[2].empty() ? "–" : v[2]);
    }
    if (opt.paper) line.push_back(p);
    cells.push_back(line);
  }
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& line : cells)
    for (std::size_t c = 0; c < line.size(); ++c)
      width[c] = std::max(width[c], detail::display_width(line[c]));
  std::size_t total = 0;
  for (std::size_t w : width) total += w + 2;
  os << title << opt.subtitle << "\n";
  os << std::string(total, '-') << "\n";
  for (std::size_t l = 0; l < cells.size(); ++l) {
    const auto& line = cells[l];
    for (std::size_t c = 0; c < line.size(); ++c) {
      if (c == 0)
        os << detail::pad_right(line[c], width[c]);
      else if (c + 1 == line.size() && opt.paper)
        os << "  " << line[c];
      else
        os << "  " << detail::pad_left(line[c], width[c]);
    }
    os << "\n";
    if (l == 0) os << std::string(total, '-') << "\n";
  }
  os << std::string(total, '-') << "\n";
  os << opt.notes;

  // Machine-readable CSV: one row per quantity, one column per state.
  std::ostringstream csv;
  csv << "key,quantity";
  for (const StateSummary& s : rows) csv << "," << detail::csv_quote(s.label);
  csv << "\n";
  for (const detail::TableRow* r : sel) {
    csv << r->key << "," << detail::csv_quote(label(r));
    for (const StateSummary& s : rows) csv << "," << detail::csv_value(r->get(s), opt.digits);
    csv << "\n";
  }

  // Markdown, the paper's values beside ours.
  std::ostringstream md;
  md << "| " << title << " |";
  for (const StateSummary& s : rows) md << " " << detail::md_cell(s.label) << " |";
  if (opt.paper) md << " paper zero | paper peak | paper steady |";
  md << "\n|---|";
  for (std::size_t k = 0; k < rows.size(); ++k) md << "---|";
  md << (opt.paper ? "---|---|---|\n" : "\n");
  for (const detail::TableRow* r : sel) {
    md << "| " << detail::md_cell(label(r)) << " |";
    for (const StateSummary& s : rows) md << " " << detail::format_value(r->get(s), r->fmt) << " |";
    if (opt.paper) {
      const std::vector<std::string> v = detail::split_bar(dim == 2 ? r->paper2d : r->paper3d);
      for (const std::string& p : v) md << " " << detail::md_cell(p) << " |";
    }
    md << "\n";
  }
  md << "\n" << opt.notes;
  write_file_atomic((std::filesystem::path(out_dir) / "table.csv").string(), csv.str());
  write_file_atomic((std::filesystem::path(out_dir) / "table.md").string(), md.str());
}

}  // namespace dem

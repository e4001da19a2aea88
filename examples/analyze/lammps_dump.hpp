#pragma once
// LAMMPS text dumps (dump custom, dump local): one snapshot read from a file that may hold
// several. A snapshot is
//   [ITEM: UNITS / u], [ITEM: TIME / t], ITEM: TIMESTEP / step (LAMMPS's order with
//   dump_modify units/time yes; UNITS and TIME are also read after the step),
//   ITEM: NUMBER OF ATOMS|ENTRIES / n,
//   ITEM: BOX BOUNDS [xy xz yz] b b b / three lines lo hi [tilt], ITEM: ATOMS|ENTRIES names,
//   n data lines. A dump local written with `dump_modify ... label NAME` has
//   ITEM: NUMBER OF NAME and ITEM: NAME names instead; any label is read as ENTRIES.
// Problems (truncation, a malformed header, a step that appears twice, a bad number in a column
// that is used) throw InputError naming the file and the line.
#include "text_input.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace analyze {

/// A simulation box: the cell matrix H (columns = edge vectors; upper triangular as LAMMPS's),
/// the lower corner and the periodic axes. Point x lies in the box if H⁻¹(x − lo) ∈ [0,1)³.
struct Box {
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  std::array<bool, 3> periodic{{false, false, false}};
  bool triclinic = false;
  bool known = false;  ///< false: no box given (generic CSV without --box)
};

/// One snapshot of a dump: header items and the data lines (kept as text; columns are parsed
/// on demand by `column`).
struct DumpSnapshot {
  std::string file;
  std::int64_t step = 0;
  long step_line = 0;  ///< line of "ITEM: TIMESTEP"
  double time = std::numeric_limits<double>::quiet_NaN();  ///< ITEM: TIME, if present
  std::string kind;     ///< "ATOMS" or "ENTRIES"
  Box box;
  long box_line = 0;    ///< line of "ITEM: BOX BOUNDS"
  std::vector<std::string> columns;
  long columns_line = 0;  ///< line of "ITEM: ATOMS ..." / "ITEM: ENTRIES ..."
  std::vector<std::vector<std::string>> rows;  ///< the fields of each data line
  std::vector<long> row_line;                  ///< line number of each data line

  std::size_t size() const { return rows.size(); }
  /// Index of a column, or -1.
  int find(const std::string& name) const {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == name) return static_cast<int>(k);
    return -1;
  }
  /// The values of column `name` (finite numbers), or an InputError at its first bad line.
  std::vector<double> column(const std::string& name) const {
    const int c = find(name);
    if (c < 0)
      throw InputError(file, columns_line, "no column '" + name + "' in 'ITEM: " + kind + "'");
    std::vector<double> out(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      out[r] = finite_field(rows[r][static_cast<std::size_t>(c)], name, file, row_line[r]);
    return out;
  }
  /// The integer values of column `name`.
  std::vector<std::int64_t> integer_column(const std::string& name) const {
    const int c = find(name);
    if (c < 0)
      throw InputError(file, columns_line, "no column '" + name + "' in 'ITEM: " + kind + "'");
    std::vector<std::int64_t> out(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      out[r] = integer_field(rows[r][static_cast<std::size_t>(c)], name, file, row_line[r]);
    return out;
  }
};

namespace detail {

/// Reads lines and counts them.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InputError(path, 0, "cannot open the file");
  }
  /// The next line; false at the end of the file.
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    return true;
  }
  long number() const { return number_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  long number_ = 0;
};

inline bool starts_with(const std::string& s, const std::string& p) {
  return s.compare(0, p.size(), p) == 0;
}

/// "ITEM: BOX BOUNDS [xy xz yz] pp pp pp" and its three lines.
inline Box read_box(LineReader& in, const std::string& header) {
  const std::vector<std::string> f = split_fields(header);  // ITEM: BOX BOUNDS ...
  Box b;
  b.known = true;
  std::vector<std::string> flags(f.begin() + 3, f.end());
  if (flags.size() == 6 && flags[0] == "xy" && flags[1] == "xz" && flags[2] == "yz") {
    b.triclinic = true;
    flags.erase(flags.begin(), flags.begin() + 3);
  }
  if (flags.size() != 3)
    throw InputError(in.path(), in.number(),
                     "unsupported box line '" + header +
                         "' (expected 'ITEM: BOX BOUNDS [xy xz yz] xx yy zz')");
  for (int a = 0; a < 3; ++a) {
    const std::string& s = flags[static_cast<std::size_t>(a)];
    if (s.size() != 2) throw InputError(in.path(), in.number(), "bad boundary flag '" + s + "'");
    b.periodic[static_cast<std::size_t>(a)] = s == "pp";
  }
  double lo[3], hi[3], tilt[3] = {0, 0, 0};
  static const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    std::string line;
    if (!in.next(line))
      throw InputError(in.path(), in.number(), "truncated: the box bounds end early");
    const std::vector<std::string> v = split_fields(line);
    if (v.size() != (b.triclinic ? 3u : 2u))
      throw InputError(in.path(), in.number(),
                       std::string("box bounds of ") + names[a] + ": expected " +
                           (b.triclinic ? "3" : "2") + " numbers, found " +
                           std::to_string(v.size()));
    lo[a] = finite_field(v[0], std::string(names[a]) + "lo", in.path(), in.number());
    hi[a] = finite_field(v[1], std::string(names[a]) + "hi", in.path(), in.number());
    if (b.triclinic) tilt[a] = finite_field(v[2], "tilt", in.path(), in.number());
  }
  // Triclinic dumps give the bounding box; the tilts are xy, xz, yz (LAMMPS's dump format).
  const double xy = tilt[0], xz = tilt[1], yz = tilt[2];
  if (b.triclinic) {
    lo[0] -= std::min({0.0, xy, xz, xy + xz});
    hi[0] -= std::max({0.0, xy, xz, xy + xz});
    lo[1] -= std::min(0.0, yz);
    hi[1] -= std::max(0.0, yz);
  }
  for (int a = 0; a < 3; ++a)
    if (!(hi[a] > lo[a]))
      throw InputError(in.path(), in.number(), std::string("box: ") + names[a] + "hi <= " +
                                                   names[a] + "lo");
  b.lo = Eigen::Vector3d(lo[0], lo[1], lo[2]);
  b.H << hi[0] - lo[0], xy, xz, 0, hi[1] - lo[1], yz, 0, 0, hi[2] - lo[2];
  return b;
}

}  // namespace detail

/// Reads one snapshot of `kind` ("ATOMS" or "ENTRIES") from the dump at `path`: the one of
/// timestep `step`, or, without a step, the only one in the file. Throws InputError for a
/// malformed or truncated file, a missing step, a file with several snapshots but no step
/// chosen, and a chosen step that appears more than once (appended, overlapping dumps).
inline DumpSnapshot read_dump(const std::string& path, const std::string& kind,
                              std::optional<std::int64_t> step = std::nullopt) {
  detail::LineReader in(path);
  DumpSnapshot out;
  bool have = false;
  std::map<std::int64_t, std::pair<long, std::size_t>> seen;  // step -> (line, count)
  std::string line;
  double time_before = std::numeric_limits<double>::quiet_NaN();  // ITEM: TIME before the step
  while (in.next(line)) {
    if (blank(line)) continue;
    const std::vector<std::string> lead = split_fields(line);
    if (lead.size() == 2 && lead[0] == "ITEM:" && (lead[1] == "UNITS" || lead[1] == "TIME")) {
      const bool is_time = lead[1] == "TIME";
      if (!in.next(line))
        throw InputError(path, in.number(), "truncated after ITEM: " + lead[1]);
      if (is_time) {
        const std::vector<std::string> tf = split_fields(line);
        time_before = finite_field(tf.empty() ? line : tf[0], "time", path, in.number());
      }
      continue;
    }
    if (line.rfind("ITEM: TIMESTEP", 0) != 0)
      throw InputError(path, in.number(),
                       "expected 'ITEM: TIMESTEP' (a LAMMPS text dump), found '" + line + "'");
    DumpSnapshot snap;
    snap.file = path;
    snap.time = time_before;
    time_before = std::numeric_limits<double>::quiet_NaN();
    snap.step_line = in.number();
    if (!in.next(line)) throw InputError(path, in.number(), "truncated after ITEM: TIMESTEP");
    long long st = 0;
    const std::vector<std::string> sf = split_fields(line);
    if (sf.size() != 1 || !parse_int(sf[0], st))
      throw InputError(path, in.number(), "expected the timestep (an integer), found '" + line + "'");
    snap.step = st;
    long long count = -1;
    std::string label;  // NAME of "ITEM: NUMBER OF NAME" (a dump_modify label, or ATOMS/ENTRIES)
    // Header items up to the column line.
    while (true) {
      if (!in.next(line))
        throw InputError(path, in.number(),
                         "truncated: the snapshot of step " + std::to_string(st) + " (line " +
                             std::to_string(snap.step_line) + ") has no 'ITEM: " + kind + "' line");
      const std::vector<std::string> item = split_fields(line);
      if (!label.empty() && label != "ATOMS" && label != "ENTRIES" && snap.box.known &&
          item.size() >= 2 && item[0] == "ITEM:" && item[1] == label) {
        // The column line of a labelled dump local (it follows the box, as LAMMPS writes it).
        snap.kind = "ENTRIES";
        snap.columns.assign(item.begin() + 2, item.end());
        snap.columns_line = in.number();
        break;
      }
      if (item.size() == 2 && item[0] == "ITEM:" && item[1] == "TIME") {
        if (!in.next(line)) throw InputError(path, in.number(), "truncated after ITEM: TIME");
        snap.time = finite_field(split_fields(line).empty() ? line : split_fields(line)[0],
                                 "time", path, in.number());
      } else if (item.size() == 2 && item[0] == "ITEM:" && item[1] == "UNITS") {
        if (!in.next(line)) throw InputError(path, in.number(), "truncated after ITEM: UNITS");
      } else if (item.size() == 4 && item[0] == "ITEM:" && item[1] == "NUMBER" &&
                 item[2] == "OF") {
        label = item[3];
        if (!in.next(line)) throw InputError(path, in.number(), "truncated after the count item");
        const std::vector<std::string> cf = split_fields(line);
        if (cf.size() != 1 || !parse_int(cf[0], count) || count < 0)
          throw InputError(path, in.number(), "expected a count, found '" + line + "'");
      } else if (detail::starts_with(line, "ITEM: BOX BOUNDS")) {
        snap.box_line = in.number();
        snap.box = detail::read_box(in, line);
      } else if (detail::starts_with(line, "ITEM: ATOMS") ||
                 detail::starts_with(line, "ITEM: ENTRIES")) {
        const std::vector<std::string> f = split_fields(line);
        snap.kind = f[1];
        snap.columns.assign(f.begin() + 2, f.end());
        snap.columns_line = in.number();
        break;
      } else {
        throw InputError(path, in.number(), "unexpected line in a dump header: '" + line + "'");
      }
    }
    if (snap.kind != kind)
      throw InputError(path, snap.columns_line,
                       "this is a dump of " + snap.kind + ", expected 'ITEM: " + kind + "' (" +
                           (kind == "ATOMS" ? "a per-atom dump custom" : "a dump local") + ")");
    if (count < 0)
      throw InputError(path, snap.columns_line, "the snapshot has no 'ITEM: NUMBER OF' line");
    if (!snap.box.known) throw InputError(path, snap.columns_line, "the snapshot has no box");
    if (snap.columns.empty()) throw InputError(path, snap.columns_line, "no column names");
    const bool wanted = step ? *step == st : true;
    const auto previous = seen.find(st);
    if (previous != seen.end() && wanted)
      throw InputError(path, snap.step_line,
                       "timestep " + std::to_string(st) + " appears again (first at line " +
                           std::to_string(previous->second.first) + " with " +
                           std::to_string(previous->second.second) + " rows, here " +
                           std::to_string(count) + "): overlapping dumps; keep one of them");
    seen[st] = {snap.step_line, static_cast<std::size_t>(count)};
    if (!step && have)
      throw InputError(path, snap.step_line,
                       "the file holds several snapshots (steps " + std::to_string(out.step) +
                           ", " + std::to_string(st) + ", ...); choose one with --step");
    for (long long r = 0; r < count; ++r) {
      if (!in.next(line))
        throw InputError(path, in.number(),
                         "truncated: the snapshot of step " + std::to_string(st) + " (line " +
                             std::to_string(snap.step_line) + ") announces " +
                             std::to_string(count) + " rows, the file ends after " +
                             std::to_string(r));
      if (!wanted) continue;
      std::vector<std::string> f = split_fields(line);
      if (f.size() != snap.columns.size())
        throw InputError(path, in.number(),
                         std::to_string(f.size()) + " values, but 'ITEM: " + kind + "' (line " +
                             std::to_string(snap.columns_line) + ") names " +
                             std::to_string(snap.columns.size()) + " columns" +
                             (f.size() < snap.columns.size() ? " (truncated line?)" : ""));
      snap.rows.push_back(std::move(f));
      snap.row_line.push_back(in.number());
    }
    if (wanted && !have) {
      out = std::move(snap);
      have = true;
    }
  }
  if (!have) {
    if (step)
      throw InputError(path, 0, "no snapshot of timestep " + std::to_string(*step) +
                                    (seen.empty() ? std::string(" (the file is empty)")
                                                  : " (first step " +
                                                        std::to_string(seen.begin()->first) +
                                                        ", last " +
                                                        std::to_string(seen.rbegin()->first) + ")"));
    throw InputError(path, 0, "the file holds no snapshot");
  }
  return out;
}

}  // namespace analyze

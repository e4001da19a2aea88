#pragma once
/// @file vtk.hpp
/// @brief Minimal hand-written ASCII VTK XML writers for ParaView: PolyData (`.vtp`) pieces with
/// vertex or line cells, point/cell data arrays, and a `.pvd` collection that is updated in place.
///
/// No VTK library is used. The output is plain ASCII XML (format="ascii"), which ParaView, VTK's
/// `vtkXMLPolyDataReader` and meshio read. 2D data are written with z = 0 and 3-component vectors.
/// Files are written atomically (atomic_file.hpp), so a reader never sees a half-written file.

#include "atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dem {
namespace vtk {

/// One named data array (point or cell data). Values are stored flat, `components` per tuple.
struct DataArray {
  std::string name;
  int components = 1;
  bool integer = false;  ///< written as Int32 instead of Float64
  std::vector<double> values;
};

/// A PolyData piece: points plus either one vertex per point or explicit 2-point lines.
struct PolyData {
  std::vector<double> points;       ///< 3 per point (x, y, z)
  bool vertices = true;             ///< one vertex cell per point
  std::vector<std::int64_t> lines;  ///< 2 point ids per line cell (used when !vertices)
  std::vector<DataArray> point_data;
  std::vector<DataArray> cell_data;

  std::size_t num_points() const { return points.size() / 3; }
  std::size_t num_cells() const { return vertices ? num_points() : lines.size() / 2; }
};

/// Replaces non-finite values by 0: VTK's ASCII parser does not accept "nan"/"inf" reliably.
inline double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

/// Escapes the five XML special characters in an attribute value.
inline std::string xml_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&apos;";
        break;
      default:
        o += ch;
    }
  }
  return o;
}

namespace detail {
inline void write_array(std::ostream& os, const DataArray& a, std::size_t tuples,
                        const char* where) {
  if (a.components < 1 || a.values.size() != tuples * static_cast<std::size_t>(a.components))
    throw std::logic_error(std::string("vtk: ") + where + " array '" + a.name + "' has " +
                           std::to_string(a.values.size()) + " values, expected " +
                           std::to_string(tuples) + " x " + std::to_string(a.components));
  os << "        <DataArray type=\"" << (a.integer ? "Int32" : "Float64") << "\" Name=\""
     << xml_escape(a.name) << "\" NumberOfComponents=\"" << a.components
     << "\" format=\"ascii\">\n";
  const std::size_t per_line = a.components == 1 ? 8 : static_cast<std::size_t>(a.components);
  for (std::size_t k = 0; k < a.values.size(); ++k) {
    if (k % per_line == 0) os << "          ";
    if (a.integer)
      os << static_cast<long long>(std::llround(finite_or_zero(a.values[k])));
    else
      os << finite_or_zero(a.values[k]);
    os << ((k + 1) % per_line == 0 || k + 1 == a.values.size() ? "\n" : " ");
  }
  os << "        </DataArray>\n";
}

inline void write_ids(std::ostream& os, const char* name, const std::vector<std::int64_t>& v) {
  os << "        <DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k % 12 == 0) os << "          ";
    os << v[k] << ((k + 1) % 12 == 0 || k + 1 == v.size() ? "\n" : " ");
  }
  os << "        </DataArray>\n";
}
}  // namespace detail

/// Serialises a PolyData piece as a VTK XML `.vtp` document.
inline std::string to_vtp(const PolyData& pd) {
  if (pd.points.size() % 3 != 0) throw std::logic_error("vtk: points must have 3 components");
  if (!pd.vertices && pd.lines.size() % 2 != 0) throw std::logic_error("vtk: lines need 2 ids");
  const std::size_t np = pd.num_points(), nc = pd.num_cells();
  for (std::int64_t id : pd.lines)
    if (!pd.vertices && (id < 0 || static_cast<std::size_t>(id) >= np))
      throw std::logic_error("vtk: line point id out of range");
  std::ostringstream os;
  os << std::setprecision(10);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n"
     << "  <PolyData>\n"
     << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfVerts=\"" << (pd.vertices ? nc : 0)
     << "\" NumberOfLines=\"" << (pd.vertices ? 0 : nc)
     << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  os << "      <PointData>\n";
  for (const DataArray& a : pd.point_data) detail::write_array(os, a, np, "point");
  os << "      </PointData>\n";
  os << "      <CellData>\n";
  for (const DataArray& a : pd.cell_data) detail::write_array(os, a, nc, "cell");
  os << "      </CellData>\n";
  os << "      <Points>\n";
  detail::write_array(os, DataArray{"Points", 3, false, pd.points}, np, "point");
  os << "      </Points>\n";
  std::vector<std::int64_t> conn, offs;
  if (pd.vertices) {
    conn.resize(np);
    offs.resize(np);
    for (std::size_t k = 0; k < np; ++k) {
      conn[k] = static_cast<std::int64_t>(k);
      offs[k] = static_cast<std::int64_t>(k + 1);
    }
  } else {
    conn = pd.lines;
    offs.resize(nc);
    for (std::size_t k = 0; k < nc; ++k) offs[k] = static_cast<std::int64_t>(2 * (k + 1));
  }
  const char* block = pd.vertices ? "Verts" : "Lines";
  os << "      <" << block << ">\n";
  detail::write_ids(os, "connectivity", conn);
  detail::write_ids(os, "offsets", offs);
  os << "      </" << block << ">\n";
  os << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return os.str();
}

/// Writes a `.vtp` file (atomically).
inline void write_vtp(const std::string& path, const PolyData& pd) {
  write_file_atomic(path, to_vtp(pd));
}

/// One entry of a `.pvd` collection.
struct PvdEntry {
  double timestep = 0;
  int part = 0;
  std::string file;  ///< relative to the .pvd file
};

/// Reads the DataSet entries of a `.pvd` written by `write_pvd` (returns {} if absent).
inline std::vector<PvdEntry> read_pvd(const std::string& path) {
  std::vector<PvdEntry> out;
  std::ifstream f(path);
  if (!f) return out;
  static const std::regex re(
      "<DataSet\\s+timestep=\"([^\"]*)\"\\s+group=\"[^\"]*\"\\s+part=\"([0-9]+)\"\\s+file=\"([^\"]*"
      ")\"");
  std::string line;
  while (std::getline(f, line)) {
    std::smatch m;
    if (std::regex_search(line, m, re)) out.push_back({std::stod(m[1]), std::stoi(m[2]), m[3]});
  }
  return out;
}

/// Writes a `.pvd` collection (entries sorted by timestep, then part).
inline void write_pvd(const std::string& path, std::vector<PvdEntry> entries) {
  std::stable_sort(entries.begin(), entries.end(), [](const PvdEntry& a, const PvdEntry& b) {
    return a.timestep != b.timestep ? a.timestep < b.timestep : a.part < b.part;
  });
  std::ostringstream os;
  os << std::setprecision(10);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  for (const PvdEntry& e : entries)
    os << "    <DataSet timestep=\"" << e.timestep << "\" group=\"\" part=\"" << e.part
       << "\" file=\"" << xml_escape(e.file) << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path, os.str());
}

/// Adds (or replaces, matched by file name) entries in the `.pvd` at `path`, keeping the others.
inline void update_pvd(const std::string& path, const std::vector<PvdEntry>& add) {
  std::vector<PvdEntry> entries = read_pvd(path);
  entries.erase(std::remove_if(entries.begin(), entries.end(),
                               [&](const PvdEntry& e) {
                                 for (const PvdEntry& a : add)
                                   if (a.file == e.file) return true;
                                 return false;
                               }),
                entries.end());
  entries.insert(entries.end(), add.begin(), add.end());
  write_pvd(path, entries);
}

}  // namespace vtk
}  // namespace dem

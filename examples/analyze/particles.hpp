#pragma once
// The analyser's input, whatever its source: the particles of one snapshot and the contact
// pairs, read from LAMMPS dumps or from the generic CSV pair. Column names, conventions and the
// checks are in docs/lammps-details.md ("rollkin-analyze reference", "Bad input").
#include "csv_table.hpp"
#include "lammps_dump.hpp"
#include "text_input.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace analyze {

/// The particles of one snapshot.
struct Particles {
  std::string file;
  std::int64_t step = 0;
  long step_line = 0;  ///< line of its ITEM: TIMESTEP (0: not a dump)
  double time = std::numeric_limits<double>::quiet_NaN();
  Box box;
  long box_line = 0;
  std::vector<std::int64_t> id;
  std::vector<double> radius;
  std::vector<Eigen::Vector3d> x;   ///< position in the box (wrapped)
  std::vector<Eigen::Vector3d> xu;  ///< unwrapped position (empty if not known)
  std::vector<Eigen::Vector3d> v;   ///< velocity (empty if not read)
  std::vector<Eigen::Vector3d> omega;
  std::vector<long> line;  ///< line of each particle in `file`
  bool z_zero = true;      ///< every z, vz, omegax, omegay is 0 (looks 2D)
  std::size_t size() const { return id.size(); }
};

/// The contact pairs: p and q as the normal's direction defines them (out of p, into q).
struct Pairs {
  std::string file;
  std::int64_t step = 0;
  long step_line = 0;  ///< line of its ITEM: TIMESTEP (0: not a dump)
  Box box;
  long box_line = 0;
  std::vector<std::int64_t> p, q;
  std::vector<long> line;
  std::vector<Eigen::Vector3i> image;  ///< q's image relative to p (empty: minimum image)
  std::vector<Eigen::Vector3d> force;  ///< force on q from p (empty if not given)
  std::string p_rule;                  ///< which column is p, in words (for the output)
  std::size_t size() const { return p.size(); }
};

namespace detail {

inline std::vector<Eigen::Vector3d> zip3(const std::vector<double>& a, const std::vector<double>& b,
                                         const std::vector<double>& c) {
  std::vector<Eigen::Vector3d> out(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) out[k] = Eigen::Vector3d(a[k], b[k], c[k]);
  return out;
}

/// Three columns of a table (dump or CSV); z may be missing (filled with 0) if allowed.
template <class Table>
std::vector<Eigen::Vector3d> columns3(const Table& t, const std::string& a, const std::string& b,
                                      const std::string& c, bool z_optional) {
  const std::vector<double> va = t.column(a), vb = t.column(b);
  const std::vector<double> vc =
      (z_optional && t.find(c) < 0) ? std::vector<double>(va.size(), 0.0) : t.column(c);
  return zip3(va, vb, vc);
}

/// Wraps x into the periodic axes of the box.
inline Eigen::Vector3d wrap(const Box& b, const Eigen::Vector3d& x) {
  Eigen::Vector3d s = b.H.inverse() * (x - b.lo);
  for (int a = 0; a < 3; ++a)
    if (b.periodic[static_cast<std::size_t>(a)]) s(a) -= std::floor(s(a));
  return b.lo + b.H * s;
}

inline void check_radii(const std::vector<double>& r, const std::string& file,
                        const std::vector<long>& line) {
  for (std::size_t k = 0; k < r.size(); ++k)
    if (!(r[k] > 0)) throw InputError(file, line[k], "radius must be > 0");
}

inline void set_z_zero(Particles& p) {
  p.z_zero = true;
  for (std::size_t k = 0; k < p.size() && p.z_zero; ++k)
    p.z_zero = p.x[k].z() == 0 && (p.v.empty() || p.v[k].z() == 0) && p.omega[k].x() == 0 &&
               p.omega[k].y() == 0;
}

}  // namespace detail

/// Particles from a LAMMPS dump custom. Columns: id; radius or diameter; x y z, xs ys zs, xu yu
/// zu or xsu ysu zsu (wrapped ones preferred for the position in the box; unwrapped from
/// xu/xsu, or from x and the image flags ix iy iz); vx vy vz (if `need_v`); omegax omegay
/// omegaz. z-components may be missing if `allow_2d`. Other columns are ignored.
inline Particles lammps_particles(const std::string& path, std::optional<std::int64_t> step,
                                  bool need_v, bool allow_2d) {
  const DumpSnapshot d = read_dump(path, "ATOMS", step);
  Particles p;
  p.file = path;
  p.step = d.step;
  p.step_line = d.step_line;
  p.time = d.time;
  p.box = d.box;
  p.box_line = d.box_line;
  p.line = d.row_line;
  auto need = [&](std::initializer_list<const char*> alternatives, const std::string& what) {
    for (const char* a : alternatives)
      if (d.find(a) >= 0) return std::string(a);
    throw InputError(path, d.columns_line, "no " + what + " column in 'ITEM: ATOMS' (needed: " +
                                               what + ")");
  };
  p.id = d.integer_column(need({"id"}, "id"));
  const std::string rad = need({"radius", "diameter"}, "radius or diameter");
  p.radius = d.column(rad);
  if (rad == "diameter")
    for (double& r : p.radius) r *= 0.5;
  detail::check_radii(p.radius, path, p.line);
  const Eigen::Matrix3d& H = p.box.H;
  auto scaled = [&](std::vector<Eigen::Vector3d> s) {
    for (Eigen::Vector3d& a : s) a = p.box.lo + H * a;
    return s;
  };
  const bool zopt = allow_2d;
  if (d.find("x") >= 0)
    p.x = detail::columns3(d, "x", "y", "z", zopt);
  else if (d.find("xs") >= 0)
    p.x = scaled(detail::columns3(d, "xs", "ys", "zs", zopt));
  if (d.find("xu") >= 0)
    p.xu = detail::columns3(d, "xu", "yu", "zu", zopt);
  else if (d.find("xsu") >= 0)
    p.xu = scaled(detail::columns3(d, "xsu", "ysu", "zsu", zopt));
  else if (!p.x.empty() && d.find("ix") >= 0) {
    const std::vector<std::int64_t> ix = d.integer_column("ix"), iy = d.integer_column("iy");
    const std::vector<std::int64_t> iz =
        (zopt && d.find("iz") < 0) ? std::vector<std::int64_t>(ix.size(), 0) : d.integer_column("iz");
    p.xu.resize(p.x.size());
    for (std::size_t k = 0; k < p.x.size(); ++k)
      p.xu[k] = p.x[k] + H * Eigen::Vector3d(double(ix[k]), double(iy[k]), double(iz[k]));
  }
  if (p.x.empty() && p.xu.empty())
    throw InputError(path, d.columns_line,
                     "no position columns in 'ITEM: ATOMS' (needed: x y z, xs ys zs, xu yu zu or "
                     "xsu ysu zsu)");
  if (p.x.empty()) {
    p.x.resize(p.xu.size());
    for (std::size_t k = 0; k < p.xu.size(); ++k) p.x[k] = detail::wrap(p.box, p.xu[k]);
  }
  if (need_v) {
    need({"vx"}, "vx vy vz");
    p.v = detail::columns3(d, "vx", "vy", "vz", zopt);
  } else if (d.find("vx") >= 0) {
    p.v = detail::columns3(d, "vx", "vy", "vz", zopt);
  }
  if (zopt && d.find("omegaz") >= 0 && d.find("omegax") < 0) {
    const std::vector<double> wz = d.column("omegaz");
    p.omega = detail::zip3(std::vector<double>(wz.size(), 0.0), std::vector<double>(wz.size(), 0.0), wz);
  } else {
    need({"omegax"}, "omegax omegay omegaz");
    p.omega = detail::columns3(d, "omegax", "omegay", "omegaz", false);
  }
  detail::set_z_zero(p);
  return p;
}

/// Contact pairs from a LAMMPS dump local of compute property/local patom1 patom2 (the first two
/// columns, or the two named in `pair_columns`). p is the second (patom2, LAMMPS's j) and q the
/// first (patom1, i): LAMMPS's normal (x_i − x_j)/r points from j to i. Optional force columns
/// (the force on i from j, e.g. compute pair/local fx fy fz). Other columns are ignored.
inline Pairs lammps_pairs(const std::string& path, std::optional<std::int64_t> step,
                          const std::vector<std::string>& pair_columns,
                          const std::vector<std::string>& force_columns) {
  const DumpSnapshot d = read_dump(path, "ENTRIES", step);
  Pairs c;
  c.file = path;
  c.step = d.step;
  c.step_line = d.step_line;
  c.box = d.box;
  c.box_line = d.box_line;
  c.line = d.row_line;
  if (d.columns.size() < 2)
    throw InputError(path, d.columns_line, "a contact dump needs two id columns");
  const std::string first = pair_columns.empty() ? d.columns[0] : pair_columns.at(0);
  const std::string second = pair_columns.empty() ? d.columns[1] : pair_columns.at(1);
  c.q = d.integer_column(first);
  c.p = d.integer_column(second);
  c.p_rule = "p = the atom of column '" + second + "' (patom2: LAMMPS's j), q = '" + first +
             "' (patom1: i); LAMMPS's normal (x_i - x_j)/r points from j to i, rollkin's out of "
             "p into q";
  if (!force_columns.empty()) {
    if (force_columns.size() != 3)
      throw InputError(path, d.columns_line, "--force-columns needs three column names");
    c.force = detail::columns3(d, force_columns[0], force_columns[1], force_columns[2], false);
  }
  return c;
}

/// Particles from the generic CSV (columns id, radius, x, y[, z], vx, vy[, vz], omegaz or
/// omegax, omegay, omegaz; others ignored). Positions are taken as given (neither wrapped nor
/// unwrapped: for finite differences they must be continuous). 2D if there is no z column.
inline Particles csv_particles(const std::string& path, const Box& box, bool need_v) {
  const CsvTable t = read_csv(path);
  Particles p;
  p.file = path;
  p.box = box;
  p.line = t.row_line;
  p.id = t.integer_column("id");
  p.radius = t.column("radius");
  detail::check_radii(p.radius, path, p.line);
  const bool three = t.has("z");
  p.x = detail::columns3(t, "x", "y", "z", !three);
  p.xu = p.x;
  if (need_v || t.has("vx")) p.v = detail::columns3(t, "vx", "vy", "vz", !three);
  if (three) {
    p.omega = detail::columns3(t, "omegax", "omegay", "omegaz", false);
  } else {
    const std::vector<double> wz = t.column("omegaz");
    p.omega = detail::zip3(std::vector<double>(wz.size(), 0.0), std::vector<double>(wz.size(), 0.0), wz);
  }
  detail::set_z_zero(p);
  return p;
}

/// Contact pairs from the generic CSV (columns id_p, id_q; optional integer image ix, iy[, iz]
/// of q relative to p; optional force fx, fy[, fz] on q from p; others ignored).
inline Pairs csv_pairs(const std::string& path) {
  const CsvTable t = read_csv(path);
  Pairs c;
  c.file = path;
  c.line = t.row_line;
  c.p = t.integer_column("id_p");
  c.q = t.integer_column("id_q");
  c.p_rule = "p = column id_p, q = column id_q (n points out of p into q)";
  if (t.has("ix")) {
    const std::vector<std::int64_t> ix = t.integer_column("ix"), iy = t.integer_column("iy");
    const std::vector<std::int64_t> iz =
        t.has("iz") ? t.integer_column("iz") : std::vector<std::int64_t>(ix.size(), 0);
    c.image.resize(ix.size());
    for (std::size_t k = 0; k < ix.size(); ++k)
      c.image[k] = Eigen::Vector3i(int(ix[k]), int(iy[k]), int(iz[k]));
  }
  if (t.has("fx")) c.force = detail::columns3(t, "fx", "fy", "fz", !t.has("fz"));
  return c;
}

}  // namespace analyze

#pragma once
/// @file state_files.hpp
/// @brief The per-state output files of analysis.hpp's analyse_state, as text: the contacts and
/// particles CSVs, the particles' and contacts' VTK PolyData and the state's JSON metadata, with
/// the options (AnalysisOptions) that choose their columns (ids, modes, digits, JSON members).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "measure.hpp"
#include "snapshot.hpp"
#include "table.hpp"
#include "vtk.hpp"

namespace dem {

/// What analyse_state computes and writes beyond the driver's defaults.
struct AnalysisOptions {
  MeasureOptions measure;            ///< per-contact options (modes, Type 2)
  std::vector<std::int64_t> ids;     ///< particle ids written instead of the indices (if given)
  /// Extra members of state_<label>.json: key and the member's JSON text (already encoded).
  std::vector<std::pair<std::string, std::string>> json;
  /// Time of the state in states.pvd (NaN: −strain, the driver's choice).
  double pvd_time = std::numeric_limits<double>::quiet_NaN();
  int digits = 10;  ///< significant digits of the contacts and particles CSVs (17: round trip)
};

namespace detail {

/// Embeds a Dim-vector in 3D (z = 0 in 2D).
template <int Dim>
Eigen::Vector3d to3(const Vec<Dim>& v) {
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  o.head<Dim>() = v;
  return o;
}
/// A rotation (scalar about e3 in 2D) as a 3-vector.
template <int Dim>
Eigen::Vector3d rot3(const Rot<Dim>& r) {
  if constexpr (Dim == 2)
    return Eigen::Vector3d(0, 0, r(0));
  else
    return r;
}

inline void push3(std::vector<double>& v, const Eigen::Vector3d& a) {
  v.push_back(a.x());
  v.push_back(a.y());
  v.push_back(a.z());
}

template <int Dim>
void append_vec(std::ostringstream& os, const Vec<Dim>& v, int digits) {
  for (int k = 0; k < Dim; ++k) os << "," << csv_value(v(k), digits);
}
inline const char* axis(int k) { return k == 0 ? "x" : k == 1 ? "y" : "z"; }
/// The id written for particle k: its id if ids are given, else its index.
inline std::int64_t particle_id(const AnalysisOptions& opt, std::int64_t k) {
  return opt.ids.empty() ? k : opt.ids[static_cast<std::size_t>(k)];
}
inline void append_header(std::ostringstream& os, const char* name, int dim) {
  for (int k = 0; k < dim; ++k) os << "," << name << "_" << axis(k);
}

template <int Dim>
std::string contacts_csv(const StateIncrement<Dim>& s, const std::vector<ContactMeasures<Dim>>& ms,
                         const AnalysisOptions& opt) {
  const int d = opt.digits;
  std::ostringstream os;
  os << (opt.ids.empty() ? "i,j" : "id_p,id_q");
  append_header(os, "image", Dim);
  append_header(os, "n", Dim);
  append_header(os, "xc", Dim);
  os << ",overlap,fn,ft,sliding,def_n";
  append_header(os, "def_t", Dim);
  append_header(os, "type1xn", Dim);
  if (Dim == 3) os << ",twist";
  append_header(os, "type2", Dim);
  append_header(os, "type3", Dim);
  os << ",type2_rate,type3_rate";
  const bool shaped = !s.semi_axes.empty();
  if (shaped) os << ",r_eff";
  if (opt.measure.modes) {
    append_header(os, "t1", Dim);
    for (const std::string& name : mode_names<Dim>()) os << ",mode_" << name;
  }
  os << ",status\n";
  const double len_scale = s.mean_diameter * std::abs(s.d_eps);
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const ContactRecord<Dim>& c = s.contacts[k];
    const ContactMeasures<Dim>& m = ms[k];
    os << particle_id(opt, c.i) << "," << particle_id(opt, c.j);
    for (int a = 0; a < Dim; ++a) os << "," << c.image(a);
    append_vec<Dim>(os, m.n, d);
    append_vec<Dim>(os, m.x_c, d);
    os << "," << csv_value(m.overlap, d) << "," << csv_value(c.force_n.norm(), d) << ","
       << csv_value(c.force_t.norm(), d) << "," << (c.sliding ? 1 : 0) << "," << csv_value(m.def_n, d);
    append_vec<Dim>(os, m.def_t, d);
    append_vec<Dim>(os, m.type1_x_n, d);
    if (Dim == 3) os << "," << csv_value(m.twist, d);
    append_vec<Dim>(os, m.type2, d);
    append_vec<Dim>(os, m.type3, d);
    os << "," << csv_value(m.type2_ok ? m.type2.norm() / len_scale : NAN, d) << ","
       << csv_value(m.type3_ok ? m.type3.norm() / len_scale : NAN, d);
    if (shaped) os << "," << csv_value(m.r_eff, d);
    if (opt.measure.modes) {
      append_vec<Dim>(os, m.t1, d);
      for (int y = 0; y < mode_count<Dim>; ++y) os << "," << csv_value(m.modes(y), d);
    }
    os << "," << m.status << "\n";
  }
  return os.str();
}

/// The rotation body → global as a unit quaternion (w, x, y, z), w ≥ 0 (2D: about e3).
template <int Dim>
Eigen::Vector4d quaternion_wxyz(const Mat<Dim>& R) {
  Eigen::Matrix3d R3 = Eigen::Matrix3d::Identity();
  R3.topLeftCorner<Dim, Dim>() = R;
  const Eigen::Quaterniond q(R3);
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  return sign * Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()) + Eigen::Vector4d::Zero();  // no −0
}

template <int Dim>
std::string particles_csv(const StateIncrement<Dim>& s, const AnalysisOptions& opt) {
  const int d = opt.digits;
  std::ostringstream os;
  const int nr = Dim == 2 ? 1 : 3;
  os << "id";
  append_header(os, "x", Dim);
  os << ",radius";
  append_header(os, "v", Dim);
  if (Dim == 2)
    os << ",spin";
  else
    append_header(os, "spin", 3);
  append_header(os, "du", Dim);
  if (Dim == 2)
    os << ",dtheta";
  else
    append_header(os, "dtheta", 3);
  const bool shaped = !s.semi_axes.empty();
  if (shaped) {  // the semi-axes and the orientation (2D: the angle; 3D: the unit quaternion)
    append_header(os, "semi_axis", Dim);
    os << (Dim == 2 ? ",angle" : ",q_w,q_x,q_y,q_z");
  }
  const bool ovals = !s.ovals.empty();
  if (ovals) os << ",r1,r2";  // the ovals' end and side arc radii (shapes/oval.hpp)
  os << ",contacts\n";
  const std::vector<int> count = contact_counts(s.x.size(), s.contacts);
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    os << particle_id(opt, static_cast<std::int64_t>(p));
    append_vec<Dim>(os, s.x[p], d);
    os << "," << csv_value(s.radius[p], d);
    append_vec<Dim>(os, s.velocity.empty() ? Vec<Dim>::Zero().eval() : s.velocity[p], d);
    for (int a = 0; a < nr; ++a) os << "," << csv_value(s.spin.empty() ? 0.0 : s.spin[p](a), d);
    append_vec<Dim>(os, s.du[p], d);
    for (int a = 0; a < nr; ++a) os << "," << csv_value(s.dtheta[p](a), d);
    if (shaped) {
      append_vec<Dim>(os, s.semi_axes[p], d);
      if constexpr (Dim == 2) {
        os << "," << csv_value(std::atan2(s.orientation[p](1, 0), s.orientation[p](0, 0)), d);
      } else {
        const Eigen::Vector4d qt = quaternion_wxyz<Dim>(s.orientation[p]);
        for (int a = 0; a < 4; ++a) os << "," << csv_value(qt(a), d);
      }
    }
    if (ovals) os << "," << csv_value(s.ovals[p].r1, d) << "," << csv_value(s.ovals[p].r2, d);
    os << "," << count[p] << "\n";
  }
  return os.str();
}

template <int Dim>
vtk::PolyData particles_vtp(const StateIncrement<Dim>& s, const AnalysisOptions& opt) {
  vtk::PolyData pd;
  pd.vertices = true;
  vtk::DataArray id{"id", 1, true, {}}, rad{"radius", 1, false, {}}, vel{"velocity", 3, false, {}},
      spin{"spin", 3, false, {}}, du{"du", 3, false, {}}, dth{"dtheta", 3, false, {}},
      cnt{"contacts", 1, true, {}};
  const std::vector<int> count = contact_counts(s.x.size(), s.contacts);
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    push3(pd.points, to3<Dim>(s.x[p]));
    id.values.push_back(double(particle_id(opt, static_cast<std::int64_t>(p))));
    rad.values.push_back(s.radius[p]);
    push3(vel.values,
          s.velocity.empty() ? Eigen::Vector3d::Zero().eval() : to3<Dim>(s.velocity[p]));
    push3(spin.values, s.spin.empty() ? Eigen::Vector3d::Zero().eval() : rot3<Dim>(s.spin[p]));
    push3(du.values, to3<Dim>(s.du[p]));
    push3(dth.values, rot3<Dim>(s.dtheta[p]));
    cnt.values.push_back(count[p]);
  }
  pd.point_data = {id, rad, vel, spin, du, dth, cnt};
  if (!s.semi_axes.empty()) {
    // ParaView: Tensor Glyph on shape_tensor = R diag(A) Rᵀ (a sphere source, scaled by its
    // eigenvalues) draws each ellipse/ellipsoid; Glyph oriented by major_axis draws arrows.
    vtk::DataArray axes{"semi_axes", 3, false, {}}, quat{"orientation", 4, false, {}},
        tensor{"shape_tensor", 9, false, {}}, major{"major_axis", 3, false, {}};
    for (std::size_t p = 0; p < s.x.size(); ++p) {
      Eigen::Vector3d a = Eigen::Vector3d::Zero();
      a.head<Dim>() = s.semi_axes[p];
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      R.topLeftCorner<Dim, Dim>() = s.orientation[p];
      push3(axes.values, a);
      const Eigen::Vector4d qt = quaternion_wxyz<Dim>(s.orientation[p]);
      for (int k = 0; k < 4; ++k) quat.values.push_back(qt(k));
      const Eigen::Matrix3d T = R * a.asDiagonal() * R.transpose();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) tensor.values.push_back(T(r, c));
      Eigen::Index k = 0;
      a.maxCoeff(&k);
      push3(major.values, a(k) * R.col(k));
    }
    pd.point_data.insert(pd.point_data.end(), {axes, quat, tensor, major});
  }
  if (!s.ovals.empty()) {  // the ovals' end and side arc radii: with semi_axes, the whole outline
    vtk::DataArray r1{"r1", 1, false, {}}, r2{"r2", 1, false, {}};
    for (const shapes::Oval& o : s.ovals) {
      r1.values.push_back(o.r1);
      r2.values.push_back(o.r2);
    }
    pd.point_data.insert(pd.point_data.end(), {r1, r2});
  }
  return pd;
}

template <int Dim>
vtk::PolyData contacts_vtp(const StateIncrement<Dim>& s, const std::vector<ContactMeasures<Dim>>& ms,
                           const AnalysisOptions& opt) {
  vtk::PolyData pd;
  pd.vertices = false;
  using A = vtk::DataArray;
  A ai{"i", 1, true, {}}, aj{"j", 1, true, {}}, fnv{"force_n", 3, false, {}},
      ftv{"force_t", 3, false, {}}, fn{"fn", 1, false, {}}, ft{"ft", 1, false, {}},
      sl{"sliding", 1, true, {}}, ov{"overlap", 1, false, {}}, nv{"normal", 3, false, {}},
      xc{"contact_point", 3, false, {}}, dn{"deformation_normal", 1, false, {}},
      dt{"deformation_tangential", 3, false, {}}, t1{"type1_cross_n", 3, false, {}},
      tw{"twist", 1, false, {}}, t2{"type2", 3, false, {}}, t3{"type3", 3, false, {}},
      r3{"type3_rate", 1, false, {}}, st{"status_ok", 1, true, {}};
  const double len_scale = s.mean_diameter * std::abs(s.d_eps);
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const ContactRecord<Dim>& c = s.contacts[k];
    const ContactMeasures<Dim>& m = ms[k];
    push3(pd.points, to3<Dim>(m.x_p));
    push3(pd.points, to3<Dim>(m.x_q));  // the image position for a contact across the boundary
    pd.lines.push_back(static_cast<std::int64_t>(2 * k));
    pd.lines.push_back(static_cast<std::int64_t>(2 * k + 1));
    ai.values.push_back(double(particle_id(opt, c.i)));
    aj.values.push_back(double(particle_id(opt, c.j)));
    push3(fnv.values, to3<Dim>(c.force_n));
    push3(ftv.values, to3<Dim>(c.force_t));
    fn.values.push_back(c.force_n.norm());
    ft.values.push_back(c.force_t.norm());
    sl.values.push_back(c.sliding ? 1 : 0);
    ov.values.push_back(m.overlap);
    push3(nv.values, to3<Dim>(m.n));
    push3(xc.values, to3<Dim>(m.x_c));
    dn.values.push_back(m.def_n);
    push3(dt.values, to3<Dim>(m.def_t));
    push3(t1.values, to3<Dim>(m.type1_x_n));
    tw.values.push_back(m.twist);
    push3(t2.values, to3<Dim>(m.type2));
    push3(t3.values, to3<Dim>(m.type3));
    r3.values.push_back(m.type3_ok ? m.type3.norm() / len_scale : 0.0);
    st.values.push_back(m.ok() ? 1 : 0);
  }
  pd.cell_data = {ai, aj, fnv, ftv, fn, ft, sl, ov, nv, xc, dn, dt, t1};
  if (Dim == 3) pd.cell_data.push_back(tw);
  pd.cell_data.insert(pd.cell_data.end(), {t2, t3, r3, st});
  return pd;
}

inline std::string json_number(double v) { return std::isfinite(v) ? csv_value(v) : "null"; }
inline std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

template <int Dim>
std::string state_json(const StateIncrement<Dim>& s, const StateSummary& r,
                       const std::string& label, const AnalysisOptions& opt) {
  std::ostringstream os;
  os << "{\n  \"label\": " << json_string(label) << ",\n  \"dim\": " << Dim
     << ",\n  \"vertical_axis\": " << Dim - 1 << ",\n  \"strain\": " << json_number(s.strain)
     << ",\n  \"d_eps\": " << json_number(s.d_eps)
     << ",\n  \"mean_diameter\": " << json_number(s.mean_diameter)
     << ",\n  \"p0\": " << json_number(s.p0) << ",\n  \"q_over_p0\": " << json_number(s.q_over_p0)
     << ",\n  \"void_ratio\": " << json_number(s.void_ratio)
     << ",\n  \"particles\": " << r.particles << ",\n  \"contacts\": " << r.contacts
     << ",\n  \"cell\": [";
  for (int a = 0; a < Dim; ++a) {  // rows of the cell matrix (columns = cell edges)
    os << (a ? ", [" : "[");
    for (int b = 0; b < Dim; ++b) os << (b ? ", " : "") << json_number(s.cell(a, b));
    os << "]";
  }
  os << "],\n  \"files\": {\"contacts_csv\": \"contacts_" << label << ".csv\", \"particles_csv\": "
     << "\"particles_" << label << ".csv\", \"particles_vtp\": \"particles_" << label
     << ".vtp\", \"contacts_vtp\": \"contacts_" << label << ".vtp\"}";
  for (const auto& kv : opt.json) os << ",\n  " << json_string(kv.first) << ": " << kv.second;
  os << "\n}\n";
  return os.str();
}

}  // namespace detail

}  // namespace dem

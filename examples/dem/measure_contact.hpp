#pragma once
/// @file measure_contact.hpp
/// @brief The measuring half of the analysis, per contact: rollkin's measures at one contact of
/// two disks, spheres, ellipses or ellipsoids (their statistics: measure.hpp). No file output,
/// and nothing of the driver's engine: the input of a contact is plain data (centres, radii, the
/// motion of the pair) that any code can fill: the driver through analysis.hpp, a LAMMPS dump
/// reader, an in-situ LAMMPS compute.
///
/// Contact geometry (the choices made here, applied identically to every contact):
/// - p and q are the two particles; x_q is the centre of the image of q that touches p (its
///   periodic shift included); the reference points are the centres.
/// - normal, overlap and contact point are those of pair_geometry.hpp (the driver's contact law
///   uses the same rule): n = (x_q − x_p)/|x_q − x_p| outward from p, δ = r_p + r_q − |x_q − x_p|,
///   x^c = x_p + (r_p − δ/2) n, mid-way in the overlap. The lever arms r^p = (r_p − δ/2) n and
///   r^q = −(r_q − δ/2) n then differ from the curvature radii by δ/2, so Type 2 = −Type 3 only
///   up to O(δ/r) (theory §4); the tables report that difference.
/// - curvatures K = −P/r of spheres (theory §1, §3.6): the measures are rollkin's closed forms for
///   spheres and disks (`make_sphere_contact_at` on this contact point, spheres.hpp), equal to the
///   general path's with K^p = sphere_curvature(r_p, n), K^q = sphere_curvature(r_q, n) to rounding.
/// - a contact with overlap δ < −10⁻³ (r_p + r_q) is flagged "geometry:separated" (not measured).
/// - curved shapes (ellipses, ellipsoids; `ContactInput::curved`): normal, overlap, contact point
///   and the curvature tensors K^p, K^q are the contact solver's (docs/shapes.md), and the
///   measures come from the library's general path (`make_contact`, theory §3.6); r_p, r_q are
///   then the bounding radii, used only by the separation test.
/// - motion: displacements du and rotations dθ of both particles over an increment (2D: dθ a
///   scalar about e3); q's are those of its touching image (in a deforming periodic cell the
///   image also moves with the cell). Every measure is linear in the motion, so velocities and
///   spins in give rates out.
///
/// Users: the driver (analysis.hpp), the dump analyser (examples/analyze) and the in-situ LAMMPS
/// compute (examples/lammps). Each fills ContactInput and calls measure_contact, the one place
/// where the library is called per contact.
#include "pair_geometry.hpp"
#include "types.hpp"

#include <rollkin/rollkin.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace dem {

/// A contact whose gap exceeds this fraction of r_p + r_q is reported as "geometry:separated"
/// (status != ok) and left out of the statistics: the particles do not touch, which points to a
/// wrong image vector in the contact list.
inline constexpr double kSeparatedTolerance = 1e-3;

/// Which optional measures measure_contact computes.
struct MeasureOptions {
  bool type2 = true;   ///< the Type 2 vector (and its status)
  bool modes = false;  ///< the mode coordinates (decompose: Type 3 rolling, Option C, tangent_basis(n))
};

/// Number of mode coordinates: 12 in 3D, 6 in 2D (theory §6, §8).
template <int Dim>
inline constexpr int mode_count = rollkin::motion_dim(Dim);

/// Names of the mode coordinates, in the order of rollkin's decompose (`rollkin::mode_names`).
template <int Dim>
const std::vector<std::string>& mode_names() {
  static const std::vector<std::string> names = [] {
    const auto a = rollkin::mode_names<Dim>();
    return std::vector<std::string>(a.begin(), a.end());
  }();
  return names;
}

/// What the measures need at one contact (see the file comment).
template <int Dim>
struct ContactInput {
  Vec<Dim> x_p = Vec<Dim>::Zero();       ///< centre of p
  Vec<Dim> x_q = Vec<Dim>::Zero();       ///< centre of q's image touching p
  double r_p = 0, r_q = 0;               ///< radii
  Vec<Dim> du_p = Vec<Dim>::Zero();      ///< displacement (or velocity) of p's centre
  Vec<Dim> du_q = Vec<Dim>::Zero();      ///< the same for q's image
  Rot<Dim> dtheta_p = Rot<Dim>::Zero();  ///< rotation (or spin) of p
  Rot<Dim> dtheta_q = Rot<Dim>::Zero();  ///< rotation (or spin) of q
  /// Curved shapes: the contact solver's geometry, used instead of the spheres' rule.
  bool curved = false;
  Vec<Dim> x_c = Vec<Dim>::Zero();       ///< contact point (curved)
  Vec<Dim> n = Vec<Dim>::Zero();         ///< unit common normal, outward from p (curved)
  double overlap = 0;                    ///< overlap along n (curved)
  Mat<Dim> K_p = Mat<Dim>::Zero();       ///< curvature tensor of p at the contact (theory §1)
  Mat<Dim> K_q = Mat<Dim>::Zero();       ///< the same for q
  std::string failure;                   ///< curved: why the solver gave no contact ("": it did)
};

/// Every rollkin measure at one contact (raw, not normalised).
template <int Dim>
struct ContactMeasures {
  Vec<Dim> x_p = Vec<Dim>::Zero();               ///< centre of p
  Vec<Dim> x_q = Vec<Dim>::Zero();               ///< centre of q's image touching p
  Vec<Dim> n = Vec<Dim>::Zero();                 ///< unit normal, outward from p
  Vec<Dim> x_c = Vec<Dim>::Zero();               ///< contact point (mid-overlap)
  double overlap = 0;                            ///< δ = r_p + r_q − |l|
  double def_n = NAN;                            ///< n·du^def (> 0: surfaces separate)
  Vec<Dim> def_t = Vec<Dim>::Constant(NAN);      ///< P du^def (tangential deformation, sliding)
  Vec<Dim> type1_x_n = Vec<Dim>::Constant(NAN);  ///< Type 1 rolling × n = dθ^rel × n
  double twist = NAN;                            ///< dθ^rel·n (3D only; NaN in 2D)
  Vec<Dim> type2 = Vec<Dim>::Constant(NAN);      ///< Type 2 vector (rollkin's geometric basis)
  Vec<Dim> type3 = Vec<Dim>::Constant(NAN);      ///< Type 3 rolling du^roll,3
  double r_eff = NAN;                            ///< effective radius (pair_geometry.hpp)
  /// Mode coordinates (MeasureOptions::modes; NaN otherwise) on the basis (t1, n × t1).
  Eigen::Matrix<double, mode_count<Dim>, 1> modes =
      Eigen::Matrix<double, mode_count<Dim>, 1>::Constant(NAN);
  Vec<Dim> t1 = Vec<Dim>::Constant(NAN);         ///< first tangent of the modes' basis
  bool geometry_ok = false;                      ///< contact built (n defined, make_sphere_contact_at ok)
  bool type2_ok = false;                         ///< Type 2 computed, status ok
  bool type3_ok = false;
  bool modes_ok = false;                         ///< modes computed, status ok
  bool type2_wanted = true;                      ///< MeasureOptions::type2 of the call
  bool modes_wanted = false;                     ///< MeasureOptions::modes of the call
  std::string status = "ok";  ///< "ok", or the first failure as "<step>:<status>"
  /// Every measure asked for was computed.
  bool ok() const {
    return geometry_ok && type3_ok && (type2_ok || !type2_wanted) && (modes_ok || !modes_wanted);
  }
};

/// The library's general contact of a curved input (`ContactInput::curved`: rollkin::make_contact
/// on the solver's x^c, n, K^p, K^q), or none with the reason in `why`: "solver:<status>",
/// "geometry:separated" (kSeparatedTolerance) or "contact:<status>". measure_contact's curved
/// path and the in-situ probe (insitu.hpp) both build their contacts here.
template <int Dim>
std::optional<rollkin::Contact<double, Dim>> curved_contact(const ContactInput<Dim>& in,
                                                            std::string& why) {
  if (!in.failure.empty()) {
    why = "solver:" + in.failure;
    return std::nullopt;
  }
  if (in.overlap < -kSeparatedTolerance * (in.r_p + in.r_q)) {
    why = "geometry:separated";
    return std::nullopt;
  }
  const auto contact = rollkin::make_contact(in.x_p, in.x_q, in.x_c, in.n, in.K_p, in.K_q);
  if (!contact.ok()) {
    why = std::string("contact:") + rollkin::status_name(contact.status());
    return std::nullopt;
  }
  return contact.value();
}

namespace detail {

/// Every measure of one contact `geo` (a SphereContact or a general Contact) into `out`.
template <int Dim, class Geometry>
void fill_measures(const Geometry& geo, const rollkin::PairMotion<double, Dim>& m,
                   const MeasureOptions& opt, ContactMeasures<Dim>& out) {
  out.def_n = rollkin::normal_deformation(geo, m);
  out.def_t = rollkin::tangential_deformation(geo, m);
  out.type1_x_n = rollkin::rolling_type1_cross_n(geo, m);      // 2D: dθ^rel perp(n)
  if constexpr (Dim == 3) out.twist = rollkin::twist(geo, m);  // no twist in 2D
  const auto t3 = rollkin::rolling_type3(geo, m);
  out.type3_ok = t3.ok();
  if (t3.ok())
    out.type3 = t3.value();
  else if (out.status == "ok")
    out.status = std::string("type3:") + rollkin::status_name(t3.status());
  if (opt.type2) {
    const auto t2 = rollkin::rolling_type2_vector(geo, m);
    out.type2_ok = t2.ok();
    if (t2.ok())
      out.type2 = t2.value();
    else if (out.status == "ok")
      out.status = std::string("type2:") + rollkin::status_name(t2.status());
  }
  if (opt.modes) {
    const auto y = rollkin::decompose(geo, m);
    out.modes_ok = y.ok();
    if (y.ok()) {
      out.modes = y.value().y;
      out.t1 = y.value().basis.matrix.col(0);
    } else if (out.status == "ok") {
      out.status = std::string("modes:") + rollkin::status_name(y.status());
    }
  }
}

/// measure_contact for curved shapes: the solver's geometry, the library's general path.
template <int Dim>
ContactMeasures<Dim> measure_curved(const ContactInput<Dim>& in, const MeasureOptions& opt,
                                    ContactMeasures<Dim>& out) {
  out.n = in.n;
  out.x_c = in.x_c;
  out.overlap = in.overlap;
  const auto contact = curved_contact<Dim>(in, out.status);
  if (!contact) return out;
  out.geometry_ok = true;
  out.r_eff = effective_radius<Dim>(in.K_p, in.K_q);
  const rollkin::PairMotion<double, Dim> m{in.du_p, in.du_q, in.dtheta_p, in.dtheta_q};
  fill_measures<Dim>(*contact, m, opt, out);
  return out;
}

}  // namespace detail

/// Computes every rollkin measure at one contact (see the file comment for the geometry).
/// Never throws for degenerate geometry: failures are reported in `status`. Type 2 (unless
/// switched off) and the modes (if switched on) follow `opt`.
template <int Dim>
ContactMeasures<Dim> measure_contact(const ContactInput<Dim>& in, const MeasureOptions& opt = {}) {
  static_assert(Dim == 2 || Dim == 3, "Dim must be 2 or 3");
  ContactMeasures<Dim> out;
  out.type2_wanted = opt.type2;
  out.modes_wanted = opt.modes;
  out.x_p = in.x_p;
  out.x_q = in.x_q;
  if (in.curved) return detail::measure_curved<Dim>(in, opt, out);
  const Vec<Dim> l = out.x_q - out.x_p;
  const double len = l.norm();
  const double ri = in.r_p, rj = in.r_q;
  out.overlap = overlap(ri, rj, len);
  if (!(len > 0) || !(ri > 0) || !(rj > 0)) {
    out.status = "geometry:coincident_or_bad_radius";
    return out;
  }
  const PairGeometry<Dim> g = pair_geometry<Dim>(l / len, len, ri, rj);
  out.n = g.n;
  if (out.overlap < -kSeparatedTolerance * (ri + rj)) {
    out.status = "geometry:separated";  // not touching: most likely a wrong image vector
    return out;
  }
  out.x_c = g.contact_point(out.x_p);
  // Spheres/disks: rollkin's closed forms (spheres.hpp, theory §3.6), on this contact point.
  const auto contact = rollkin::make_sphere_contact_at(out.x_p, out.x_q, ri, rj, out.x_c);
  if (!contact.ok()) {
    out.status = std::string("sphere_contact:") + rollkin::status_name(contact.status());
    return out;
  }
  out.geometry_ok = true;
  out.r_eff = ri * rj / (ri + rj);  // R*
  const rollkin::PairMotion<double, Dim> m{in.du_p, in.du_q, in.dtheta_p, in.dtheta_q};
  detail::fill_measures<Dim>(contact.value(), m, opt, out);
  return out;
}

}  // namespace dem

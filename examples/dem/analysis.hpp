#pragma once
/// @file analysis.hpp
/// @brief Analysis of one of the driver's measured states (`StateIncrement`): each contact
/// handed to the measures of measure.hpp, the summary row of the paper's tables, and the
/// per-state output files (CSV, VTK XML, metadata; their text: state_files.hpp).
///
/// The adapter: contact (i, j, image) of the state is p = particle i and q = the image of j
/// that touches i, at x[j] + cell·image; q's image moves with the cell, du^q = du[j] +
/// d_cell·image, and dθ^q = dtheta[j]. Ellipses and ellipsoids (a state with semi-axes): the
/// contact's normal, overlap, point and curvature tensors come from the contact solver
/// (shapes/ellipsoid_contact.hpp, from the centre line) at the start of the increment; ovals (a
/// state with `ovals`): from their closed-form contact (shapes/oval.hpp).
///
/// Files written per state into out_dir (label = s.label, sanitised to [A-Za-z0-9_-]):
/// `contacts_<label>.csv`, `particles_<label>.csv`, `particles_<label>.vtp`,
/// `contacts_<label>.vtp`, `state_<label>.json`, and `states.pvd` (updated: one time step per
/// state, time = −strain; part 0 = particles, part 1 = contacts).
///
/// The same code writes the dump analyser's files (examples/analyze), which fills a
/// StateIncrement from a dump and passes AnalysisOptions: particle ids instead of indices
/// (columns id_p, id_q), the mode coordinates, Type 2 off, and its conventions in the JSON.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "atomic_file.hpp"
#include "measure.hpp"
#include "shaped_contact.hpp"
#include "snapshot.hpp"
#include "state_files.hpp"
#include "table.hpp"
#include "vtk.hpp"

namespace dem {
namespace detail {

/// The label as a file-name part: [A-Za-z0-9_-] only ("state" if empty).
inline std::string sanitize_label(const std::string& s) {
  std::string o = s.empty() ? std::string("state") : s;
  for (char& c : o)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  return o;
}

template <int Dim>
void check_state(const StateIncrement<Dim>& s, const AnalysisOptions& opt) {
  const std::size_t n = s.x.size();
  auto need = [&](std::size_t got, const char* what, bool optional) {
    if (got != n && !(optional && got == 0))
      throw std::invalid_argument(std::string("analyse_state: '") + what + "' has " +
                                  std::to_string(got) + " entries for " + std::to_string(n) +
                                  " particles");
  };
  need(s.radius.size(), "radius", false);
  need(s.du.size(), "du", false);
  need(s.dtheta.size(), "dtheta", false);
  need(s.velocity.size(), "velocity", true);
  need(s.spin.size(), "spin", true);
  need(opt.ids.size(), "ids", true);
  need(s.semi_axes.size(), "semi_axes", true);
  need(s.orientation.size(), "orientation", s.semi_axes.empty());
  need(s.ovals.size(), "ovals", true);
  need(s.oval_angle.size(), "oval_angle", s.ovals.empty());
  if (!s.ovals.empty() && (Dim != 2 || s.semi_axes.empty()))
    throw std::invalid_argument("analyse_state: 'ovals' needs Dim = 2 and 'semi_axes'");
  if (!(s.mean_diameter > 0) || !std::isfinite(s.mean_diameter))
    throw std::invalid_argument("analyse_state: mean_diameter must be > 0");
  if (!(std::abs(s.d_eps) > 0) || !std::isfinite(s.d_eps))
    throw std::invalid_argument("analyse_state: d_eps must be non-zero (rates are per |dε|)");
  for (const ContactRecord<Dim>& c : s.contacts)
    if (c.i < 0 || c.j < 0 || static_cast<std::size_t>(c.i) >= n ||
        static_cast<std::size_t>(c.j) >= n)
      throw std::invalid_argument("analyse_state: contact (" + std::to_string(c.i) + ", " +
                                  std::to_string(c.j) + ") refers to a missing particle");
}

}  // namespace detail

/// The measures' input for contact c of the state (see the file comment).
template <int Dim>
ContactInput<Dim> contact_input(const StateIncrement<Dim>& s, const ContactRecord<Dim>& c) {
  const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
  const Vec<Dim> image = c.image.template cast<double>();
  ContactInput<Dim> in;
  in.x_p = s.x[i];
  in.x_q = s.x[j] + s.cell * image;
  in.r_p = s.radius[i];
  in.r_q = s.radius[j];
  in.du_p = s.du[i];
  in.du_q = s.du[j] + s.d_cell * image;
  in.dtheta_p = s.dtheta[i];
  in.dtheta_q = s.dtheta[j];
  if (!s.semi_axes.empty()) {  // curved shapes: the solver's contact (shaped_contact.hpp)
    const shapes::Oval* op = s.ovals.empty() ? nullptr : &s.ovals[i];
    const shapes::Oval* oq = s.ovals.empty() ? nullptr : &s.ovals[j];
    const double ap = op ? s.oval_angle[i] : 0, aq = oq ? s.oval_angle[j] : 0;
    set_shaped_contact<Dim>(in, {s.semi_axes[i], s.orientation[i], op, ap},
                            {s.semi_axes[j], s.orientation[j], oq, aq});
  }
  return in;
}

/// Summary row from the per-contact measures (no file output). `measures[k]` belongs to
/// `s.contacts[k]`.
template <int Dim>
StateSummary summarise(const StateIncrement<Dim>& s,
                       const std::vector<ContactMeasures<Dim>>& measures) {
  StateSummary r;
  r.label = s.label ? s.label : "";
  r.dim = Dim;
  r.strain = s.strain;
  r.d_eps = s.d_eps;
  r.mean_diameter = s.mean_diameter;
  r.p0 = s.p0;
  r.q_over_p0 = s.q_over_p0;
  r.void_ratio = s.void_ratio;
  static_cast<Fabric&>(r) = fabric(s.x.size(), s.contacts);
  static_cast<RollingStats&>(r) = rolling_stats(measures, s.mean_diameter, s.d_eps);
  return r;
}

/// Analyses one measured state: computes rollkin's measures at every contact, writes the
/// per-state files into `out_dir` (created if needed; see the file comment) and returns the
/// table row. Throws std::invalid_argument for inconsistent input (array sizes, indices,
/// d_eps = 0, D̄ <= 0) and std::runtime_error if a file cannot be written. Every file is
/// computed before the first is written, and each is written atomically.
template <int Dim>
StateSummary analyse_state(const StateIncrement<Dim>& s, const std::string& out_dir,
                           const AnalysisOptions& opt = {}) {
  detail::check_state(s, opt);
  std::vector<ContactMeasures<Dim>> ms;
  ms.reserve(s.contacts.size());
  for (const ContactRecord<Dim>& c : s.contacts)
    ms.push_back(measure_contact(contact_input(s, c), opt.measure));
  StateSummary r = summarise(s, ms);

  std::filesystem::create_directories(out_dir);
  const std::filesystem::path dir(out_dir);
  const std::string label = detail::sanitize_label(r.label);
  auto file = [&](const std::string& name) { return (dir / name).string(); };
  const std::string contacts_csv = detail::contacts_csv(s, ms, opt);
  const std::string particles_csv = detail::particles_csv(s, opt);
  const std::string particles_vtp = vtk::to_vtp(detail::particles_vtp(s, opt));
  const std::string contacts_vtp = vtk::to_vtp(detail::contacts_vtp(s, ms, opt));
  const std::string json = detail::state_json(s, r, label, opt);
  write_file_atomic(file("contacts_" + label + ".csv"), contacts_csv);
  write_file_atomic(file("particles_" + label + ".csv"), particles_csv);
  write_file_atomic(file("particles_" + label + ".vtp"), particles_vtp);
  write_file_atomic(file("contacts_" + label + ".vtp"), contacts_vtp);
  write_file_atomic(file("state_" + label + ".json"), json);
  const double time = std::isfinite(opt.pvd_time) ? opt.pvd_time
                                                   : 0.0 - s.strain;  // 0.0 - 0.0 is +0, not -0
  vtk::update_pvd(file("states.pvd"), {{time, 0, "particles_" + label + ".vtp"},
                                       {time, 1, "contacts_" + label + ".vtp"}});
  return r;
}

}  // namespace dem

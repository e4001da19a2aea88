#pragma once
// From the analyser's input (particles of one or two snapshots, contact pairs) to the driver's
// measured-state struct (examples/dem/snapshot.hpp), which the driver's analysis
// (analysis.hpp: measure.hpp per contact, statistics, CSV, VTK) then handles as it handles the
// driver's own states. Conventions (docs/lammps-details.md, "rollkin-analyze reference"):
// - rates (one snapshot): du = v and dθ = ω per particle. With --velocities fluctuating (for
//   fix deform remap x, whose v lacks the affine part) each centre moves at v + L x, L = Ḣ H⁻¹,
//   so that a branch vector changes at dl/dt = Δv + L l. With --velocities full (remap v, or no
//   deformation) v is the whole velocity and only a periodic image moves with the box: the
//   image of q shifted by H m moves at v_q + Ḣ m.
// - increments (two snapshots): du = Δ of the unwrapped positions, dθ = ½ (ω_1 + ω_2) Δt, the
//   image of q moves by Δ(x_q) + ΔH m; geometry and contacts of the first snapshot.
// - q's image: given by the input, else the periodic image nearest to p.
// - contacts: pairs with |l| >= r_p + r_q do not touch (LAMMPS's test) and are skipped and
//   counted; none touching is an error, more than kNotTouchingWarn of them a warning. Image
//   columns (a non-zero image) need a box.
#include "particles.hpp"
#include "text_input.hpp"

#include "snapshot.hpp"  // examples/dem

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace analyze {

/// How velocities relate to the box deformation (see the file comment).
enum class Velocities { full, fluctuating };

/// The choices that turn the input into rates or increments.
struct Conventions {
  Velocities velocities = Velocities::full;
  Eigen::Matrix3d box_rate = Eigen::Matrix3d::Zero();  ///< Ḣ (rates only)
  double strain_rate = 1;    ///< the rates are divided by it (and by D̄ for lengths)
  double mean_diameter = 0;  ///< D̄; <= 0: the mean diameter of the particles
  double dt = 0;             ///< time per step, for two snapshots (0: from ITEM: TIME)
};

/// A state ready for dem::analyse_state, with what the output reports about it.
template <int Dim>
struct BuiltState {
  dem::StateIncrement<Dim> state;  ///< label left empty: the caller sets it
  std::vector<std::int64_t> ids;   ///< particle ids, index order of `state`
  long not_touching = 0;           ///< pairs skipped: |l| >= r_p + r_q
  bool increments = false;         ///< two snapshots (else rates)
  double dt_total = 0;             ///< Δt between the snapshots
  double time = 0;                 ///< of the (first) snapshot: ITEM: TIME, or the step
};

/// Above this fraction of the listed pairs not touching, rollkin-analyze warns on stderr.
inline constexpr double kNotTouchingWarn = 0.05;

/// The warning for a state whose listed pairs mostly or often do not touch ("" if none).
template <int Dim>
std::string not_touching_warning(const BuiltState<Dim>& b) {
  const long listed = b.not_touching + static_cast<long>(b.state.contacts.size());
  if (listed == 0 || !(static_cast<double>(b.not_touching) >
                       kNotTouchingWarn * static_cast<double>(listed)))
    return "";
  return "WARNING: " + std::to_string(b.not_touching) + " of the " + std::to_string(listed) +
         " listed pairs (more than 5 %) do not touch (|l| >= r_p + r_q) and were skipped: "
         "check the positions (unwrapped, of the same step as the pairs), the images and the box";
}

namespace detail {

inline constexpr double kPi = 3.14159265358979323846;

inline bool same_box(const Box& a, const Box& b) {
  const double scale = a.H.cwiseAbs().maxCoeff() + a.lo.cwiseAbs().maxCoeff() + 1e-300;
  return (a.H - b.H).cwiseAbs().maxCoeff() <= 1e-12 * scale &&
         (a.lo - b.lo).cwiseAbs().maxCoeff() <= 1e-12 * scale && a.periodic == b.periodic;
}

inline std::string box_text(const Box& b) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%.10g..%.10g] x [%.10g..%.10g] x [%.10g..%.10g]", b.lo(0),
                b.lo(0) + b.H(0, 0), b.lo(1), b.lo(1) + b.H(1, 1), b.lo(2), b.lo(2) + b.H(2, 2));
  return buf;
}

/// The image m of q nearest to p: minimises |x_q + H m − x_p| over the periodic axes (not
/// m = 0 when p and q are the same particle).
template <int Dim>
Eigen::Matrix<int, Dim, 1> nearest_image(const Box& box, const dem::Vec<Dim>& d, bool self,
                                         bool& found) {
  using IVec = Eigen::Matrix<int, Dim, 1>;
  const dem::Mat<Dim> H = box.H.topLeftCorner<Dim, Dim>();
  IVec base = IVec::Zero();
  if (box.known) {
    const dem::Vec<Dim> s = H.inverse() * d;
    for (int a = 0; a < Dim; ++a)
      if (box.periodic[static_cast<std::size_t>(a)]) base(a) = -static_cast<int>(std::lround(s(a)));
  }
  found = false;
  IVec best = IVec::Zero();
  double best_len = std::numeric_limits<double>::infinity();
  const int span = Dim == 3 ? 27 : 9;
  for (int c = 0; c < span; ++c) {
    IVec m = base;
    int code = c;
    bool ok = true;
    for (int a = 0; a < Dim; ++a) {
      const int off = code % 3 - 1;
      code /= 3;
      if (off != 0 && !(box.known && box.periodic[static_cast<std::size_t>(a)])) ok = false;
      m(a) += off;
    }
    if (!ok || (self && m.isZero())) continue;
    const double len = (d + H * m.template cast<double>()).norm();
    if (len < best_len) {
      best_len = len;
      best = m;
      found = true;
    }
  }
  return best;
}

template <int Dim>
dem::Rot<Dim> rot_of(const Eigen::Vector3d& w) {
  if constexpr (Dim == 2)
    return dem::Rot<2>::Constant(w.z());
  else
    return w;
}

}  // namespace detail

/// Builds the state of snapshot `a` (rates), or of the increment from `a` to `b` (two
/// snapshots), with the contact pairs `c` (see the file comment). Throws InputError.
template <int Dim>
BuiltState<Dim> build_state(const Particles& a, const Particles* b, const Pairs& c,
                            const Conventions& conv) {
  BuiltState<Dim> out;
  dem::StateIncrement<Dim>& s = out.state;
  const std::size_t n = a.size();
  out.increments = b != nullptr;
  out.time = std::isfinite(a.time) ? a.time : static_cast<double>(a.step);

  // The particles and their ids.
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto ins = index.emplace(a.id[k], k);
    if (!ins.second)
      throw InputError(a.file, a.line[k], "atom id " + std::to_string(a.id[k]) +
                                              " appears twice (also line " +
                                              std::to_string(a.line[ins.first->second]) + ")");
  }
  if constexpr (Dim == 2) {
    for (std::size_t k = 0; k < n; ++k)
      if (a.x[k].z() != 0 || (!a.v.empty() && a.v[k].z() != 0) || a.omega[k].x() != 0 ||
          a.omega[k].y() != 0)
        throw InputError(a.file, a.line[k],
                         "2D, but atom " + std::to_string(a.id[k]) +
                             " has z, vz, omegax or omegay != 0 (use --dim 3)");
  }
  if (c.box.known) {  // a LAMMPS dump local: its step and box must be the atoms'
    if (c.step != a.step)
      throw InputError(c.file, c.step_line, "mismatched steps: the contacts are of step " +
                                      std::to_string(c.step) + ", the atoms (" + a.file +
                                      ") of step " + std::to_string(a.step));
    if (!detail::same_box(a.box, c.box))
      throw InputError(c.file, c.box_line, "mismatched boxes: " + detail::box_text(c.box) +
                                               " here, " + detail::box_text(a.box) + " in " +
                                               a.file + " (line " + std::to_string(a.box_line) +
                                               ")");
  }

  // Rates or increments.
  const Eigen::Matrix3d H3 = a.box.H;
  s.cell = H3.topLeftCorner<Dim, Dim>();
  if (!b) {
    if (a.v.empty()) throw InputError(a.file, a.step_line, "no velocities (vx vy vz) for the rates");
    const Eigen::Matrix3d L3 =
        a.box.known ? Eigen::Matrix3d(conv.box_rate * H3.inverse()) : Eigen::Matrix3d::Zero();
    const dem::Mat<Dim> L = L3.topLeftCorner<Dim, Dim>();
    s.d_cell = conv.box_rate.topLeftCorner<Dim, Dim>();
    s.d_eps = conv.strain_rate;
    for (std::size_t k = 0; k < n; ++k) {
      const dem::Vec<Dim> x = a.x[k].head<Dim>();
      s.x.push_back(x);
      dem::Vec<Dim> du = a.v[k].head<Dim>();
      if (conv.velocities == Velocities::fluctuating) du += L * x;
      s.du.push_back(du);
      s.dtheta.push_back(detail::rot_of<Dim>(a.omega[k]));
    }
  } else {
    if (b->size() != n)
      throw InputError(b->file, b->step_line,
                       "the second snapshot (step " + std::to_string(b->step) + ") has " +
                           std::to_string(b->size()) + " atoms, the first (" + a.file +
                           ", step " + std::to_string(a.step) + ") " + std::to_string(n) +
                           ": the two snapshots must hold the same atoms");
    if (a.xu.empty() || b->xu.empty())
      throw InputError(a.xu.empty() ? a.file : b->file, 0,
                       "two snapshots need unwrapped positions: image flags (ix iy iz) with x y "
                       "z, or xu yu zu");
    if (!(b->step > a.step) && !(b->time > a.time))
      throw InputError(b->file, b->step_line, "the second snapshot (step " + std::to_string(b->step) +
                                       ") must come after the first (step " +
                                       std::to_string(a.step) + ")");
    double dt = 0;
    if (conv.dt > 0)
      dt = conv.dt * static_cast<double>(b->step - a.step);
    else if (std::isfinite(a.time) && std::isfinite(b->time))
      dt = b->time - a.time;
    else
      throw InputError(b->file, b->step_line, "two snapshots need --dt (the dumps carry no ITEM: TIME)");
    if (!(dt > 0)) throw InputError(b->file, b->step_line, "the time between the snapshots must be > 0");
    out.dt_total = dt;
    std::vector<std::size_t> in_b(n);
    std::unordered_map<std::int64_t, std::size_t> index_b;
    for (std::size_t k = 0; k < n; ++k) index_b.emplace(b->id[k], k);
    for (std::size_t k = 0; k < n; ++k) {
      const auto it = index_b.find(a.id[k]);
      if (it == index_b.end())
        throw InputError(b->file, b->step_line, "atom id " + std::to_string(a.id[k]) + " of " + a.file +
                                         " (line " + std::to_string(a.line[k]) +
                                         ") is missing: the two snapshots must hold the same atoms");
      in_b[k] = it->second;
    }
    s.d_cell = (b->box.H - H3).topLeftCorner<Dim, Dim>();
    s.d_eps = conv.strain_rate * dt;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t kb = in_b[k];
      s.x.push_back(a.xu[k].head<Dim>());
      s.du.push_back((b->xu[kb] - a.xu[k]).head<Dim>());
      s.dtheta.push_back(detail::rot_of<Dim>(0.5 * (a.omega[k] + b->omega[kb]) * dt));
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    s.radius.push_back(a.radius[k]);
    if (!a.v.empty()) s.velocity.push_back(a.v[k].head<Dim>());
    s.spin.push_back(detail::rot_of<Dim>(a.omega[k]));
  }
  out.ids = a.id;

  // D̄, void ratio.
  double dsum = 0, solid = 0;
  for (double r : a.radius) {
    dsum += 2 * r;
    solid += Dim == 3 ? 4.0 / 3.0 * detail::kPi * r * r * r : detail::kPi * r * r;
  }
  s.mean_diameter = conv.mean_diameter > 0 ? conv.mean_diameter
                                           : (n ? dsum / static_cast<double>(n) : 1.0);
  s.void_ratio = a.box.known && solid > 0 ? std::abs(s.cell.determinant()) / solid - 1.0
                                          : std::numeric_limits<double>::quiet_NaN();
  s.strain = std::numeric_limits<double>::quiet_NaN();
  s.q_over_p0 = std::numeric_limits<double>::quiet_NaN();
  s.p0 = std::numeric_limits<double>::quiet_NaN();

  // The contacts.
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto ip = index.find(c.p[k]), iq = index.find(c.q[k]);
    for (const auto& look : {std::make_pair(ip, c.p[k]), std::make_pair(iq, c.q[k])})
      if (look.first == index.end())
        throw InputError(c.file, c.line[k], "atom id " + std::to_string(look.second) +
                                                " is not in " + a.file + " (step " +
                                                std::to_string(a.step) + ")");
    const std::size_t p = ip->second, q = iq->second;
    const dem::Vec<Dim> d = s.x[q] - s.x[p];
    Eigen::Matrix<int, Dim, 1> m;
    if (!c.image.empty()) {
      m = c.image[k].head<Dim>();
      if (!a.box.known && !m.isZero())
        throw InputError(c.file, c.line[k],
                         "an image (ix iy iz) is given but no box: give the cell with --box (and "
                         "--periodic), else every contact across the boundary is lost");
      if (p == q && m.isZero())
        throw InputError(c.file, c.line[k], "a particle in contact with itself (image 0)");
    } else {
      bool found = false;
      m = detail::nearest_image<Dim>(a.box, d, p == q, found);
      if (!found)
        throw InputError(c.file, c.line[k],
                         "atom " + std::to_string(c.p[k]) +
                             " in contact with itself, but no periodic axis gives an image");
    }
    const dem::Vec<Dim> l = d + s.cell * m.template cast<double>();
    if (!(l.norm() < s.radius[p] + s.radius[q])) {
      ++out.not_touching;
      continue;
    }
    dem::ContactRecord<Dim> r;
    r.i = static_cast<std::int32_t>(p);
    r.j = static_cast<std::int32_t>(q);
    r.image = m;
    if (!c.force.empty()) {
      const dem::Vec<Dim> f = c.force[k].head<Dim>(), nn = l / l.norm();
      r.force_n = f.dot(nn) * nn;
      r.force_t = f - r.force_n;
    }
    s.contacts.push_back(r);
  }
  if (c.size() > 0 && s.contacts.empty())
    throw InputError(c.file, 0,
                     "none of the " + std::to_string(c.size()) +
                         " listed contacts touch (|l| >= r_p + r_q): check the positions "
                         "(unwrapped, of the same step), the images and the box");
  return out;
}

}  // namespace analyze

#pragma once
// The driver's parameters checked before any work is done (validate): every option's range,
// the rolling/twisting and shape options, the final cell height against the neighbour cutoff,
// the time step against the stability limit, the output folder. Throws ParameterError.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "params.hpp"
#include "params_derived.hpp"

namespace dem {

/// Rejects a run in dimension d whose cell must end thinner than the neighbour cutoff (the
/// largest diameter + skin), which the neighbour list cannot handle. The cell starts as the
/// placement square/cube of the run's own (seeded) particles at phi0, the compaction only
/// shrinks it, and the loading shrinks the height by (1 + final_strain): so the height at the
/// end is at most placement side x (1 + final_strain). A run is rejected only if even that is
/// below the cutoff, so no run that could finish is refused (others are still stopped by the
/// neighbour list's own check, when the compaction has made the cell too thin).
inline void check_final_height(const Params& p, int d) {
  std::mt19937_64 g(placement_seed(p.seed, d));
  const int n = d == 2 ? p.n2 : p.n3;
  const std::vector<double> diam = bounding_diameters(
      draw_diameters(g, n, d == 2 ? p.d2_min : p.d3_min, d == 2 ? p.d2_max : p.d3_max), p, d);
  const double side = placement_side(diam, d == 2 ? p.phi0_2 : p.phi0_3, d);
  const double height = side * (1 + p.final_strain);
  const double cut = diam.front() + p.skin;  // the list's cutoff, 2 max(R) + skin
  if (height >= cut) return;
  std::ostringstream s;
  s << d << "D: " << n << (d == 2 ? " disks" : " spheres") << " are too few for final_strain "
    << p.final_strain << ": the cell starts " << side << " wide (the placement at solid "
    << "fraction " << (d == 2 ? p.phi0_2 : p.phi0_3) << ") and only shrinks, so its height "
    << "ends at most " << height << ", below the neighbour cutoff " << cut
    << " (largest diameter + skin); use more particles or a smaller final strain";
  throw ParameterError(s.str());
}

/// The rolling and twisting options (contact_law.hpp): finite, non-negative, a limit only with
/// a spring to hold it, and the named choices among their known values.
inline void check_resistance(const Params& p) {
  auto need = [](bool ok, const std::string& msg) {
    if (!ok) throw ParameterError(msg);
  };
  auto nonneg = [&](double v, const char* name) {
    std::ostringstream s;
    s << name << " must be finite and >= 0 (got " << v << ")";
    need(std::isfinite(v) && v >= 0, s.str());
  };
  nonneg(p.mu_roll, "rolling friction --mu-roll");
  nonneg(p.k_roll, "rolling stiffness --k-roll");
  nonneg(p.gamma_roll, "rolling damping --gamma-roll");
  nonneg(p.mu_twist, "twisting friction --mu-twist");
  nonneg(p.k_twist, "twisting stiffness --k-twist");
  nonneg(p.gamma_twist, "twisting damping --gamma-twist");
  need(p.mu_roll == 0 || p.k_roll > 0,
       "--mu-roll > 0 needs a rolling spring: give --k-roll > 0 (e.g. the tangential kt)");
  need(p.mu_twist == 0 || p.k_twist > 0,
       "--mu-twist > 0 needs a twisting spring: give --k-twist > 0");
  auto one_of = [&](const std::string& v, const char* name, std::initializer_list<const char*> ok) {
    std::string list;
    for (const char* o : ok) {
      if (v == o) return;
      list += list.empty() ? o : std::string(", ") + o;
    }
    need(false, std::string(name) + " must be one of " + list + " (got '" + v + "')");
  };
  one_of(p.rolling_measure, "--rolling-measure", {"type3", "type1"});
  one_of(p.transport, "--transport", {"exact", "classical", "project"});
  one_of(p.twist_arm, "--twist-arm", {"contact", "reff"});
}

/// The shape options: disk, ellipse or oval (2D only) or ellipsoid (3D only), the aspect ratio in
/// [1, 3] and only with those, the triaxial axes (parse_axes) only for ellipsoids and not with the
/// aspect ratio.
inline void check_shape(const Params& p) {
  auto need = [](bool ok, const std::string& msg) {
    if (!ok) throw ParameterError(msg);
  };
  need(p.shape == "disk" || p.shape == "ellipse" || p.shape == "ellipsoid" || p.shape == "oval",
       "--shape must be one of disk, ellipse, ellipsoid, oval (got '" + p.shape + "')");
  std::ostringstream a;
  a << p.aspect;
  need(std::isfinite(p.aspect) && p.aspect >= 1 && p.aspect <= 3,
       "--aspect must be in [1, 3] (got " + a.str() + ")");
  need(p.axes.empty() || p.shape == "ellipsoid", "--axes needs --shape ellipsoid (and --dim 3)");
  need(p.axes.empty() || p.aspect == 1,
       "--axes and --aspect exclude each other (--aspect A is --axes A:1:1)");
  if (!p.axes.empty()) parse_axes(p.axes);
  if (p.shape == "disk") {
    need(p.aspect == 1, "--aspect " + a.str() + " needs --shape ellipse, oval or ellipsoid");
    return;
  }
  if (p.shape == "ellipse" || p.shape == "oval")
    need(p.dim == 2, "--shape " + p.shape + " needs --dim 2 (3D: --shape ellipsoid)");
  else
    need(p.dim == 3, "--shape ellipsoid needs --dim 3 (2D: --shape ellipse)");
}

/// Check everything before any work is done; throws ParameterError with a clear message.
inline void validate(const Params& p) {
  auto need = [](bool ok, const std::string& msg) {
    if (!ok) throw ParameterError(msg);
  };
  need(p.dim == 0 || p.dim == 2 || p.dim == 3, "dim must be 2, 3 or 0 (both)");
  need(p.kn > 0, "normal stiffness kn must be positive (got " + std::to_string(p.kn) + ")");
  need(p.kt > 0, "tangential stiffness kt must be positive (got " + std::to_string(p.kt) + ")");
  need(p.mu >= 0, "friction coefficient mu must be >= 0 (got " + std::to_string(p.mu) + ")");
  need(p.gamma_n >= 0 && p.gamma_t >= 0, "damping gamma_n, gamma_t must be >= 0");
  check_resistance(p);
  check_shape(p);
  need(p.density > 0, "density must be positive");
  need(p.p0 > 0, "confining pressure p0 must be positive");
  need(p.d2_min > 0 && p.d2_max > 0 && p.d3_min > 0 && p.d3_max > 0,
       "particle sizes (diameters) must be positive");
  need(p.d2_min < p.d2_max && p.d3_min < p.d3_max, "particle size range: min must be < max");
  need(p.d2_min < 1 && p.d2_max > 1 && p.d3_min < 1 && p.d3_max > 1,
       "particle size range must contain the nominal mean diameter 1");
  const bool use2 = p.dim != 3, use3 = p.dim != 2;
  need(!use2 || p.n2 >= 2, "number of disks n2 must be >= 2");
  need(!use3 || p.n3 >= 2, "number of spheres n3 must be >= 2");
  need(p.skin > 0, "neighbour skin must be positive");
  need(p.phi0_2 > 0 && p.phi0_2 < 0.5 && p.phi0_3 > 0 && p.phi0_3 < 0.35,
       "initial solid fraction must be in (0, 0.5) for disks and (0, 0.35) for spheres");
  need(p.strain_rate > 0, "strain_rate must be positive");
  need(p.final_strain < 0 && p.final_strain > -0.95, "final_strain must be in (-0.95, 0)");
  need(p.d_eps < 0 && p.d_eps > -0.01, "d_eps must be in (-0.01, 0) (compression)");
  need(p.compaction_rate > 0 && p.compaction_drag >= 0 && p.loading_drag >= 0,
       "compaction_rate must be positive and drags >= 0");
  need(p.servo_gain > 0 && p.servo_gain < 0.5 && p.servo_ti >= 0 && p.servo_max_rate > 0,
       "servo_gain must be in (0, 0.5), servo_ti and servo_max_rate >= 0 / > 0");
  need(p.history_points > 0, "history_points must be positive");
  need(p.checkpoint_every > 0, "checkpoint_every must be positive");
  need(p.dt >= 0 && p.dt_factor > 0, "time step must be positive");
  need(p.threads >= 0, "threads must be >= 0 (0: the idle cores), got " +
                           std::to_string(p.threads));
  for (int d : {2, 3}) {
    if ((d == 2 && !use2) || (d == 3 && !use3)) continue;
    check_final_height(p, d);
    const double lim = stability_limit(p, d);
    const double dt = time_step(p, d);
    if (dt > lim) {
      std::ostringstream s;
      s << "time step " << dt << " is above the stability limit " << lim << " (" << d
        << "D: 2/omega_max with k_n, k_t and the smallest particle)";
      throw ParameterError(s.str());
    }
  }
  // output folder must be writable
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(p.out, ec);
  const fs::path probe = fs::path(p.out) / ".write_test";
  {
    std::ofstream f(probe);
    if (ec || !f || !(f << "ok")) throw ParameterError("output folder '" + p.out + "' is not writable");
  }
  fs::remove(probe, ec);
}

}  // namespace dem

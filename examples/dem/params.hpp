#pragma once
// Run parameters of the DEM driver: the options (Params), the presets and the triaxial axes'
// ratios. Derived from them: params_derived.hpp (sizes, seeds, time step); checked before any
// work: params_validate.hpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem {

/// Bad input: reported with a clear message before any work is done.
struct ParameterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Params {
  std::string preset = "quick";
  int dim = 0;            ///< 2, 3, or 0 = both
  int n2 = 1200;          ///< number of disks
  int n3 = 500;           ///< number of spheres
  std::uint64_t seed = 20261212;
  // sizes, relative to the nominal mean diameter 1 (the sample mean D-bar is reported)
  double d2_min = 0.56, d2_max = 1.7;
  double d3_min = 0.49, d3_max = 1.35;
  double density = 1;
  // particle shape: disk/sphere (default), ellipse (2D) of semi-axes a = D/2 sqrt(aspect),
  // b = D/2 / sqrt(aspect) (the disk's area), or ellipsoid (3D), a prolate spheroid of
  // semi-axes a = D/2 aspect^(2/3), b = c = a / aspect (the sphere's volume; docs/ellipsoids.md),
  // or oval (2D), the four-arc oval of half-lengths a, a / aspect of the disk's area
  std::string shape = "disk";
  double aspect = 1;      ///< a / b of the ellipses or spheroids, in [1, 3]
  /// Triaxial ellipsoids (3D): "a:b:c", the semi-axes along the body's axes in proportion, of
  /// the sphere's volume (empty: the spheroids of `aspect`, its preset A:1:1; docs/ellipsoids.md)
  std::string axes;
  // contact law
  double kn = 1e5, kt = 1e5, mu = 0.5, gamma_n = 200, gamma_t = 100;
  // rolling and twisting resistance (off by default: mu_roll = mu_twist = 0), during loading
  double mu_roll = 0, k_roll = 0, gamma_roll = 0;     ///< limit mu_r F_n R*, spring, dashpot
  double mu_twist = 0, k_twist = 0, gamma_twist = 0;  ///< limit mu_t F_n a, spring, dashpot
  std::string rolling_measure = "type3";  ///< type3 (eq. (11)) or type1 (R* dθ^rel × n)
  std::string transport = "exact";        ///< history transport: exact, classical, project
  std::string twist_arm = "contact";      ///< a of the twisting limit: contact (radius) or reff
  double p0 = 100;        ///< confining pressure (force/length in 2D, force/area in 3D)
  double dt = 0;          ///< time step; 0 = dt_factor * stability limit
  double dt_factor = 0.5; ///< fraction of the stability limit
  double skin = 0.2;      ///< Verlet skin (length)
  // compaction (frictionless)
  double phi0_2 = 0.35, phi0_3 = 0.22;  ///< solid fraction of the random placement
  double compaction_rate = 5e-4;        ///< max isotropic strain rate, per t_c
  double compaction_drag = 0.02;        ///< global viscous damping, per t_c
  double compaction_tol_p = 0.01;       ///< |sigma_kk/p0 - 1| to end the compaction
  double compaction_tol_imb = 1e-2;     ///< force imbalance to end the compaction
  std::int64_t compaction_max_steps = 2000000;
  // loading
  double strain_rate = 0.01;   ///< engineering vertical compression rate (1/time)
  double final_strain = -0.59; ///< engineering vertical strain at the end
  double loading_drag = 0;     ///< global viscous damping during loading, per t_c
  double servo_gain = 0.01;    ///< servo: rate = gain/(M dt) (err + sum(err)/ti), M = kn/(p0 D^(d-2))
  double servo_ti = 1000;      ///< integral time of the lateral servo, in steps (0: P only)
  double servo_max_rate = 5;   ///< clamp of the lateral rate, in units of strain_rate
  double d_eps = -1e-4;        ///< vertical strain increment at the measured states
  double peak_drop = 0.05;     ///< peak confirmed once q < (1-drop) q_max ...
  double peak_past = 0.01;     ///< ... and strain is this far past the maximum
  // output and control
  std::string out = "out/quick";
  int history_points = 2000;   ///< rows of history.csv over the loading
  std::int64_t checkpoint_every = 100000;  ///< steps
  double status_every = 5;     ///< seconds between status lines
  int threads = 0;             ///< 0 = auto (idle cores), else the number of threads
  bool resume = false;
  bool no_analysis = false;    ///< skip the analysis calls (benchmarks)
  std::int64_t max_loading_steps = -1;  ///< stop the loading early (benchmarks), -1 = off
  bool measure_every_step = false;  ///< in-situ probe: every mode at every contact (insitu.hpp)

  /// Parameters that change the physics (compared on --resume).
  /// True when dimension d runs ellipses (--shape ellipse, 2D) or ellipsoids (--shape ellipsoid,
  /// 3D) instead of disks or spheres.
  bool shaped(int d) const {
    return (d == 2 && (shape == "ellipse" || shape == "oval")) || (d == 3 && shape == "ellipsoid");
  }
  std::string physics_signature(int d) const {
    std::ostringstream s;
    s.precision(17);
    s << d << ' ' << (d == 2 ? n2 : n3) << ' ' << seed << ' ' << d2_min << ' ' << d2_max << ' '
      << d3_min << ' ' << d3_max << ' ' << density << ' ' << kn << ' ' << kt << ' ' << mu << ' '
      << gamma_n << ' ' << gamma_t << ' ' << p0 << ' ' << dt << ' ' << dt_factor << ' ' << skin
      << ' ' << phi0_2 << ' ' << phi0_3 << ' ' << compaction_rate << ' ' << compaction_drag << ' '
      << compaction_tol_p << ' ' << compaction_tol_imb << ' ' << compaction_max_steps << ' '
      << strain_rate << ' ' << final_strain << ' ' << loading_drag << ' ' << servo_gain << ' '
      << servo_ti << ' ' << servo_max_rate << ' ' << d_eps << ' ' << peak_drop << ' '
      << peak_past << ' ' << history_points << ' ' << mu_roll << ' ' << k_roll << ' '
      << gamma_roll << ' ' << mu_twist << ' ' << k_twist << ' ' << gamma_twist << ' '
      << rolling_measure << ' ' << transport << ' ' << twist_arm;
    if (shaped(d)) s << ' ' << shape << ' ' << aspect;  // disks, spheres: as before
    if (shaped(d) && d == 3 && !axes.empty()) s << " axes " << axes;  // spheroids: as before
    return s.str();
  }
};

/// The ratios a, b, c of `--axes a:b:c`: three finite positive numbers, the largest at most 3
/// times the smallest; throws ParameterError saying which of these fails.
inline std::array<double, 3> parse_axes(const std::string& text) {
  const std::string what = "--axes " + text;
  std::vector<std::string> fields(1);
  for (char ch : text) {
    if (ch == ':')
      fields.emplace_back();
    else
      fields.back() += ch;
  }
  std::array<double, 3> r{};
  bool ok = fields.size() == 3;
  for (std::size_t k = 0; ok && k < 3; ++k) {
    std::size_t used = 0;
    try {
      r[k] = std::stod(fields[k], &used);
    } catch (const std::exception&) {  // not a number, or out of range
      ok = false;
    }
    ok = ok && used == fields[k].size();
  }
  if (!ok) throw ParameterError(what + ": must be three ratios a:b:c, e.g. 2:1.5:1");
  for (double v : r) {
    if (!std::isfinite(v)) throw ParameterError(what + ": the ratios must be finite");
    if (!(v > 0)) throw ParameterError(what + ": the ratios must be positive");
  }
  const double hi = std::max({r[0], r[1], r[2]}), lo = std::min({r[0], r[1], r[2]});
  if (hi > 3 * lo) {
    std::ostringstream s;
    s << what << ": the largest ratio over the smallest is " << hi / lo << ", above 3";
    throw ParameterError(s.str());
  }
  return r;
}

/// An ellipsoid's largest semi-axis over each of its semi-axes (body axes 1, 2, 3): m/a, m/b,
/// m/c of `--axes a:b:c` (m the largest), or 1, A, A for the spheroids of `--aspect A` (so
/// `--axes A:1:1` is the same numbers). The semi-axes of a particle of bounding radius r are
/// r over these.
inline std::array<double, 3> axis_divisors(const Params& p) {
  if (p.axes.empty()) return {1, p.aspect, p.aspect};
  const std::array<double, 3> r = parse_axes(p.axes);
  const double hi = std::max({r[0], r[1], r[2]});
  return {hi / r[0], hi / r[1], hi / r[2]};
}

/// Apply a named preset to p (only the preset's own fields change).
inline void apply_preset(const std::string& name, Params& p) {
  p.preset = name;
  if (name == "quick") {
    p.dim = 0;
    p.n2 = 1200;
    p.n3 = 500;
    p.strain_rate = 0.01;
    p.out = "out/quick";
  } else if (name == "seed-2d") {
    p.dim = 2;
    p.n2 = 10816;
    p.strain_rate = 2e-3;
    p.out = "out/seed-2d";
  } else if (name == "seed-3d") {
    p.dim = 3;
    p.n3 = 4096;
    p.strain_rate = 2e-3;
    p.out = "out/seed-3d";
  } else if (name == "tiny") {  // tests and smoke checks
    p.dim = 0;
    p.n2 = 300;
    p.n3 = 300;
    p.strain_rate = 0.05;
    p.final_strain = -0.05;
    p.out = "out/tiny";
  } else {
    throw ParameterError("unknown preset '" + name + "' (known: quick, seed-2d, seed-3d, tiny)");
  }
}

/// Params::shaped: ellipses (2D) or ellipsoids (3D) in dimension d.
inline bool ellipses(const Params& p, int d) { return p.shaped(d); }

/// Ovals (--shape oval) in dimension d.
inline bool ovals(const Params& p, int d) { return d == 2 && p.shape == "oval"; }

}  // namespace dem

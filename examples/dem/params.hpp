#pragma once
// Run parameters of the DEM driver: presets, validation (before any work is done) and the
// derived quantities (size distribution and the run's seeded diameters, time step, stability
// limit).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <filesystem>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "shapes/oval.hpp"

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

/// Diameter distribution: density proportional to D^alpha on [dmin, dmax], with alpha chosen
/// so that the expected mean diameter is exactly 1 (the nominal D-bar).
inline double power_mean(double a, double b, double alpha) {
  auto integral = [&](double k) {  // int_a^b D^k dD
    if (std::abs(k + 1) < 1e-12) return std::log(b / a);
    return (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
  };
  return integral(alpha + 1) / integral(alpha);
}
inline double size_exponent(double a, double b) {
  if (!(a < 1 && b > 1)) throw ParameterError("the diameter range must contain the mean 1");
  double lo = -20, hi = 20;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (power_mean(a, b, mid) < 1 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Params::shaped: ellipses (2D) or ellipsoids (3D) in dimension d.
inline bool ellipses(const Params& p, int d) { return p.shaped(d); }

/// Ovals (--shape oval) in dimension d.
inline bool ovals(const Params& p, int d) { return d == 2 && p.shape == "oval"; }

/// The bounding diameter of a particle of (area- or volume-equivalent) diameter D: D sqrt(aspect)
/// for ellipses, D sqrt(π / area(oval of half-length 1)) for ovals, D (m³/(abc))^(1/3) for
/// ellipsoids (their largest axes m; spheroids: D aspect^(2/3)), D for disks and spheres.
inline std::vector<double> bounding_diameters(std::vector<double> diam, const Params& p, int d) {
  if (ellipses(p, d)) {
    const std::array<double, 3> q = axis_divisors(p);
    const double grow = ovals(p, d) ? std::sqrt(M_PI / shapes::oval_of_aspect(1, p.aspect).area())
                        : d == 2    ? std::sqrt(p.aspect)
                                    : std::cbrt(q[0] * q[1] * q[2]);
    for (double& dd : diam) dd *= grow;
  }
  return diam;
}

inline double particle_mass(int d, double diameter, double rho) {
  const double r = 0.5 * diameter;
  return d == 2 ? rho * M_PI * r * r : rho * 4.0 / 3.0 * M_PI * r * r * r;
}

/// Deterministic uniform [0,1) from a 64-bit engine (independent of the standard library).
inline double uniform01(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0);
}

/// Seed of the random placement in dimension d (diameters first, then positions).
inline std::uint64_t placement_seed(std::uint64_t seed, int d) {
  return seed * std::uint64_t{1000003} + static_cast<std::uint64_t>(d);
}

/// n diameters drawn from the size distribution on [a, b] (inverse CDF of D^alpha), largest
/// first: the first n draws of the placement's engine g.
inline std::vector<double> draw_diameters(std::mt19937_64& g, int n, double a, double b) {
  const double alpha = size_exponent(a, b);
  std::vector<double> diam(static_cast<std::size_t>(n));
  for (auto& dd : diam) {
    const double u = uniform01(g);
    if (std::abs(alpha + 1) < 1e-12)
      dd = a * std::pow(b / a, u);
    else {
      const double k = alpha + 1;
      dd = std::pow(std::pow(a, k) + u * (std::pow(b, k) - std::pow(a, k)), 1.0 / k);
    }
  }
  std::sort(diam.begin(), diam.end(), std::greater<double>());  // big first: easier placement
  return diam;
}

/// Side of the square (d = 2) or cube (d = 3) that holds these particles at solid fraction phi.
inline double placement_side(const std::vector<double>& diam, double phi, int d) {
  double vs = 0;
  for (double dd : diam) vs += particle_mass(d, dd, 1.0);
  return std::pow(vs / phi, 1.0 / d);
}

/// Stability limit of the explicit integration (Gershgorin bound of the stiffest mode of the
/// smallest particle): 2 / omega_max with omega_max^2 = 2 z k_n (1 + (k_t/k_n) R^2 m / I) / m_min,
/// z = 6 (2D) or 12 (3D) contacts, R^2 m / I = 2 (disk) or 2.5 (sphere), 4 A^2 / (1 + A^2) for an
/// ellipse of aspect A (R its semi-major axis, I = m (a^2 + b^2)/4, the disk's mass), a^2 area / J
/// for an oval (J its polar moment of area), and for an ellipsoid of semi-axes a >= b >= c the
/// largest over its principal axes of (the largest lever arm about it)² m / I: 5 a² / (a² + c²)
/// about b, so 5 A² / (1 + A²) with A = a/c (spheroids: their aspect); the rolling spring adds
/// k_roll R^2 m / I (its moment arm R* <= R) and the twisting spring (3D) k_twist m / I, both 0
/// when off.
inline double stability_limit(const Params& p, int d) {
  const double dmin = d == 2 ? p.d2_min : p.d3_min;
  const double m = particle_mass(d, dmin, p.density);
  const double z = d == 2 ? 6 : 12;
  const std::array<double, 3> q = axis_divisors(p);  // 3D: a/c = the largest of a/a, a/b, a/c
  const double A = d == 3 ? std::max({q[0], q[1], q[2]}) : p.aspect;
  const double A2 = A * A;
  const shapes::Oval unit = shapes::oval_of_aspect(1, p.aspect);  // R²m/I = a² area / J
  const double rot = ovals(p, d)      ? unit.area() / unit.polar_moment()
                     : ellipses(p, d) ? (d == 2 ? 4 : 5) * A2 / (1 + A2)
                     : d == 2         ? 2.0
                                      : 2.5;
  const double r = 0.5 * dmin;
  const double resist = p.k_roll * rot + (d == 3 ? p.k_twist * rot / (r * r) : 0.0);
  const double w2 = 2 * z * (p.kn + p.kt * rot + resist) / m;
  return 2 / std::sqrt(w2);
}
inline double time_step(const Params& p, int d) {
  return p.dt > 0 ? p.dt : p.dt_factor * stability_limit(p, d);
}
/// Characteristic contact time sqrt(m(D=1)/k_n) used to scale rates.
inline double contact_time(const Params& p, int d) {
  return std::sqrt(particle_mass(d, 1.0, p.density) / p.kn);
}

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

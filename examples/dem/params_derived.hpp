#pragma once
// The run's derived quantities (params.hpp's Params): the size distribution and the run's
// seeded diameters, the bounding diameters of the shapes, the placement's seed and side, the
// stability limit and the time step.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "params.hpp"
#include "shapes/oval.hpp"

namespace dem {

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

}  // namespace dem

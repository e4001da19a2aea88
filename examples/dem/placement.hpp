#pragma once
// Random sequential placement of the driver's particles (no overlaps) in a square or cubic cell,
// largest first, seeded.
#include "params_derived.hpp"
#include "system.hpp"
#include "types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace dem {

/// The particles' shape in s from the parameters (before any particle is added, and before a
/// checkpoint is read): ellipses or ellipsoids, their aspect ratio and semi-axis ratios.
template <int Dim>
void set_shape(System<Dim>& s, const Params& p) {
  s.ellipses = ellipses(p, Dim);
  s.ovals = ovals(p, Dim);
  s.aspect = p.aspect;
  const std::array<double, 3> q = axis_divisors(p);
  s.axis_div = Vec<3>(q[0], q[1], q[2]);
}

/// Places the run's particles (params: n, sizes, density) at solid fraction phi0 into s, which
/// gets the cell and the particles; `seed` drives the diameters, then the positions.
template <int Dim>
void place_random(System<Dim>& s, const Params& p, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  const bool ell = ellipses(p, Dim);
  set_shape(s, p);
  // ellipses, ellipsoids: placed by their bounding circles/spheres (solid fraction phi0 / aspect,
  // phi0 abc / m³: spheroids phi0 / aspect²)
  const std::vector<double> diam = bounding_diameters(
      draw_diameters(g, Dim == 2 ? p.n2 : p.n3, Dim == 2 ? p.d2_min : p.d3_min,
                     Dim == 2 ? p.d2_max : p.d3_max),
      p, Dim);
  const double L = placement_side(diam, Dim == 2 ? p.phi0_2 : p.phi0_3, Dim);
  s.H = Mat<Dim>::Identity() * L;
  // hash grid for the overlap checks, bins at least one largest diameter wide
  const double dmax = Dim == 2 ? p.d2_max : p.d3_max;
  const double bmax = ell ? bounding_diameters({dmax}, p, Dim)[0] : dmax;  // the bounding one
  const int nb = std::max(1, static_cast<int>(std::floor(L / bmax)));
  const double bw = L / nb;
  std::size_t nbins = 1;
  for (int d = 0; d < Dim; ++d) nbins *= static_cast<std::size_t>(nb);
  std::vector<std::vector<std::int32_t>> grid(nbins);
  auto bin_of = [&](const Vec<Dim>& x, Eigen::Matrix<int, Dim, 1>& c) {
    std::size_t k = 0;
    for (int d = Dim - 1; d >= 0; --d) {
      c(d) = std::min(nb - 1, static_cast<int>(x(d) / bw));
      k = k * static_cast<std::size_t>(nb) + static_cast<std::size_t>(c(d));
    }
    return k;
  };
  // no overlap with a particle of the 3^Dim bins around x (minimum image)
  auto free_at = [&](const Vec<Dim>& x, double r) {
    Eigen::Matrix<int, Dim, 1> c;
    bin_of(x, c);
    for (int st = 0; st < kImages<Dim>; ++st) {
      int code = st;
      std::size_t k = 0;
      Eigen::Matrix<int, Dim, 1> cc;
      for (int d = 0; d < Dim; ++d) {
        cc(d) = ((c(d) + code % 3 - 1) % nb + nb) % nb;
        code /= 3;
      }
      for (int d = Dim - 1; d >= 0; --d)
        k = k * static_cast<std::size_t>(nb) + static_cast<std::size_t>(cc(d));
      for (auto jj : grid[k]) {
        const auto j = static_cast<std::size_t>(jj);
        Vec<Dim> l = s.x[j] - x;
        for (int d = 0; d < Dim; ++d) l(d) -= L * std::round(l(d) / L);
        const double rs = r + s.rad[j];
        if (l.squaredNorm() < rs * rs) return false;
      }
    }
    return true;
  };
  for (double dd : diam) {
    const double r = 0.5 * dd;
    bool ok = false;
    for (int attempt = 0; attempt < 100000 && !ok; ++attempt) {
      Vec<Dim> x;
      for (int d = 0; d < Dim; ++d) x(d) = uniform01(g) * L;
      ok = free_at(x, r);
      if (ok) {
        Eigen::Matrix<int, Dim, 1> c;
        grid[bin_of(x, c)].push_back(static_cast<std::int32_t>(s.size()));
        s.add(x, r, p.density);
      }
    }
    if (!ok) throw std::runtime_error("random placement failed: lower the initial solid fraction");
  }
  // ellipses: seeded orientations of the major axes, drawn after the positions (which are
  // then those of disks of the bounding radii)
  if constexpr (Dim == 2) {
    if (ell)
      for (double& th : s.angle) th = M_PI * uniform01(g);
  } else if (ell) {  // ellipsoids: uniform random rotations (Shoemake's subgroup algorithm)
    for (auto& q : s.orient) {
      const double u1 = uniform01(g), u2 = 2 * M_PI * uniform01(g), u3 = 2 * M_PI * uniform01(g);
      const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
      q = Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
    }
  }
}

}  // namespace dem

#pragma once
// The periodic cell: a cell matrix H with the cell edges as columns (a point with fractional
// coordinates s sits at x = H s), the lattice images a contact can refer to, the cell's widths,
// wrapping positions into the cell, and a locality order of the particles.
#include "types.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace dem {

/// Number of lattice images a contact can refer to: shifts in {-1, 0, 1}^Dim.
template <int Dim>
constexpr int kImages = Dim == 2 ? 9 : 27;

/// Lattice shift of image code c = sum_d (shift_d + 1) 3^d.
template <int Dim>
inline Vec<Dim> image_of_code(int c) {
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d, c /= 3) v(d) = c % 3 - 1;
  return v;
}
/// Image code of a lattice shift in {-1, 0, 1}^Dim.
template <int Dim>
inline int code_of_image(const Vec<Dim>& img) {
  int c = 0;
  for (int d = Dim - 1; d >= 0; --d) c = 3 * c + static_cast<int>(img(d)) + 1;
  return c;
}

/// Perpendicular width of the cell across each pair of faces (the distance between the faces
/// spanned by the other edges), one per axis.
template <int Dim>
Vec<Dim> cell_widths(const Mat<Dim>& H) {
  const Mat<Dim> Hi = H.inverse();
  Vec<Dim> wd;
  for (int d = 0; d < Dim; ++d) wd(d) = 1.0 / Hi.row(d).norm();
  return wd;
}

/// Positions wrapped into the cell: fractional coordinates in [0, 1) and the lattice shift that
/// was removed from each particle.
template <int Dim>
struct Wrapped {
  std::vector<Vec<Dim>> s;      ///< fractional coordinates, in [0, 1)
  std::vector<Vec<Dim>> shift;  ///< lattice shift removed (old s = new s + shift)
};

/// Wraps every position into the cell (x is rewritten as H s) and returns s and the shifts.
template <int Dim>
Wrapped<Dim> wrap_into_cell(const Mat<Dim>& H, std::vector<Vec<Dim>>& x) {
  const std::size_t n = x.size();
  const Mat<Dim> Hi = H.inverse();
  Wrapped<Dim> w;
  w.s.resize(n);
  w.shift.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<Dim> si = Hi * x[i];
    Vec<Dim> sh;
    for (int d = 0; d < Dim; ++d) {
      sh(d) = std::floor(si(d));
      si(d) -= sh(d);
      if (si(d) >= 1.0) { si(d) -= 1.0; sh(d) += 1.0; }
      if (si(d) < 0.0) { si(d) = 0.0; }
    }
    w.s[i] = si;
    w.shift[i] = sh;
    x[i] = H * si;
  }
  return w;
}

/// Locality order of the particles: the permutation sorting them by their bin in a grid of 64
/// bins per axis over the fractional coordinates (a row-major bin key, the last axis slowest;
/// stable, so equal keys keep their order).
template <int Dim>
std::vector<std::size_t> spatial_order(const Mat<Dim>& H, const std::vector<Vec<Dim>>& x) {
  const std::size_t n = x.size();
  const Mat<Dim> Hi = H.inverse();
  const int nb = 64;
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<Dim> s = Hi * x[i];
    std::int64_t k = 0;
    for (int d = Dim - 1; d >= 0; --d) {
      double sd = s(d) - std::floor(s(d));
      auto b = static_cast<std::int64_t>(sd * nb);
      b = std::clamp<std::int64_t>(b, 0, nb - 1);
      k = k * nb + b;
    }
    key[i] = k;
  }
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), std::size_t(0));
  std::stable_sort(perm.begin(), perm.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return perm;
}

}  // namespace dem

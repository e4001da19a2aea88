#pragma once
// The in-situ probe of the driver (`--measure-every-step`): rollkin's full decomposition (every
// mode: deformation, Type 3 rolling, twist, Option C rigid coordinates) at every touching pair,
// called after every loading step through the library's public API, as a DEM code would call it
// in its hot loop. It changes nothing in the simulation or its files; it only sums what it
// computes (so that nothing is optimised away) and says how long it took, so that its cost can
// be read against the step in the same run.
//
// Per pair (the contact rule of pair_geometry.hpp, as the force loop and measure.hpp use it):
// branch l = x_j(image) - x_i, n = l / |l|, x^c at mid-overlap; K = sphere_curvature(R, n);
// motion = the total velocities (fluctuation + affine field L x) and spins, so the modes are
// rates (every mode is linear in the motion).
#include "pair_geometry.hpp"
#include "system.hpp"
#include "types.hpp"

#include <rollkin/rollkin.hpp>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem {

/// What the probe computed over the touching pairs of one or more steps.
struct InSituSums {
  std::int64_t measured = 0;  ///< decompositions with status ok
  std::int64_t failed = 0;    ///< decompositions with another status
  double sum_abs = 0;         ///< sum over pairs of sum |y_k| over the modes (a checksum)
  double seconds = 0;         ///< wall time spent in the probe
  std::int64_t steps = 0;     ///< probed steps

  void add(const InSituSums& o) {
    measured += o.measured;
    failed += o.failed;
    sum_abs += o.sum_abs;
    seconds += o.seconds;
    steps += o.steps;
  }
};

/// Decomposes the relative motion of every touching pair of s (see the file comment); blocks of
/// rows summed in a fixed order, so the sums do not depend on the thread count.
template <int Dim>
InSituSums measure_every_contact(const System<Dim>& s) {
  using V = Vec<Dim>;
  using M = Mat<Dim>;
  const std::size_t n = s.size();
  const M L = s.Hdot * s.H.inverse();
  V shift[kImages<Dim>];
  for (int c = 0; c < kImages<Dim>; ++c) shift[c] = s.H * image_of_code<Dim>(c);
  std::vector<InSituSums> blk(kBlocks);
#pragma omp parallel for schedule(static) if (s.parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    InSituSums sums;
    for (std::size_t i = n * b / kBlocks; i < n * (b + 1) / kBlocks; ++i) {
      const V xi = s.x[i];
      const V ui = s.v[i] + L * xi;
      const auto kend = static_cast<std::size_t>(s.list.row[i + 1]);
      for (auto k = static_cast<std::size_t>(s.list.row[i]); k < kend; ++k) {
        const Entry<Dim>& e = s.list.entries[k];
        if (!e.h.touching) continue;
        const auto j = static_cast<std::size_t>(e.j);
        const V xj = s.x[j] + shift[e.code];
        const V l = xj - xi;
        const double r = l.norm();
        const PairGeometry<Dim> g = pair_geometry<Dim>(l * (1.0 / r), r, s.rad[i], s.rad[j]);
        const auto c = rollkin::Contact<double, Dim>::unchecked(
            xi, xj, g.contact_point(xi), g.n, rollkin::sphere_curvature(s.rad[i], g.n),
            rollkin::sphere_curvature(s.rad[j], g.n));
        const rollkin::PairMotion<double, Dim> m{ui, V(s.v[j] + L * xj), s.w[i], s.w[j]};
        const auto modes = rollkin::decompose(c, m);
        if (modes.ok()) {
          ++sums.measured;
          sums.sum_abs += modes.value().y.cwiseAbs().sum();
        } else {
          ++sums.failed;
        }
      }
    }
    blk[b] = sums;
  }
  InSituSums out;
  for (const InSituSums& b : blk) out.add(b);
  out.steps = 1;
  return out;
}

/// Runs the probe on s, timed, and adds its sums to acc.
template <int Dim>
void probe_every_contact(const System<Dim>& s, InSituSums& acc) {
  const auto t0 = std::chrono::steady_clock::now();
  InSituSums one = measure_every_contact(s);
  one.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  acc.add(one);
}

}  // namespace dem

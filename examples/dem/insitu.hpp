#pragma once
// The in-situ probe of the driver (`--measure-every-step`): rollkin's full decomposition (every
// mode: deformation, Type 3 rolling, twist, Option C rigid coordinates) at every touching pair,
// called after every loading step through the library's public API, as a DEM code would call it
// in its hot loop. It changes nothing in the simulation or its files; it only sums what it
// computes (so that nothing is optimised away) and says how long it took, so that its cost can
// be read against the step in the same run.
//
// Per pair, disks and spheres: rollkin's batched spheres/disks path (`batch::decompose` over the
// block's touching pairs, gathered from the particle arrays; bitwise `make_sphere_contact` +
// `decompose` per pair), whose contact rule is the one of pair_geometry.hpp: branch
// l = x_j(image) - x_i, n = l / |l|, x^c at mid-overlap (K = −P/R in closed form). Ellipses,
// ellipsoids and ovals: the measured states' contact (shaped_contact.hpp: the solver, started
// from the normal the step's force loop stored, or the ovals' closed form; curved_contact's
// make_contact with the shapes' K^p, K^q) and the general path's `decompose`. Motion = the total
// velocities (fluctuation + affine field L x) and spins, so the modes are rates (every mode is
// linear in the motion).
#include "measure_contact.hpp"
#include "shaped_contact.hpp"
#include "system.hpp"
#include "types.hpp"

#include <rollkin/batch.hpp>
#include <rollkin/rollkin.hpp>

#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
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

namespace detail {

/// The shapes' probe over the rows [i0, i1) of s: each touching pair's contact as the measured
/// states build it (set_shaped_contact, warm-started from the stored normal; curved_contact),
/// then the general path's decompose. `u` are the total velocities, `shift`, `shift_v` each image
/// code's offset and streaming velocity.
template <int Dim>
InSituSums measure_shaped_rows(const System<Dim>& s, std::size_t i0, std::size_t i1,
                               const std::vector<Vec<Dim>>& u, const Vec<Dim>* shift,
                               const Vec<Dim>* shift_v,
                               const std::vector<shapes::Ellipsoid<Dim>>& bodies,
                               const std::vector<shapes::Oval>& ovals) {
  InSituSums sums;
  std::string why;
  for (std::size_t i = i0; i < i1; ++i) {
    const auto kend = static_cast<std::size_t>(s.list.row[i + 1]);
    for (auto k = static_cast<std::size_t>(s.list.row[i]); k < kend; ++k) {
      const Entry<Dim>& e = s.list.entries[k];
      if (!e.h.touching) continue;
      const auto j = static_cast<std::size_t>(e.j);
      ContactInput<Dim> in;
      in.x_p = s.x[i];
      in.x_q = s.x[j] + shift[e.code];
      in.r_p = s.rad[i];
      in.r_q = s.rad[j];
      in.du_p = u[i];
      in.du_q = u[j] + shift_v[e.code];
      in.dtheta_p = s.w[i];
      in.dtheta_q = s.w[j];
      const shapes::Oval* op = ovals.empty() ? nullptr : &ovals[i];
      const shapes::Oval* oq = ovals.empty() ? nullptr : &ovals[j];
      set_shaped_contact<Dim>(in, {bodies[i].semi_axes, bodies[i].R, op},
                              {bodies[j].semi_axes, bodies[j].R, oq}, e.h.s.n);
      const auto c = curved_contact<Dim>(in, why);
      if (!c) {
        ++sums.failed;
        continue;
      }
      const rollkin::PairMotion<double, Dim> m{in.du_p, in.du_q, in.dtheta_p, in.dtheta_q};
      const auto y = rollkin::decompose(*c, m);
      if (!y.ok()) {
        ++sums.failed;
        continue;
      }
      ++sums.measured;
      sums.sum_abs += y.value().y.cwiseAbs().sum();
    }
  }
  return sums;
}

}  // namespace detail

/// Decomposes the relative motion of every touching pair of s (see the file comment): disks and
/// spheres with `rollkin::batch::decompose`, one batch per block of rows, shapes pair by pair;
/// blocks summed in a fixed order, so the sums do not depend on the thread count.
template <int Dim>
InSituSums measure_every_contact(const System<Dim>& s) {
  using V = Vec<Dim>;
  using M = Mat<Dim>;
  using Y = Eigen::Matrix<double, rollkin::Modes<double, Dim>::size, Eigen::Dynamic>;
  const std::size_t n = s.size();
  const M L = s.Hdot * s.H.inverse();
  V shift[kImages<Dim>], shift_v[kImages<Dim>];
  for (int c = 0; c < kImages<Dim>; ++c) {
    shift[c] = s.H * image_of_code<Dim>(c);
    shift_v[c] = L * shift[c];  // the image's streaming velocity
  }
  std::vector<V> u(n);  // total velocities v + L x (their rates out: the modes are rates)
  std::vector<InSituSums> blk(kBlocks);
  std::vector<shapes::Ellipsoid<Dim>> bodies(s.ellipses ? n : 0);  // the shapes, once per particle
  std::vector<shapes::Oval> ovals(s.ovals ? n : 0);
#pragma omp parallel for schedule(static) if (s.parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    for (std::size_t i = n * b / kBlocks; i < n * (b + 1) / kBlocks; ++i) {
      u[i] = s.v[i] + L * s.x[i];
      if (s.ellipses) bodies[i] = s.body(i);
      if (s.ovals) ovals[i] = s.oval_body(i, s.x[i]).shape;
    }
  }
  if (s.ellipses) {
#pragma omp parallel for schedule(static) if (s.parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      blk[b] = detail::measure_shaped_rows<Dim>(s, n * b / kBlocks, n * (b + 1) / kBlocks, u, shift,
                                                shift_v, bodies, ovals);
    }
    InSituSums out;
    for (const InSituSums& b : blk) out.add(b);
    out.steps = 1;
    return out;
  }
  const auto cols = [](const auto& vec) {  // a vector of fixed-size Eigen vectors as one matrix
    using T = typename std::decay_t<decltype(vec)>::value_type;
    return Eigen::Map<const Eigen::Matrix<double, T::RowsAtCompileTime, Eigen::Dynamic>>(
        vec.data()->data(), T::RowsAtCompileTime, static_cast<Eigen::Index>(vec.size()));
  };
#pragma omp parallel for schedule(static) if (s.parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    // this block's touching pairs: p = i, q = j's image (per-thread buffers, reused every step)
    thread_local std::vector<std::int32_t> p, q;
    thread_local std::vector<V> dx, dv;
    thread_local Y y;
    thread_local std::vector<rollkin::Status> status;
    p.clear();
    q.clear();
    dx.clear();
    dv.clear();
    for (std::size_t i = n * b / kBlocks; i < n * (b + 1) / kBlocks; ++i) {
      const auto kend = static_cast<std::size_t>(s.list.row[i + 1]);
      for (auto k = static_cast<std::size_t>(s.list.row[i]); k < kend; ++k) {
        const Entry<Dim>& e = s.list.entries[k];
        if (!e.h.touching) continue;
        p.push_back(static_cast<std::int32_t>(i));
        q.push_back(e.j);
        dx.push_back(shift[e.code]);
        dv.push_back(shift_v[e.code]);
      }
    }
    InSituSums sums;
    if (!p.empty()) {
      const auto m = static_cast<Eigen::Index>(p.size());
      const auto in = rollkin::sphere_batch(cols(s.x), cols(u), cols(s.w),
                                            Eigen::Map<const Eigen::VectorXd>(s.rad.data(), static_cast<Eigen::Index>(n)),
                                            Eigen::Map<const Eigen::VectorXi>(p.data(), m),
                                            Eigen::Map<const Eigen::VectorXi>(q.data(), m))
                          .with_shifts(cols(dx), cols(dv));
      y.resize(Y::RowsAtCompileTime, m);
      status.resize(p.size());
      rollkin::batch::decompose(in, y, status.data());
      for (Eigen::Index c = 0; c < m; ++c) {
        if (status[static_cast<std::size_t>(c)] == rollkin::Status::ok) {
          ++sums.measured;
          sums.sum_abs += y.col(c).cwiseAbs().sum();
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

#pragma once
// The in-situ probe of the driver (`--measure-every-step`): rollkin's full decomposition (every
// mode: deformation, Type 3 rolling, twist, Option C rigid coordinates) at every touching pair,
// called after every loading step through the library's public API, as a DEM code would call it
// in its hot loop. It changes nothing in the simulation or its files; it only sums what it
// computes (so that nothing is optimised away) and says how long it took, so that its cost can
// be read against the step in the same run.
//
// Per pair, disks and spheres: rollkin's batched spheres/disks path (`batch::decompose` over the
// touching pairs, straight on the driver's particle arrays, on the CPU's vector path; bitwise
// `make_sphere_contact` + `decompose` per pair on the generic path, to the batch's bound on the
// others), whose contact rule is the one of pair_geometry.hpp: branch l = x_j(image) - x_i,
// n = l / |l|, x^c at mid-overlap (K = −P/R in closed form). Ellipses,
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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dem {

/// The probe's buffers, kept between evaluations so that nothing is allocated once they have
/// grown to the particle and contact counts (raw doubles: the same buffers serve 2D and 3D).
struct InSituWork {
  std::vector<double> u;                   ///< total velocities v + L x, D per particle
  std::vector<std::int32_t> p, q;          ///< the contact list's home pairs
  std::vector<std::int32_t> pi, qi;        ///< its image pairs
  std::vector<double> shift_x, shift_v;    ///< the image pairs' shifts of q, D per pair
  std::vector<double> y;                   ///< the modes, W per contact (AoS)
  std::vector<rollkin::Status> status;     ///< the batched kernels' statuses
  std::vector<std::size_t> home, image;    ///< per block of rows: its pairs' first index
  std::vector<shapes::Ellipsoid<2>> ellipses;  ///< shapes (2D): each particle's pose, once per evaluation
  std::vector<shapes::Ellipsoid<3>> ellipsoids;  ///< shapes (3D): the same
  std::vector<shapes::Oval> ovals;         ///< ovals: each particle's outline
  bool rooms = false;  ///< walk in the threads' rooms (one per block of rows) on one thread too (tests)

  /// The shapes' buffer of dimension Dim.
  template <int Dim>
  std::vector<shapes::Ellipsoid<Dim>>& bodies() {
    if constexpr (Dim == 2)
      return ellipses;
    else
      return ellipsoids;
  }
};

namespace detail {

/// One block of rows' share of the shapes' probe (summed in a fixed order).
struct ShapedRowSums {
  std::int64_t measured = 0, failed = 0;
  double sum_abs = 0;
};

}  // namespace detail

/// What the probe computed over the touching pairs of one or more steps.
struct InSituSums {
  std::int64_t measured = 0;  ///< decompositions with status ok
  std::int64_t failed = 0;    ///< decompositions with another status
  double sum_abs = 0;         ///< sum over pairs of sum |y_k| over the modes (a checksum)
  double seconds = 0;         ///< wall time spent in the probe
  std::int64_t steps = 0;     ///< probed steps
  InSituWork work;            ///< the buffers of the evaluations summed here (not summed)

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
/// then the general path's decompose. `u` are the total velocities (D per particle), `shift`, `shift_v` each image
/// code's offset and streaming velocity.
template <int Dim>
ShapedRowSums measure_shaped_rows(const System<Dim>& s, std::size_t i0, std::size_t i1,
                               const double* u, const Vec<Dim>* shift,
                               const Vec<Dim>* shift_v,
                               const std::vector<shapes::Ellipsoid<Dim>>& bodies,
                               const std::vector<shapes::Oval>& ovals) {
  ShapedRowSums sums;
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
      in.du_p = Eigen::Map<const Vec<Dim>>(u + Dim * i);
      in.du_q = Eigen::Map<const Vec<Dim>>(u + Dim * j) + shift_v[e.code];
      in.dtheta_p = s.w[i];
      in.dtheta_q = s.w[j];
      const shapes::Oval* op = ovals.empty() ? nullptr : &ovals[i];
      const shapes::Oval* oq = ovals.empty() ? nullptr : &ovals[j];
      const double ap = op ? s.angle[i] : 0, aq = oq ? s.angle[j] : 0;  // the force loop's poses
      set_shaped_contact<Dim>(in, {bodies[i].semi_axes, bodies[i].R, op, ap},
                              {bodies[j].semi_axes, bodies[j].R, oq, aq}, e.h.s.n);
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

/// Whether the probe walks only the force loop's candidates of s: they are those of its last
/// force evaluation, on its current list (else it walks every entry).
template <int Dim>
bool walks_candidates(const System<Dim>& s) {
  const Candidates<Dim>& c = s.cand;
  return c.recorded && c.builds == s.list.builds && c.entries == s.list.entries.size() &&
         c.end.size() == s.size() && c.k.size() >= c.entries;
}

/// Decomposes the relative motion of every touching pair of s (see the file comment), with the
/// buffers w. Disks and spheres: the pairs are gathered in one walk per block of rows, over the
/// force loop's candidates when they are current (with threads each block into a room of its
/// own, then moved together), into one contact list: the home pairs, then those with an image
/// shift; then one `rollkin::batch::decompose` over the home pairs, straight on the driver's
/// arrays, and one over the image pairs with their shifts, on the CPU's vector path; then one
/// reduction of the modes in a fixed order of fixed column ranges, so the sums do not depend on
/// the thread count. Shapes pair by pair, blocks summed in a fixed order.
template <int Dim>
InSituSums measure_every_contact(const System<Dim>& s, InSituWork& w) {
  using V = Vec<Dim>;
  using M = Mat<Dim>;
  constexpr int W = rollkin::Modes<double, Dim>::size;
  const std::size_t n = s.size();
  const M L = s.Hdot * s.H.inverse();
  V shift[kImages<Dim>], shift_v[kImages<Dim>];
  for (int c = 0; c < kImages<Dim>; ++c) {
    shift[c] = s.H * image_of_code<Dim>(c);
    shift_v[c] = L * shift[c];  // the image's streaming velocity
  }
  const int home = code_of_image<Dim>(V::Zero());
  w.u.resize(Dim * n);  // total velocities v + L x (their rates out: the modes are rates)
  double* const u = w.u.data();
  w.home.resize(kBlocks + 1);
  w.image.resize(kBlocks + 1);
  const auto first_row = [n](std::size_t b) { return n * b / kBlocks; };
  if (s.ellipses) {
#pragma omp parallel for schedule(static) if (s.parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb)
      for (std::size_t i = first_row(static_cast<std::size_t>(bb)); i < first_row(static_cast<std::size_t>(bb) + 1); ++i)
        Eigen::Map<V>(u + Dim * i) = s.v[i] + L * s.x[i];
    std::vector<shapes::Ellipsoid<Dim>>& bodies = w.bodies<Dim>();  // the shapes, once per particle
    bodies.resize(n);
    std::vector<shapes::Oval>& ovals = w.ovals;
    ovals.resize(s.ovals ? n : 0);
    detail::ShapedRowSums blk[kBlocks];
#pragma omp parallel for schedule(static) if (s.parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      for (std::size_t i = first_row(b); i < first_row(b + 1); ++i) {
        bodies[i] = s.body(i);
        if (s.ovals) ovals[i] = s.oval_body(i, s.x[i]).shape;
      }
    }
#pragma omp parallel for schedule(static) if (s.parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      blk[b] = detail::measure_shaped_rows<Dim>(s, first_row(b), first_row(b + 1), u, shift, shift_v,
                                                bodies, ovals);
    }
    InSituSums out;
    for (const detail::ShapedRowSums& b : blk) {
      out.measured += b.measured;
      out.failed += b.failed;
      out.sum_abs += b.sum_abs;
    }
    out.steps = 1;
    return out;
  }
  // One walk per block of rows: the total velocities, and the touching pairs, home pairs into
  // p, q, image pairs with their shifts into pi, qi, shift_x, shift_v. Only the force loop's
  // candidates are walked when they are this step's (candidates.hpp: every touching entry is
  // one, in entry order), so the pairs come in the same order as over every entry.
  const std::size_t ne = s.list.entries.size();
  const bool by_cand = walks_candidates(s);
  w.p.resize(ne);
  w.q.resize(ne);
  w.pi.resize(ne);
  w.qi.resize(ne);
  w.shift_x.resize(Dim * ne);
  w.shift_v.resize(Dim * ne);
  std::int32_t *const ph = w.p.data(), *const qh = w.q.data(), *const pim = w.pi.data(),
                     *const qim = w.qi.data();
  double *const dx = w.shift_x.data(), *const dv = w.shift_v.data();
  // block b's rows, its pairs from kh (home) and ki (image) on, which it advances (its counts
  // and the arrays in locals: no store-to-load chain through the references)
  const auto walk_rows = [&](std::size_t b, std::size_t& kh_out, std::size_t& ki_out) {
    std::size_t kh = kh_out, ki = ki_out;
    const Entry<Dim>* const ent = s.list.entries.data();
    const std::int32_t *const row = s.list.row.data(), *const ck = s.cand.k.data(), *const cend = s.cand.end.data();
    const bool cand = by_cand;
    std::int32_t *const p_h = ph, *const q_h = qh, *const p_i = pim, *const q_i = qim;
    double *const sx = dx, *const sv = dv, *const ut = u;
    const std::size_t i1 = first_row(b + 1);
    for (std::size_t i = first_row(b); i < i1; ++i) {
      Eigen::Map<V>(ut + Dim * i) = s.v[i] + L * s.x[i];
      const auto k0 = static_cast<std::size_t>(row[i]);
      const auto kend = static_cast<std::size_t>(cand ? cend[i] : row[i + 1]);
      for (auto c = k0; c < kend; ++c) {
        const Entry<Dim>& e = ent[cand ? static_cast<std::size_t>(ck[c]) : c];
        if (!e.h.touching) continue;
        if (e.code == home) {
          p_h[kh] = static_cast<std::int32_t>(i);
          q_h[kh++] = e.j;
        } else {
          p_i[ki] = static_cast<std::int32_t>(i);
          q_i[ki] = e.j;
          Eigen::Map<V>(sx + Dim * ki) = shift[e.code];
          Eigen::Map<V>(sv + Dim * ki++) = shift_v[e.code];
        }
      }
    }
    kh_out = kh;
    ki_out = ki;
  };
  w.home[0] = w.image[0] = 0;
  if (s.parallel() || w.rooms) {
    // each block into its own room, from its rows' first entry (room for all their entries) ...
#pragma omp parallel for schedule(static) if (s.parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      const auto room = static_cast<std::size_t>(s.list.row[first_row(b)]);
      std::size_t kh = room, ki = room;
      walk_rows(b, kh, ki);
      w.home[b + 1] = kh - room;
      w.image[b + 1] = ki - room;
    }
    // ... then the blocks' pairs moved together, in block order
    for (std::size_t b = 0; b < kBlocks; ++b) {
      const auto room = static_cast<std::size_t>(s.list.row[first_row(b)]);
      const std::size_t nh = w.home[b + 1], ni = w.image[b + 1];
      w.home[b + 1] = w.home[b] + nh;
      w.image[b + 1] = w.image[b] + ni;
      if (room != w.home[b]) {  // the room's start is never below the pairs' place
        std::copy(ph + room, ph + room + nh, ph + w.home[b]);
        std::copy(qh + room, qh + room + nh, qh + w.home[b]);
      }
      if (room != w.image[b]) {
        std::copy(pim + room, pim + room + ni, pim + w.image[b]);
        std::copy(qim + room, qim + room + ni, qim + w.image[b]);
        std::copy(dx + Dim * room, dx + Dim * (room + ni), dx + Dim * w.image[b]);
        std::copy(dv + Dim * room, dv + Dim * (room + ni), dv + Dim * w.image[b]);
      }
    }
  } else {  // one thread: each block's pairs right after the previous block's (the same list)
    std::size_t kh = 0, ki = 0;
    for (std::size_t b = 0; b < kBlocks; ++b) {
      walk_rows(b, kh, ki);
      w.home[b + 1] = kh;
      w.image[b + 1] = ki;
    }
  }
  const std::size_t mh = w.home[kBlocks], m = mh + w.image[kBlocks];
  w.y.resize(W * m);
  w.status.resize(m);
  InSituSums out;
  out.steps = 1;
  if (m == 0) return out;
  using Y = Eigen::Matrix<double, W, Eigen::Dynamic>;
  constexpr int R = rollkin::rot_dim(Dim);
  rollkin::Execution ex;
  ex.threads = s.parallel() ? 0 : 1;
  // the driver's arrays as they are (AoS: a particle's values contiguous), no copy
  rollkin::SphereBatch<double, Dim, std::int32_t> home_pairs;
  home_pairs.x = rollkin::aos<Dim>(s.x.data()->data());
  home_pairs.v = rollkin::aos<Dim>(static_cast<const double*>(u));
  home_pairs.omega = rollkin::aos<R>(s.w.data()->data());
  home_pairs.radius = rollkin::aos<1>(s.rad.data());
  home_pairs.p = rollkin::aos<1>(static_cast<const std::int32_t*>(w.p.data()));
  home_pairs.q = rollkin::aos<1>(static_cast<const std::int32_t*>(w.q.data()));
  home_pairs.count = static_cast<std::ptrdiff_t>(mh);
  if (mh > 0)
    rollkin::batch::decompose(home_pairs, Eigen::Map<Y>(w.y.data(), W, static_cast<Eigen::Index>(mh)),
                              w.status.data(), {}, ex);
  if (m > mh) {
    auto image_pairs = home_pairs.with_shifts(rollkin::aos<Dim>(static_cast<const double*>(dx)),
                                              rollkin::aos<Dim>(static_cast<const double*>(dv)));
    image_pairs.p = rollkin::aos<1>(static_cast<const std::int32_t*>(pim));
    image_pairs.q = rollkin::aos<1>(static_cast<const std::int32_t*>(qim));
    image_pairs.count = static_cast<std::ptrdiff_t>(m - mh);
    rollkin::batch::decompose(image_pairs,
                              Eigen::Map<Y>(w.y.data() + W * mh, W, static_cast<Eigen::Index>(m - mh)),
                              w.status.data() + mh, {}, ex);
  }
  // the reduction: kBlocks fixed column ranges (a failed contact's modes are 0: it adds nothing)
  double part[kBlocks];
  std::int64_t bad[kBlocks];
#pragma omp parallel for schedule(static) if (s.parallel())
  for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const std::size_t c0 = m * b / kBlocks, c1 = m * (b + 1) / kBlocks;
    part[b] = Eigen::Map<const Y>(w.y.data() + W * c0, W, static_cast<Eigen::Index>(c1 - c0)).cwiseAbs().sum();
    std::int64_t f = 0;
    for (std::size_t c = c0; c < c1; ++c) f += w.status[c] != rollkin::Status::ok;
    bad[b] = f;
  }
  for (std::size_t b = 0; b < kBlocks; ++b) {
    out.sum_abs += part[b];
    out.failed += bad[b];
  }
  out.measured = static_cast<std::int64_t>(m) - out.failed;
  return out;
}

/// The probe with buffers of its own (allocated for this one evaluation).
template <int Dim>
InSituSums measure_every_contact(const System<Dim>& s) {
  InSituWork w;
  return measure_every_contact(s, w);
}

/// Runs the probe on s, timed, and adds its sums to acc.
template <int Dim>
void probe_every_contact(const System<Dim>& s, InSituSums& acc) {
  const auto t0 = std::chrono::steady_clock::now();
  InSituSums one = measure_every_contact(s, acc.work);
  one.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  acc.add(one);
}

}  // namespace dem

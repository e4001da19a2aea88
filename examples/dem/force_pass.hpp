#pragma once
// Pass 1 of the driver's force loop (System::compute_forces, system_forces.hpp): the rows of the
// neighbour list, each touching pair's force computed once by the row owner (contact_law.hpp:
// rollkin's spring_update_unchecked; disks and spheres (3D: with the two bodies' step rotations
// of System's buffer) the touching pairs queued and evaluated in blocks in lanes by
// rollkin::spring_update_lanes: the same bits), i's side summed, j's side written to its slot,
// every sum in the order of the entries.
#include "candidates.hpp"
#include "contact_law.hpp"
#include "neighbour_list.hpp"
#include "shapes/ellipse_law.hpp"
#include "shapes/oval_law.hpp"
#include "types.hpp"

#include <rollkin/springs_lanes.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem {

/// The law on a block of queued sphere or disk pairs in lanes (rollkin::spring_update_lanes), a
/// function of its own: pass 1's VEX and EVEX clones (force_pass_vex.hpp) `flatten` what they
/// call, and would each get a copy of the lanes (build time); the lanes choose their own ISA.
/// Called once per flush of the queue.
template <int Dim, bool Off>
[[gnu::noinline]] void law_in_lanes(const rollkin::SpringLaw<double>& law,
                                    const rollkin::SpringLaneContact<double, Dim>* b, std::size_t count, double dt,
                                    rollkin::Status* status) {
  rollkin::spring_update_lanes(rollkin::SpringModes<Off>{}, law, b, count, dt, status);
}
/// law_in_lanes compiled once, in system_forces_2d.cpp and system_forces_3d.cpp.
#define DEM_LAW_IN_LANES(EXTERN, DIM, OFF)                                                                     \
  EXTERN template void law_in_lanes<DIM, OFF>(const rollkin::SpringLaw<double>&,                              \
                                              const rollkin::SpringLaneContact<double, DIM>*, std::size_t, double, \
                                              rollkin::Status*)
DEM_LAW_IN_LANES(extern, 2, false);
DEM_LAW_IN_LANES(extern, 2, true);
DEM_LAW_IN_LANES(extern, 3, false);
DEM_LAW_IN_LANES(extern, 3, true);

/// The system's arrays that pass 1 reads and writes (System's own, by reference).
template <int Dim>
struct RowsPass {
  using V = Vec<Dim>;
  using M = Mat<Dim>;
  using R = Rot<Dim>;
  const std::vector<V>& x;
  const std::vector<V>& v;
  const std::vector<R>& w;
  const std::vector<double>& rad;
  std::vector<V>& f;
  std::vector<R>& t;
  NeighbourList<Dim>& list;
  Candidates<Dim>& cand;
  const rollkin::SpringLaw<double>& law;  ///< System's (run() reads it through one local copy per block)
  double dt;
  /// Ellipses or ellipsoids: each particle's shape (orientation, semi-axes; centred at 0); null
  /// for disks and spheres.
  const shapes::Ellipsoid<Dim>* bodies = nullptr;
  /// Ovals (2D): each particle's oval (angle and shape; centred at 0), used instead of `bodies`;
  /// null otherwise.
  const shapes::OvalBody* ovals = nullptr;
  /// Spheres (3D): each particle's step rotation, rollkin::step_rotation(w dt) (System's buffer,
  /// filled once per evaluation), passed to the law for both bodies of each pair; null in 2D and
  /// for shapes.
  const rollkin::StepRotation<double, Dim>* rots = nullptr;

  /// Sums of one block of rows.
  struct BlockSums {
    M sig = M::Zero();   ///< sum of f l^T
    double fc = 0;       ///< sum of |f| (diagnostic evaluations only)
    std::size_t nc = 0;  ///< touching pairs
    rollkin::Status status = rollkin::Status::ok;  ///< the first refusal of the law, if any
    shapes::ContactStatus solver = shapes::ContactStatus::touching;  ///< shapes: the first failure
    std::int64_t bad_i = -1, bad_j = -1;             ///< and its pair (of either)
  };

  /// Pass 1 over the rows [i0, i1), each touching pair evaluated (disks and spheres: queued and
  /// evaluated in lanes, `lane_contact`; `PerPair`: one at a time, the test's reference) and
  /// applied in entry order, so every sum is in the order of the entries. Walk: only the candidates of
  /// each row (Candidates::usable), or every entry, recording the candidates (candidates.hpp),
  /// both in entry order. Ellipses, ellipsoids and ovals: each pair whose bounding circles
  /// (spheres) overlap goes to the contact solver (shapes/ellipse_law.hpp, oval_law.hpp; ovals
  /// when `ovals` is set); a compile-time choice, so that
  /// the disks' and spheres' loop is the same code as without it. `Off`: the law's rolling and
  /// twisting are off and compiled out (contact_law.hpp; disks and spheres).
  template <bool Diag, bool OnlyCandidates, bool Ellipses = false, bool Off = false, bool PerPair = false>
  void run(std::size_t i0, std::size_t i1, const M& L, const V* shift, BlockSums& out) {
    // disks and spheres: the touching pairs queued (the walk as below), the law in lanes on the
    // queue (flushed after a row once it holds kFlush pairs, and when full), then each pair's
    // result applied in the queue's order: the entries' order, so every sum the same bits
    constexpr bool kQueued = !Ellipses && !PerPair;
    constexpr std::size_t kCap = kQueued ? 64 : 1, kFlush = 32;
    struct Queued {
      Entry<Dim>* e;
      std::size_t i;
      V l;
    };
    Queued queue[kCap];
    // the lanes' entries, each set in full (lane_contact, the law) before it is read: one buffer per
    // thread, not default-initialised at every call (64 entries per block of rows cost more than
    // the law on a block of 1,200 disks' rows)
    static thread_local rollkin::SpringLaneContact<double, Dim> lane[kCap];
    static thread_local rollkin::SpringResponse<double, Dim> resp[kCap];
    rollkin::Status lane_status[kCap];
    std::size_t nq = 0;
    std::size_t acc_row = i0;  // the first row whose sums are not written yet (queued)
    V acc_f = V::Zero();
    R acc_t = R::Zero();
    M sig = M::Zero();
    double fc = 0;
    std::size_t nc = 0;
    const rollkin::SpringLaw<double> lw = law;  // a local: the stores below cannot alias it
    const double step = dt;
    const V* xs = x.data();
    const V* vs = v.data();
    const R* ws = w.data();
    const double* rad_ = rad.data();
    Entry<Dim>* ent = list.entries.data();
    const std::int32_t* row = list.row.data();
    std::int32_t* ck = cand.k.data();
    std::int32_t* cend = cand.end.data();
    V* const fs = f.data();  // locals: the stores may alias anything behind `this`
    R* const ts = t.data();
    JSide<Dim>* const jsides = list.jside.data();
    const double cs = cand.skin;
    const shapes::Ellipsoid<Dim>* const shape = bodies;
    const shapes::OvalBody* const oval = ovals;
    const rollkin::StepRotation<double, Dim>* const rot = rots;
    // a touching pair's result taken into the sums: j's side, i's side (fi_, ti_), the stress
    auto apply = [&](Entry<Dim>& e, const ContactForce<Dim>& c, const V& l, V& fi_, R& ti_) DEM_LAMBDA_INLINE {
      JSide<Dim>& js = jsides[static_cast<std::size_t>(e.slot)];
      js.f = c.f;
      js.t = c.tj;
      fi_ -= c.f;
      ti_ += c.ti;
      sig.noalias() += c.f * l.transpose();
      if constexpr (Diag) fc += c.f.norm();
      ++nc;
    };
    auto refused = [&](rollkin::Status st, std::size_t i_, std::size_t j_) DEM_LAMBDA_INLINE {
      if (st != rollkin::Status::ok && out.status == rollkin::Status::ok) {
        out.status = st;
        out.bad_i = static_cast<std::int64_t>(i_);
        out.bad_j = static_cast<std::int64_t>(j_);
      }
    };
    // the queue evaluated in lanes and applied in its order; the rows before `upto` complete
    auto flush = [&](std::size_t upto) {
      if constexpr (kQueued) {
        law_in_lanes<Dim, Off>(lw, lane, nq, step, lane_status);
        for (std::size_t u = 0; u < nq; ++u) {
          const Queued& q = queue[u];
          for (; acc_row < q.i; ++acc_row, acc_f = V::Zero(), acc_t = R::Zero()) {
            fs[acc_row] = acc_f;
            ts[acc_row] = acc_t;
          }
          ContactForce<Dim> c;  // as contact_force: zero when the law refuses
          if (lane_status[u] == rollkin::Status::ok) take_response<Dim>(resp[u], q.e->h, c);
          refused(lane_status[u], q.i, static_cast<std::size_t>(q.e->j));
          apply(*q.e, c, q.l, acc_f, acc_t);
        }
        nq = 0;
        for (; acc_row < upto; ++acc_row, acc_f = V::Zero(), acc_t = R::Zero()) {
          fs[acc_row] = acc_f;
          ts[acc_row] = acc_t;
        }
      } else {
        (void)upto;
      }
    };
    for (std::size_t i = i0; i < i1; ++i) {
      V fi = V::Zero();
      R ti = R::Zero();
      const V xi = xs[i];
      const double ri = rad_[i];
      // one entry: the touching test, then the law; true if a candidate
      auto entry = [&](std::size_t k) DEM_LAMBDA_INLINE {
        Entry<Dim>& e = ent[k];
        const auto j = static_cast<std::size_t>(e.j);
        const V l = xs[j] + shift[e.code] - xi;
        const double rs = ri + rad_[j];
        const double r2 = l.squaredNorm();
        if (r2 >= rs * rs) {
          if (e.h.touching) release(e);
        } else {
          const V dv = vs[j] - vs[i] + L * l;
          ContactForce<Dim> c;
          if constexpr (Ellipses) {  // the bounding circles (spheres) overlap: the solver decides
            shapes::EllipsePairStatus es;
            if constexpr (Dim == 2)
              if (oval)
                es = shapes::oval_contact_force(oval[i], oval[j], l, dv, ws[i], ws[j], e.meff, lw,
                                                step, e.h, c);
            if (Dim == 3 || !oval)
              es = shapes::ellipsoid_contact_force<Dim>(shape[i], shape[j], l, dv, ws[i], ws[j],
                                                        e.meff, lw, step, e.h, c);
            if (es.solver == shapes::ContactStatus::separated) {
              if (e.h.touching) release(e);
              return true;  // a candidate (its bounding circles overlap)
            }
            if (!es.touching() && out.solver == shapes::ContactStatus::touching &&
                out.status == rollkin::Status::ok) {
              out.solver = es.solver;
              out.status = es.law;
              out.bad_i = static_cast<std::int64_t>(i);
              out.bad_j = static_cast<std::int64_t>(j);
            }
          } else if constexpr (kQueued) {  // queued; 3D: the two bodies' step rotations once per particle
            if (nq == kCap) flush(i);
            lane_contact<Dim>(l, ri, rad_[j], dv, ws[i], ws[j], Dim == 3 ? rot + i : nullptr,
                              Dim == 3 ? rot + j : nullptr, e.meff, step, e.h, resp[nq], lane[nq]);
            queue[nq++] = Queued{&e, i, l};
            return !(r2 >= (rs + cs) * (rs + cs));
          } else if constexpr (Dim == 3) {  // PerPair: one pair at a time, the same bits (the test's reference)
            refused(contact_force<3, Off>(l, ri, rad_[j], dv, ws[i], ws[j], rot[i], rot[j], e.meff, lw, step, e.h, c),
                    i, j);
          } else {
            refused(contact_force<2, Off>(l, ri, rad_[j], dv, ws[i], ws[j], e.meff, lw, step, e.h, c), i, j);
          }
          apply(e, c, l, fi, ti);
        }
        return !(r2 >= (rs + cs) * (rs + cs));  // as the touching test (a NaN is kept)
      };
      const auto k0 = static_cast<std::size_t>(row[i]);
      if constexpr (OnlyCandidates) {
        const auto send = static_cast<std::size_t>(cend[i]);
        for (std::size_t s = k0; s < send; ++s) entry(static_cast<std::size_t>(ck[s]));
      } else {
        const auto kend = static_cast<std::size_t>(row[i + 1]);
        std::size_t m = k0;
        std::uint8_t* mark = cand.slot_mark.data();
        for (std::size_t k = k0; k < kend; ++k) {
          ck[m] = static_cast<std::int32_t>(k);  // kept only if a candidate
          const bool c = entry(k);
          m += c ? std::size_t{1} : std::size_t{0};
          mark[static_cast<std::size_t>(ent[k].slot)] = c ? 1 : 0;
        }
        cend[i] = static_cast<std::int32_t>(m);
      }
      if constexpr (kQueued) {
        if (nq >= kFlush) flush(i + 1);
      } else {
        fs[i] = fi;
        ts[i] = ti;
      }
    }
    flush(i1);
    out.sig = sig;
    out.fc = fc;
    out.nc = nc;
  }

 private:
  /// A pair that no longer touches: history and j side cleared (written only on this change,
  /// which keeps far pairs' cache lines clean).
  void release(Entry<Dim>& e) {
    e.h.touching = 0;
    e.h.sliding = 0;
    list.jside[static_cast<std::size_t>(e.slot)] = JSide<Dim>{};
  }
};

}  // namespace dem

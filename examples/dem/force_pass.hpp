#pragma once
// Pass 1 of the driver's force loop (System::compute_forces, system_forces.hpp): the rows of the
// neighbour list, each touching pair's force computed once by the row owner (contact_law.hpp:
// rollkin's spring_update_unchecked, one pair at a time; 3D spheres with the two bodies' step
// rotations of System's buffer), i's side summed directly, j's side written to its slot.
#include "candidates.hpp"
#include "contact_law.hpp"
#include "neighbour_list.hpp"
#include "shapes/ellipse_law.hpp"
#include "shapes/oval_law.hpp"
#include "types.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem {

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

  /// Pass 1 over the rows [i0, i1), each touching pair evaluated when found and applied in
  /// entry order, so every sum is in the order of the entries. Walk: only the candidates of
  /// each row (Candidates::usable), or every entry, recording the candidates (candidates.hpp),
  /// both in entry order. Ellipses, ellipsoids and ovals: each pair whose bounding circles
  /// (spheres) overlap goes to the contact solver (shapes/ellipse_law.hpp, oval_law.hpp; ovals
  /// when `ovals` is set); a compile-time choice, so that
  /// the disks' and spheres' loop is the same code as without it. `Off`: the law's rolling and
  /// twisting are off and compiled out (contact_law.hpp; disks and spheres).
  template <bool Diag, bool OnlyCandidates, bool Ellipses = false, bool Off = false>
  void run(std::size_t i0, std::size_t i1, const M& L, const V* shift, BlockSums& out) {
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
          } else {
            rollkin::Status st;
            if constexpr (Dim == 3)  // the two bodies' step rotations, once per particle
              st = contact_force<3, Off>(l, ri, rad_[j], dv, ws[i], ws[j], rot[i], rot[j], e.meff,
                                         lw, step, e.h, c);
            else
              st = contact_force<2, Off>(l, ri, rad_[j], dv, ws[i], ws[j], e.meff, lw, step, e.h, c);
            if (st != rollkin::Status::ok && out.status == rollkin::Status::ok) {
              out.status = st;
              out.bad_i = static_cast<std::int64_t>(i);
              out.bad_j = static_cast<std::int64_t>(j);
            }
          }
          JSide<Dim>& js = jsides[static_cast<std::size_t>(e.slot)];
          js.f = c.f;
          js.t = c.tj;
          fi -= c.f;
          ti += c.ti;
          sig.noalias() += c.f * l.transpose();
          if constexpr (Diag) fc += c.f.norm();
          ++nc;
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
      fs[i] = fi;
      ts[i] = ti;
    }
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

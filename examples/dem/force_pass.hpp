#pragma once
// Pass 1 of the driver's force loop (System::compute_forces, system.hpp): the rows of the
// neighbour list, each touching pair's force computed once by the row owner, i's side summed
// directly, j's side written to its slot. In 3D the touching pairs are queued and evaluated two
// side by side (lanes.hpp, contact_law.hpp's contact_lanes), which gives bitwise the results of
// one pair at a time; in 2D each pair is evaluated when found.
#include "candidates.hpp"
#include "contact_law.hpp"
#include "lanes.hpp"
#include "neighbour_list.hpp"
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
  ContactLaw law;  ///< copied: the loops read locals (a reference could alias the stores)
  double dt;

  /// Sums of one block of rows.
  struct BlockSums {
    M sig = M::Zero();   ///< sum of f l^T
    double fc = 0;       ///< sum of |f| (diagnostic evaluations only)
    std::size_t nc = 0;  ///< touching pairs
  };
  static constexpr std::size_t kDim = Dim;
  /// Pairs are evaluated side by side in 3D (lanes.hpp); in 2D, the law is too short to pay.
  static constexpr bool kPack = DEM_HAVE_PACK && Dim == 3;
  /// Pass 1 tests the entries and queues the touching pairs, up to this many at a time.
  static constexpr std::size_t kQueue = 32;
  /// Touching pairs waiting for the law: entry, row, branch vector and squared length.
  struct Queue {
    std::int32_t k[kQueue], i[kQueue];
    double l[kDim][kQueue], r2[kQueue];
  };

  /// Running sums of pass 1 (|f| only if Diag).
  template <bool Diag>
  struct Sums {
    double sig[kDim][kDim] = {};
    double fc = 0;
    std::size_t nc = 0;
  };

  /// Pass 1 over the rows [i0, i1), each touching pair evaluated once and applied in entry
  /// order, so every sum is in the order of the entries. With packs (3D), every entry is
  /// written to the queue's next place, which only a touching pair advances (no branch on it),
  /// and a full queue is evaluated side by side; otherwise each pair is evaluated when found.
  /// Walk: only the candidates of each row (Candidates::usable), or every entry, recording the
  /// candidates (candidates.hpp), both in entry order.
  template <bool Diag, bool OnlyCandidates>
  void run(std::size_t i0, std::size_t i1, const M& L, const V* shift, BlockSums& out) {
    Queue qu;
    std::size_t nq = 0;
    Sums<Diag> sums;
    [[maybe_unused]] const ContactLaw lw = law;  // the one-pair path's (2D)
    [[maybe_unused]] const double step = dt;
    const V* xs = x.data();
    const V* vs = v.data();
    const R* ws = w.data();
    const double* rad_ = rad.data();
    Entry<Dim>* ent = list.entries.data();
    const std::int32_t* row = list.row.data();
    std::int32_t* ck = cand.k.data();
    std::int32_t* cend = cand.end.data();
    V* const fs = f.data();  // locals: the packet stores may alias anything behind `this`
    R* const ts = t.data();
    JSide<Dim>* const jsides = list.jside.data();
    [[maybe_unused]] const double cs = cand.skin;
    for (std::size_t i = i0; i < i1; ++i) {
      V fi = V::Zero();
      R ti = R::Zero();
      fs[i] = fi;
      ts[i] = ti;
      const V xi = xs[i];
      const double ri = rad_[i];
      // one entry: the touching test, then the law (now or queued); true if a candidate
      auto entry = [&](std::size_t k) DEM_LAMBDA_INLINE {
        Entry<Dim>& e = ent[k];
        const auto j = static_cast<std::size_t>(e.j);
        const V l = xs[j] + shift[e.code] - xi;
        const double rs = ri + rad_[j];
        const double r2 = l.squaredNorm();
        const bool touch = !(r2 >= rs * rs);
        if constexpr (kPack) {
          for (int d = 0; d < Dim; ++d) qu.l[d][nq] = l(d);
          qu.r2[nq] = r2;
          qu.k[nq] = static_cast<std::int32_t>(k);
          qu.i[nq] = static_cast<std::int32_t>(i);
          if (!touch && e.h.touching) release(e);
          nq += touch ? 1 : 0;
          if (nq == kQueue) {
            apply_queue(qu, nq, L, sums);
            nq = 0;
          }
        } else {
          if (!touch) {
            if (e.h.touching) release(e);
          } else {
            const V dv = vs[j] - vs[i] + L * l;
            ContactForce<Dim> c;
            contact_force<Dim>(l, std::sqrt(r2), ri, rad_[j], dv, ws[i], ws[j], e.meff, lw, step,
                               e.h, c);
            JSide<Dim>& js = jsides[static_cast<std::size_t>(e.slot)];
            js.f = c.f;
            js.t = c.tj;
            fi -= c.f;
            ti += c.ti;
            add_pair_sums(sums, c.f.data(), l.data(), 1);
          }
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
      if constexpr (!kPack) {
        fs[i] = fi;
        ts[i] = ti;
      }
    }
    if constexpr (kPack) apply_queue(qu, nq, L, sums);
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c) out.sig(a, c) = sums.sig[a][c];
    out.fc = sums.fc;
    out.nc = sums.nc;
  }

 private:
  /// Adds a touching pair to the sums: force fq on j, branch l (components `stride` apart).
  template <bool Diag>
  DEM_INLINE static void add_pair_sums(Sums<Diag>& sums, const double* fq, const double* l,
                                       std::size_t stride) {
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c)
        sums.sig[a][c] += fq[a] * l[static_cast<std::size_t>(c) * stride];
    if constexpr (Diag) {
      double f2 = fq[0] * fq[0];
      for (int d = 1; d < Dim; ++d) f2 += fq[d] * fq[d];
      sums.fc += std::sqrt(f2);
    }
    ++sums.nc;
  }

  /// A pair that no longer touches: history and j side cleared (written only on this change,
  /// which keeps far pairs' cache lines clean).
  void release(Entry<Dim>& e) {
    e.h.touching = 0;
    e.h.sliding = 0;
    list.jside[static_cast<std::size_t>(e.slot)] = JSide<Dim>{};
  }

  /// Adds the touching pairs of the lanes of T to the sums: forces fq on j, branches l. Each
  /// sum takes the lanes in order, as add_pair_sums one pair after the other.
  template <bool Diag, class T>
  DEM_INLINE static void add_lane_sums(Sums<Diag>& sums, const T* fq, const T* l) {
    constexpr std::size_t W = lanes::kLanes<T>;
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c) {
        const T p = fq[a] * l[c];
        double s = sums.sig[a][c];
        for (std::size_t u = 0; u < W; ++u) s += lanes::lane(p, u);
        sums.sig[a][c] = s;
      }
    if constexpr (Diag) {
      T f2 = fq[0] * fq[0];
      for (int d = 1; d < Dim; ++d) f2 += fq[d] * fq[d];
      const T fm = lanes::sqrt(f2);
      for (std::size_t u = 0; u < W; ++u) sums.fc += lanes::lane(fm, u);
    }
    sums.nc += W;
  }

  /// The cell's velocity gradient L, each coefficient in all lanes of a T.
  template <class T>
  struct Gradient {
    T c[3][3];
    explicit Gradient(const M& L) {
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) c[a][b] = lanes::splat(L(a, b), T{});
    }
  };

  /// Evaluates and applies the queued pairs [0, count), several side by side (lanes.hpp).
  template <bool Diag>
  void apply_queue(const Queue& qu, std::size_t count, const M& L, Sums<Diag>& sums) {
    std::size_t q = 0;
#if DEM_HAVE_PACK
    constexpr std::size_t W = lanes::kLanes<lanes::Pack>;
    if (q + W <= count) {
      const Gradient<lanes::Pack> Lp(L);
      for (; q + W <= count; q += W) apply_lanes<Diag, lanes::Pack>(qu, q, Lp, sums);
    }
#endif
    if (q < count) {
      const Gradient<double> Ld(L);
      for (; q < count; ++q) apply_lanes<Diag, double>(qu, q, Ld, sums);
    }
  }

  /// The queued pairs q, q + 1, ... (3D, one per lane of T): gathers their state, evaluates
  /// the law and applies the results lane by lane, in order: history, j side, i's force and
  /// torque, stress and counts.
  template <bool Diag, class T>
  DEM_INLINE void apply_lanes(const Queue& qu, std::size_t q, const Gradient<T>& L,
                              Sums<Diag>& sums) {
    static_assert(Dim == 3, "pairs side by side in 3D only");
    constexpr std::size_t W = lanes::kLanes<T>;
    Entry<Dim>* ent = list.entries.data();
    const V* vs = v.data();
    const R* ws = w.data();
    const double* rad_ = rad.data();
    std::size_t ii[W], jj[W];
    Entry<Dim>* ee[W];
    for (std::size_t u = 0; u < W; ++u) {
      ee[u] = &ent[static_cast<std::size_t>(qu.k[q + u])];
      ii[u] = static_cast<std::size_t>(qu.i[q + u]);
      jj[u] = static_cast<std::size_t>(ee[u]->j);
    }
    auto gather = [](auto get) { return lanes::gather<T>(get); };
    PairIn<T> in;
    for (int d = 0; d < 3; ++d) in.l[d] = lanes::load<T>(qu.l[d] + q);
    in.r = lanes::sqrt(lanes::load<T>(qu.r2 + q));
    for (int d = 0; d < 3; ++d) {
      const T Ll = (L.c[d][0] * in.l[0] + L.c[d][1] * in.l[1]) + L.c[d][2] * in.l[2];
      in.dv[d] = gather([&](std::size_t u) { return vs[jj[u]](d) - vs[ii[u]](d); }) + Ll;
      in.n_old[d] = gather([&](std::size_t u) { return ee[u]->h.n_old(d); });
      in.wi[d] = gather([&](std::size_t u) { return ws[ii[u]](d); });
      in.wj[d] = gather([&](std::size_t u) { return ws[jj[u]](d); });
      in.xi[d] = gather([&](std::size_t u) { return ee[u]->h.xi(d); });
    }
    in.ri = gather([&](std::size_t u) { return rad_[ii[u]]; });
    in.rj = gather([&](std::size_t u) { return rad_[jj[u]]; });
    in.meff = gather([&](std::size_t u) { return ee[u]->meff; });
    // the law reads touching != 0 only: the int converted is the same test
    in.touching = gather([&](std::size_t u) { return static_cast<double>(ee[u]->h.touching); });
    PairOut<T> o;
    const ContactLaw lw = law;
    contact_lanes<T>(in, lw, dt, o);
    JSide<Dim>* const js_ = list.jside.data();
    V* const fs = f.data();
    R* const ts = t.data();
    const unsigned sliding = lanes::nonzero_bits(o.sliding);
    for (std::size_t u = 0; u < W; ++u) {  // apply, in entry order
      Entry<Dim>& e = *ee[u];
      JSide<Dim>& js = js_[static_cast<std::size_t>(e.slot)];
      V& fi = fs[ii[u]];
      R& ti = ts[ii[u]];
      lanes::put3(js.f.data(), o.f, u);
      lanes::sub3(fi.data(), o.f, u);
      lanes::put3(js.t.data(), o.tj, u);
      lanes::add3(ti.data(), o.ti, u);
      lanes::put3(e.h.n_old.data(), o.n, u);
      lanes::put3(e.h.xi.data(), o.xi, u);
      e.h.touching = 1;
      e.h.sliding = static_cast<std::int32_t>((sliding >> u) & 1u);
    }
    add_lane_sums(sums, o.f, in.l);
  }
};

}  // namespace dem

#pragma once
/// @file batch_measures.hpp
/// @brief `batch::measures`: several batched measures in one pass over the contact list (one
/// gather of the particle arrays and one pair of square roots per block of contacts), each output
/// optional, plus n and the robust tangent basis of every contact. Each output is bitwise what
/// its own batched kernel (batch.hpp), and so the per-contact path, gives.

#include <Eigen/Core>
#include <cstddef>
#include <type_traits>

#include "detail/batch_kernels.hpp"
#include "detail/batch_runner.hpp"
#include "detail/batch_simd.hpp"
#include "batch_views.hpp"
#include "config.hpp"
#include "modes.hpp"
#include "detail/sphere_kernels.hpp"
#include "spheres.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {
/// 2D has no twist: `Outputs<S, 2>::twist` is this empty type, so that nothing can be assigned.
struct NoTwistIn2D {};

/// n of every contact (the unit centre line, out of p): W = D.
struct NormalKernel {
  static constexpr bool needs_basis = false;
  template <int D>
  static constexpr int width = D;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>&,
                                     const SphereBasis<S, D>&, S* y) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) y[i] = g.n[i];
  }
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>&, S* y) {
    put<S, D>(y, c.n());
    return Status::ok;
  }
};

/// The robust basis `tangent_basis(c)` (theory §6.1): t1, then t2 in 3D: W = D(D−1).
struct BasisKernel {
  static constexpr bool needs_basis = true;
  template <int D>
  static constexpr int width = D * (D - 1);
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>&, const MotionArrays<S, D>&,
                                     const SphereBasis<S, D>& b, S* y) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) {
      y[i] = b.t1[i];
      if constexpr (D == 3) y[D + i] = b.t2[i];
    }
  }
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>&, S* y) {
    const TangentBasis<S, D> t = tangent_basis(c);
    for (int j = 0; j < D - 1; ++j) put<S, D>(y + D * j, t.matrix.col(j));
    return Status::ok;
  }
};
}  // namespace detail

namespace batch {

/// @brief The outputs of `batch::measures`, each an optional W × count array (W values per
/// contact): assign a writable `Eigen::Map` (AoS `Map<Matrix<S, W, Dynamic>>` or SoA
/// `Map<Matrix<S, W, Dynamic, RowMajor>>`) or an `ArraySpan`; the ones left empty are not computed.
/// Each output holds exactly what the batched function of the same name writes.
template <class S, int D>
struct Outputs {
  static constexpr int R = rot_dim(D);
  ArraySpan<S, D> normal;                 ///< n, out of p (W = D)
  ArraySpan<S, D*(D - 1)> basis;          ///< t1, then t2 (3D), of `tangent_basis(n)`: W = 6 (3D), 2 (2D)
  ArraySpan<S, motion_dim(D)> modes;      ///< `decompose`'s y on that basis, with `options` (W = 12, 6)
  DecompositionOptions options{};         ///< the coordinates of `modes`
  ArraySpan<S, D> deformation;            ///< du^def (eq. 1)
  ArraySpan<S, 1> normal_deformation;     ///< n·du^def
  ArraySpan<S, D> tangential_deformation; ///< sliding P du^def
  ArraySpan<S, R> relative_rotation;      ///< dθ^rel (eq. 2), W = 3 (3D), 1 (2D)
  ArraySpan<S, D> rolling_type1_cross_n;  ///< dθ^rel × n (eq. 5)
  std::conditional_t<D == 3, ArraySpan<S, 1>, detail::NoTwistIn2D> twist;  ///< dθ^rel·n (eq. 6), 3D only
  ArraySpan<S, D> rolling_type3;          ///< Type 3 (eq. 11)
  ArraySpan<S, D> rolling_type2_vector;   ///< Type 2 vector (eqs. 8–10)
  ArraySpan<S, 2 * D> contact_travel;     ///< [dr_p; dr_q] (theory §3.6)
  ArraySpan<S, D + R> rigid_coordinates;  ///< Option C [dw_c; dΩ] (theory §5)
};

}  // namespace batch

namespace detail {

/// One pass of `batch::measures`: per block, gather, square roots, geometry and basis once (kept
/// one array per member), then one vectorisable loop per requested output (the same compute as
/// its own kernel), its failed lanes redone by the per-contact path, and its scatter; the block
/// once per vector path (batch_simd.hpp), everything in it inlined.
template <class S, int D, class I>
struct MeasuresRunner {
  using Ops = BlockOps<S, D, I>;
  using Out = batch::Outputs<S, D>;
  static constexpr std::size_t uD = D, uB = kBatchBlock;

  /// The geometry and basis of a block's lanes, one array per member (`SphereGeometry`,
  /// `SphereBasis`) that the input block does not hold already (x_p, x_q, the radii, ℓ), and
  /// whether the lane's contact passes the cheap checks (`BlockOps::lane_geometry_ok`).
  struct alignas(64) GeometryBlock {
    alignas(64) S n[uD][uB];
    alignas(64) S r_p[uD][uB];
    alignas(64) S r_q[uD][uB];
    alignas(64) S t1[uD][uB];
    alignas(64) S t2[uD][uB];
    alignas(64) S reff[uB];
    alignas(64) S coupling[uB];
    alignas(64) unsigned char ok[uB];
  };
  template <bool Basis>
  static ROLLKIN_INLINE void store(GeometryBlock& gb, std::ptrdiff_t b, const SphereGeometry<S, D>& g,
                                   const SphereBasis<S, D>& t) {
    for (std::size_t i = 0; i < uD; ++i) {
      gb.n[i][b] = g.n[i], gb.r_p[i][b] = g.r_p[i], gb.r_q[i][b] = g.r_q[i];
      if constexpr (Basis) gb.t1[i][b] = t.t1[i], gb.t2[i][b] = t.t2[i];
    }
    gb.reff[b] = g.reff, gb.coupling[b] = g.coupling;
    gb.ok[b] = static_cast<unsigned char>(Ops::lane_geometry_ok(g));
  }
  /// Every lane's geometry (and, with Basis, its basis) from the input block into gb.
  template <bool Basis>
  static ROLLKIN_INLINE void store_lanes(const InputBlock<S, D>& bl, std::ptrdiff_t nb, GeometryBlock& gb) {
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      SphereGeometry<S, D> g;
      MotionArrays<S, D> m;
      SphereBasis<S, D> t;
      Ops::lane(bl, b, Basis, g, m, t);
      store<Basis>(gb, b, g, t);
    }
  }
  /// Lane b's geometry (`sphere_geometry`'s members) and, with Basis, its basis, from both blocks.
  template <bool Basis>
  static ROLLKIN_INLINE void load(const InputBlock<S, D>& bl, const GeometryBlock& gb, std::ptrdiff_t b,
                                  const Arr<S, D>& xp, const Arr<S, D>& xq, SphereGeometry<S, D>& g,
                                  SphereBasis<S, D>& t) {
    g.x_p = xp, g.x_q = xq;
    for (std::size_t i = 0; i < uD; ++i) {
      g.n[i] = gb.n[i][b], g.r_p[i] = gb.r_p[i][b], g.r_q[i] = gb.r_q[i][b];
      if constexpr (Basis) t.t1[i] = gb.t1[i][b], t.t2[i] = gb.t2[i][b];
    }
    g.rho_p = bl.rp[b], g.rho_q = bl.rq[b], g.ell = bl.ell[b], g.reff = gb.reff[b], g.coupling = gb.coupling[b];
  }

  /// One output of a block: Kernel's compute on every lane (BatchRunner::compute on the stored
  /// geometry), its failed lanes redone by the per-contact path, into the block's value arrays
  /// and then scattered; an SoA output (one row per value, `item_stride` 1) is written in place
  /// instead, at its rows' k0 ... k0 + nb, with no copy through the block's arrays.
  template <class Kernel, SimdPath P>
  static ROLLKIN_INLINE void output(const InputBlock<S, D>& bl, const GeometryBlock& gb,
                     const ArraySpan<S, Kernel::template width<D>>& out, Status* st, std::ptrdiff_t k0,
                     std::ptrdiff_t nb, SimdTag<P> path) {
    constexpr int W = Kernel::template width<D>;
    if (!out) return;
    alignas(64) typename Ops::template Values<W> v;
    const bool in_place = out.item_stride == 1;
    S* rows[static_cast<std::size_t>(W)];
    for (int w = 0; w < W; ++w) rows[w] = in_place ? out.data + k0 + w * out.component_stride : v[w];
    unsigned char bad[uB];
    unsigned char any_bad = 0;
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      SphereGeometry<S, D> g;
      SphereBasis<S, D> t{};
      MotionArrays<S, D> m;
      Arr<S, D> xp, xq;
      Ops::lane_inputs(bl, b, xp, xq, m);
      load<Kernel::needs_basis>(bl, gb, b, xp, xq, g, t);
      S y[static_cast<std::size_t>(W)];
      Kernel::compute(g, m, t, y);
      const bool ok = bool(gb.ok[b]) & sum_finite(y, W);  // Ops::lane_ok, its geometry part stored
      for (int w = 0; w < W; ++w) rows[w][b] = y[w];
      bad[b] = static_cast<unsigned char>(!ok);
      any_bad |= bad[b];
    }
    if (any_bad) {
      for (std::ptrdiff_t b = 0; b < nb; ++b) {
        if (!bad[b]) continue;
        S y[static_cast<std::size_t>(W)];
        const Status s = Ops::template reference<Kernel>(bl, b, y);
        for (int w = 0; w < W; ++w) rows[w][b] = y[w];
        if (st[b] == Status::ok) st[b] = s;
      }
    }
    if (!in_place) Ops::template scatter<W>(v, out, k0, nb, path);
  }

  /// The modes output for run-time options (no lambda: GCC would keep it out of line, compiled
  /// for the generic target).
  template <SimdPath P>
  static ROLLKIN_INLINE void modes(const InputBlock<S, D>& bl, const GeometryBlock& gb, const Out& o, Status* st,
                                   std::ptrdiff_t k0, std::ptrdiff_t nb, SimdTag<P> path) {
    using RC = RollingCoordinates;
    using GC = RigidCoordinates;
    if (o.options.rolling == RC::type1) {
      if (o.options.rigid == GC::branch)
        output<DecomposeKernel<RC::type1, GC::branch>>(bl, gb, o.modes, st, k0, nb, path);
      else
        output<DecomposeKernel<RC::type1, GC::contact_mean>>(bl, gb, o.modes, st, k0, nb, path);
    } else if (o.options.rigid == GC::branch) {
      output<DecomposeKernel<RC::type3, GC::branch>>(bl, gb, o.modes, st, k0, nb, path);
    } else {
      output<DecomposeKernel<RC::type3, GC::contact_mean>>(bl, gb, o.modes, st, k0, nb, path);
    }
  }

  /// `BlockOps::prefetch_output` of every requested output (it acts on packed AoS ones only), as
  /// batch.hpp's kernels do (no lambda, as in `modes`).
  template <int W>
  static ROLLKIN_INLINE void prefetch(const ArraySpan<S, W>& out, std::ptrdiff_t k0, std::ptrdiff_t nb) {
    if (out) Ops::template prefetch_output<W>(out, k0, nb);
  }
  static ROLLKIN_INLINE void prefetch_outputs(const Out& o, std::ptrdiff_t k0, std::ptrdiff_t nb) {
    prefetch(o.normal, k0, nb), prefetch(o.basis, k0, nb), prefetch(o.modes, k0, nb);
    prefetch(o.deformation, k0, nb), prefetch(o.normal_deformation, k0, nb);
    prefetch(o.tangential_deformation, k0, nb), prefetch(o.relative_rotation, k0, nb);
    prefetch(o.rolling_type1_cross_n, k0, nb);
    if constexpr (D == 3) prefetch(o.twist, k0, nb);
    prefetch(o.rolling_type3, k0, nb), prefetch(o.rolling_type2_vector, k0, nb);
    prefetch(o.contact_travel, k0, nb), prefetch(o.rigid_coordinates, k0, nb);
  }

  template <SimdPath P>
  static ROLLKIN_INLINE void block_on(const SphereBatch<S, D, I>& in, const Out& o, Status* status, std::ptrdiff_t k0,
                                      std::ptrdiff_t nb, SimdTag<P> path) {
    InputBlock<S, D> bl;
    prefetch_outputs(o, k0, nb);
    Ops::gather_rows(in, k0, nb, bl, path);
    const bool basis = bool(o.basis) || bool(o.modes);
    Ops::block_roots(nb, bl, basis, path);
    GeometryBlock gb;
    if (basis)
      store_lanes<true>(bl, nb, gb);
    else
      store_lanes<false>(bl, nb, gb);
    Status st[static_cast<std::size_t>(kBatchBlock)];
    for (std::ptrdiff_t b = 0; b < nb; ++b) st[b] = Status::ok;
    output<NormalKernel>(bl, gb, o.normal, st, k0, nb, path);
    output<BasisKernel>(bl, gb, o.basis, st, k0, nb, path);
    if (o.modes) modes(bl, gb, o, st, k0, nb, path);
    output<DeformationKernel>(bl, gb, o.deformation, st, k0, nb, path);
    output<NormalDeformationKernel>(bl, gb, o.normal_deformation, st, k0, nb, path);
    output<TangentialDeformationKernel>(bl, gb, o.tangential_deformation, st, k0, nb, path);
    output<RelativeRotationKernel>(bl, gb, o.relative_rotation, st, k0, nb, path);
    output<Type1CrossNKernel>(bl, gb, o.rolling_type1_cross_n, st, k0, nb, path);
    if constexpr (D == 3) output<TwistKernel>(bl, gb, o.twist, st, k0, nb, path);
    output<Type3Kernel>(bl, gb, o.rolling_type3, st, k0, nb, path);
    output<Type2Kernel>(bl, gb, o.rolling_type2_vector, st, k0, nb, path);
    output<TravelKernel>(bl, gb, o.contact_travel, st, k0, nb, path);
    output<RigidKernel>(bl, gb, o.rigid_coordinates, st, k0, nb, path);
    if (status)
      for (std::ptrdiff_t b = 0; b < nb; ++b) status[k0 + b] = st[b];
  }
  /// One block on each vector path: block_on compiled for that path's unit (batch_simd.hpp).
  static void block(const SphereBatch<S, D, I>& in, const Out& o, Status* status, std::ptrdiff_t k0, std::ptrdiff_t nb,
                    SimdTag<SimdPath::generic> path) {
    block_on(in, o, status, k0, nb, path);
  }
#if ROLLKIN_SIMD_DISPATCH
  ROLLKIN_TARGET_AVX2 static void block(const SphereBatch<S, D, I>& in, const Out& o, Status* status,
                                        std::ptrdiff_t k0, std::ptrdiff_t nb, SimdTag<SimdPath::avx2> path) {
    block_on(in, o, status, k0, nb, path);
  }
  ROLLKIN_TARGET_AVX512 static void block(const SphereBatch<S, D, I>& in, const Out& o, Status* status,
                                          std::ptrdiff_t k0, std::ptrdiff_t nb, SimdTag<SimdPath::avx512> path) {
    block_on(in, o, status, k0, nb, path);
  }
#endif
};

}  // namespace detail

namespace batch {

/// @brief The requested outputs of every contact in one pass (see `Outputs`): each bitwise what
/// its own batched function gives (and so the per-contact path; on a failed status its value is
/// that function's fallback, 0), with n and the robust basis alongside. `status[k]` (if not null):
/// the first status other than `ok` among the requested outputs, in the order of `Outputs`
/// (the contact's own status first: an invalid contact fails every output alike).
template <class S, int D, class I>
void measures(const SphereBatch<S, D, I>& in, const Outputs<S, D>& out, Status* status = nullptr,
              const Execution& ex = {}) {
  using Run = detail::MeasuresRunner<S, D, I>;
  detail::on_simd_path(ex, [&](auto path) {
    detail::BlockOps<S, D, I>::for_blocks(in.count, ex, [&](std::ptrdiff_t k0, std::ptrdiff_t nb) {
      Run::block(in, out, status, k0, nb, path);
    });
  });
}

}  // namespace batch

ROLLKIN_END_NAMESPACE

#pragma once
/// @file batch_kernels.hpp
/// @brief Internal (`detail`): the block runner of the batched kernels (gather a block of 64
/// contacts, compute it in vectorisable branch-free loops, redo failed lanes with the
/// per-contact checked path, scatter; OpenMP over blocks) and one kernel per batched measure.
/// The public functions are in batch.hpp.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "batch_views.hpp"
#include "config.hpp"
#include "modes.hpp"
#include "motion.hpp"
#include "sphere_kernels.hpp"
#include "spheres.hpp"
#include "status.hpp"
#include "types.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

ROLLKIN_BEGIN_NAMESPACE


namespace detail {

/// Runs Kernel over the batch: per block, gather (scalar), compute (vectorisable, no branch),
/// scatter; contacts whose cheap checks fail are redone by the per-contact checked path.
template <class Kernel, class S, int D, class I>
struct BatchRunner {
  static constexpr int W = Kernel::template width<D>;
  static constexpr int R = rot_dim(D);
  static constexpr std::ptrdiff_t B = kBatchBlock;

  static constexpr std::size_t uD = D, uR = R, uW = W, uB = B;
  struct Block {
    S xp[uD][uB], xq[uD][uB], vp[uD][uB], vq[uD][uB], wp[uR][uB], wq[uR][uB], rp[uB], rq[uB];
    S out[uW][uB];
    unsigned char bad[uB];
  };

  static ROLLKIN_INLINE void gather(const SphereBatch<S, D, I>& in, std::ptrdiff_t k0, std::ptrdiff_t nb, Block& bl) {
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      const std::ptrdiff_t k = k0 + b;
      const auto p = static_cast<std::ptrdiff_t>(in.p(0, k)), q = static_cast<std::ptrdiff_t>(in.q(0, k));
      for (int c = 0; c < D; ++c) {
        bl.xp[c][b] = in.x(c, p);
        bl.xq[c][b] = in.x(c, q);
        bl.vp[c][b] = in.v(c, p);
        bl.vq[c][b] = in.v(c, q);
      }
      for (int c = 0; c < R; ++c) {
        bl.wp[c][b] = in.omega(c, p);
        bl.wq[c][b] = in.omega(c, q);
      }
      bl.rp[b] = in.radius(0, p);
      bl.rq[b] = in.radius(0, q);
    }
    if (in.shift_x)
      for (std::ptrdiff_t b = 0; b < nb; ++b)
        for (int c = 0; c < D; ++c) bl.xq[c][b] += in.shift_x(c, k0 + b);
    if (in.shift_v)
      for (std::ptrdiff_t b = 0; b < nb; ++b)
        for (int c = 0; c < D; ++c) bl.vq[c][b] += in.shift_v(c, k0 + b);
  }

  static ROLLKIN_INLINE void lane_inputs(const Block& bl, std::ptrdiff_t b, Arr<S, D>& xp, Arr<S, D>& xq,
                                         MotionArrays<S, D>& m) {
    for (std::size_t c = 0; c < static_cast<std::size_t>(D); ++c) {
      xp[c] = bl.xp[c][b];
      xq[c] = bl.xq[c][b];
      m.du_p[c] = bl.vp[c][b];
      m.du_q[c] = bl.vq[c][b];
    }
    for (std::size_t c = 0; c < static_cast<std::size_t>(R); ++c) {
      m.dth_p[c] = bl.wp[c][b];
      m.dth_q[c] = bl.wq[c][b];
    }
  }

  /// Square roots of a block at once, bitwise std::sqrt (correctly rounded). Double: Eigen's
  /// packet sqrt (sqrtpd). Other types: std::sqrt per lane (Eigen's float packet sqrt is an
  /// approximation under its default EIGEN_FAST_MATH, so not bitwise std::sqrt).
  static ROLLKIN_INLINE void sqrt_block(S* a, std::ptrdiff_t nb) {
    if constexpr (std::is_same_v<S, double>) {
      Eigen::Map<Eigen::Array<S, Eigen::Dynamic, 1>> v(a, nb);
      v = v.sqrt();
    } else {
      using std::sqrt;
      for (std::ptrdiff_t b = 0; b < nb; ++b) a[b] = sqrt(a[b]);
    }
  }

  static ROLLKIN_INLINE void compute(std::ptrdiff_t nb, Block& bl) {
    const S tol = S(Tolerance<S>::coincident());
    S ell[uB], norm[uB];
    // Three vectorisable passes around the two square roots of the per-contact path (ℓ and the
    // basis norm): each pass repeats the cheap arithmetic before it rather than storing it.
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      Arr<S, D> xp, xq;
      MotionArrays<S, D> m;
      lane_inputs(bl, b, xp, xq, m);
      ell[b] = centre_distance2<S, D>(xp, xq);
    }
    sqrt_block(ell, nb);
    if constexpr (Kernel::needs_basis && D == 3) {
      for (std::ptrdiff_t b = 0; b < nb; ++b) {
        Arr<S, D> xp, xq;
        MotionArrays<S, D> m;
        lane_inputs(bl, b, xp, xq, m);
        const SphereGeometry<S, D> g = sphere_geometry<S, D>(xp, xq, bl.rp[b], bl.rq[b], ell[b]);
        norm[b] = basis_seed<S, D>(g.n).tt;
      }
      sqrt_block(norm, nb);
    }
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      Arr<S, D> xp, xq;
      MotionArrays<S, D> m;
      lane_inputs(bl, b, xp, xq, m);
      const S rp = bl.rp[b], rq = bl.rq[b];
      const SphereGeometry<S, D> g = sphere_geometry<S, D>(xp, xq, rp, rq, ell[b]);
      SphereBasis<S, D> basis{};
      if constexpr (Kernel::needs_basis)
        basis = basis_from_seed<S, D>(g.n, basis_seed<S, D>(g.n), D == 3 ? norm[b] : S(1));
      S y[uW];
      Kernel::compute(g, m, basis, y);
      const S gs = g.reff + g.coupling;
      const bool ok = (rp > S(0)) & (rq > S(0)) & (g.ell > tol * (rp + rq)) & ((gs - gs) == S(0)) &
                      sum_finite(y, W);
      for (int w = 0; w < W; ++w) bl.out[w][b] = y[w];
      bl.bad[b] = static_cast<unsigned char>(!ok);
    }
  }

  /// The per-contact checked path (make_sphere_contact, then the measure) for one lane.
  static Status reference(const Block& bl, std::ptrdiff_t b, S* y) {
    Arr<S, D> xp, xq;
    MotionArrays<S, D> ma;
    lane_inputs(bl, b, xp, xq, ma);
    const Checked<SphereContact<S, D>> c = make_sphere_contact<S, D>(xp, xq, bl.rp[b], bl.rq[b], nullptr);
    if (!c.ok()) {
      for (int w = 0; w < W; ++w) y[w] = S(0);
      return c.status();
    }
    PairMotion<S, D> m;
    m.du_p = to_vec<S, D>(ma.du_p);
    m.du_q = to_vec<S, D>(ma.du_q);
    m.dth_p = to_vec<S, R>(ma.dth_p);
    m.dth_q = to_vec<S, R>(ma.dth_q);
    return Kernel::reference(c.value_or_fallback(), m, y);
  }

  static void block(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status,
                    std::ptrdiff_t k0, std::ptrdiff_t nb) {
    Block bl;
    gather(in, k0, nb, bl);
    compute(nb, bl);
    for (std::ptrdiff_t b = 0; b < nb; ++b) {
      Status s = Status::ok;
      if (bl.bad[b]) {
        S y[uW];
        s = reference(bl, b, y);
        for (int w = 0; w < W; ++w) bl.out[w][b] = y[w];
      }
      if (status) status[k0 + b] = s;
    }
    for (std::ptrdiff_t b = 0; b < nb; ++b)
      for (int w = 0; w < W; ++w) out(w, k0 + b) = bl.out[w][b];
  }

  static void run(const SphereBatch<S, D, I>& in, const ArraySpan<S, W>& out, Status* status,
                  const Execution& ex) {
    const std::ptrdiff_t n = in.count;
    const std::ptrdiff_t nblocks = (n + B - 1) / B;
#ifdef _OPENMP
    if (ex.threads != 1 && nblocks > 1) {
      const int nt = ex.threads > 0 ? ex.threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(nt)
      for (std::ptrdiff_t i = 0; i < nblocks; ++i) block(in, out, status, i * B, std::min(B, n - i * B));
      return;
    }
#else
    (void)ex;
#endif
    for (std::ptrdiff_t i = 0; i < nblocks; ++i) block(in, out, status, i * B, std::min(B, n - i * B));
  }
};

/// For the measures without a status of their own: the status of make_motion, then of the result.
template <class S, int D>
ROLLKIN_INLINE Status unchecked_measure_status(const PairMotion<S, D>& m) {
  return m.finite() ? Status::ok : Status::non_finite_input;
}

template <class S, int N, class V>
ROLLKIN_INLINE void put(S* y, const V& v) {
  for (int i = 0; i < N; ++i) y[i] = v(i);
}

/// One kernel per batched measure: width, the vectorised compute, and the per-contact reference.
template <RollingCoordinates Ro, RigidCoordinates Ri>
struct DecomposeKernel {
  static constexpr bool needs_basis = true;
  template <int D>
  static constexpr int width = motion_dim(D);
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>& b, S* y) {
    sphere_decompose<Ro, Ri>(g, m, b, y);
  }
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    const auto r = rollkin::decompose(c, m, DecompositionOptions{Ro, Ri});
    put<S, motion_dim(D)>(y, r.value_or_fallback().y);
    return r.status();
  }
};

/// Kernels of the measures that return a plain value per contact (no status of their own): the
/// batch reports non_finite_input (value 0) for a non-finite motion and non_finite_result (0) for
/// an overflow, as the checked measures do. Derived provides width<D>, compute and value.
template <class Derived>
struct PlainKernel {
  static constexpr bool needs_basis = false;
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    constexpr int W = Derived::template width<D>;
    if (!m.finite()) {
      for (int i = 0; i < W; ++i) y[i] = S(0);
      return Status::non_finite_input;
    }
    Derived::value(c, m, y);
    return finish_checked(m, y, W, Status::ok);
  }
};

struct DeformationKernel : PlainKernel<DeformationKernel> {
  template <int D>
  static constexpr int width = D;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    const SphereCore<S, D> k = sphere_core(g, m);
    for (int i = 0; i < D; ++i) y[i] = k.d[static_cast<std::size_t>(i)];
  }
  template <class S, int D>
  static void value(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    put<S, D>(y, rollkin::deformation(c, m));
  }
};

struct NormalDeformationKernel : PlainKernel<NormalDeformationKernel> {
  template <int D>
  static constexpr int width = 1;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    y[0] = dot<S, D>(g.n, sphere_core(g, m).d);
  }
  template <class S, int D>
  static void value(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    y[0] = rollkin::normal_deformation(c, m);
  }
};

struct TangentialDeformationKernel : PlainKernel<TangentialDeformationKernel> {
  template <int D>
  static constexpr int width = D;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    const SphereCore<S, D> k = sphere_core(g, m);
    const Arr<S, D> t = tangential<S, D>(g.n, k.d, dot<S, D>(g.n, k.d));
    for (int i = 0; i < D; ++i) y[i] = t[static_cast<std::size_t>(i)];
  }
  template <class S, int D>
  static void value(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    put<S, D>(y, rollkin::tangential_deformation(c, m));
  }
};

struct RelativeRotationKernel : PlainKernel<RelativeRotationKernel> {
  template <int D>
  static constexpr int width = rot_dim(D);
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    (void)g;
    for (std::size_t i = 0; i < static_cast<std::size_t>(rot_dim(D)); ++i) y[i] = m.dth_q[i] - m.dth_p[i];
  }
  template <class S, int D>
  static void value(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    put<S, rot_dim(D)>(y, rollkin::relative_rotation(c, m));
  }
};

struct Type1CrossNKernel : PlainKernel<Type1CrossNKernel> {
  template <int D>
  static constexpr int width = D;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    Arr<S, rot_dim(D)> w;
    for (std::size_t i = 0; i < static_cast<std::size_t>(rot_dim(D)); ++i) w[i] = m.dth_q[i] - m.dth_p[i];
    const Arr<S, D> u = cross_rv<S, D>(w, g.n);
    for (int i = 0; i < D; ++i) y[i] = u[static_cast<std::size_t>(i)];
  }
  template <class S, int D>
  static void value(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    put<S, D>(y, rollkin::rolling_type1_cross_n(c, m));
  }
};

struct TwistKernel : PlainKernel<TwistKernel> {
  template <int D>
  static constexpr int width = 1;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    static_assert(D == 3, "rollkin::batch::twist: there is no twist mode in 2D");
    Arr<S, 3> w;
    for (std::size_t i = 0; i < 3; ++i) w[i] = m.dth_q[i] - m.dth_p[i];
    y[0] = dot<S, 3>(w, g.n);
  }
  template <class S, int D>
  static void value(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    y[0] = rollkin::twist(c, m);
  }
};

struct RigidKernel : PlainKernel<RigidKernel> {
  template <int D>
  static constexpr int width = D + rot_dim(D);
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    using M = Modes<S, D>;
    S all[static_cast<std::size_t>(M::size)];
    sphere_decompose<RollingCoordinates::type1, RigidCoordinates::contact_mean>(g, m, SphereBasis<S, D>{}, all);
    for (int i = 0; i < D + rot_dim(D); ++i) y[i] = all[M::i_translation + i];
  }
  template <class S, int D>
  static void value(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    const RigidMotion<S, D> r = rollkin::rigid_coordinates(c, m);
    put<S, D>(y, r.dw_c);
    put<S, rot_dim(D)>(y + D, r.dOmega);
  }
};

/// Kernels of the checked measures: the reference returns the measure's own status.
struct Type3Kernel {
  static constexpr bool needs_basis = false;
  template <int D>
  static constexpr int width = D;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    const SphereCore<S, D> k = sphere_core(g, m);
    const Arr<S, D> u = sphere_type3(g, k, dot<S, D>(g.n, k.d));
    for (int i = 0; i < D; ++i) y[i] = u[static_cast<std::size_t>(i)];
  }
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    const auto r = rollkin::rolling_type3(c, m);
    put<S, D>(y, r.value_or_fallback());
    return r.status();
  }
};

struct Type2Kernel {
  static constexpr bool needs_basis = false;
  template <int D>
  static constexpr int width = D;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    const SphereCore<S, D> k = sphere_core(g, m);
    const Arr<S, D> v = sphere_type2(g, k, dot<S, D>(g.n, k.d));
    for (int i = 0; i < D; ++i) y[i] = v[static_cast<std::size_t>(i)];
  }
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    const auto r = rollkin::rolling_type2_vector(c, m);
    put<S, D>(y, r.value_or_fallback());
    return r.status();
  }
};

struct TravelKernel {
  static constexpr bool needs_basis = false;
  template <int D>
  static constexpr int width = 2 * D;
  template <class S, int D>
  static ROLLKIN_INLINE void compute(const SphereGeometry<S, D>& g, const MotionArrays<S, D>& m,
                                     const SphereBasis<S, D>&, S* y) {
    const SphereCore<S, D> k = sphere_core(g, m);
    const Arr<S, D> u = sphere_type3(g, k, dot<S, D>(g.n, k.d));
    for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) {
      y[i] = u[i] + S(0.5) * k.d[i];
      y[D + i] = u[i] - S(0.5) * k.d[i];
    }
  }
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    const auto r = rollkin::contact_travel(c, m);
    put<S, D>(y, r.value_or_fallback().dr_p);
    put<S, D>(y + D, r.value_or_fallback().dr_q);
    return r.status();
  }
};

template <class Kernel, class S, int D, class I, class Out>
void run_kernel(const SphereBatch<S, D, I>& in, Out&& out, Status* status, const Execution& ex) {
  constexpr int W = Kernel::template width<D>;
  BatchRunner<Kernel, S, D, I>::run(in, array_span<W>(std::forward<Out>(out)), status, ex);
}

}  // namespace detail

ROLLKIN_END_NAMESPACE

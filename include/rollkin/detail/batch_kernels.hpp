#pragma once
/// @file detail/batch_kernels.hpp
/// @brief Internal (`detail`): one kernel per batched measure (its width, its vectorisable
/// compute on the per-component arithmetic of sphere_kernels.hpp, and its per-contact checked
/// reference), run by batch_runner.hpp's BatchRunner. The public functions are in batch.hpp.

#include <Eigen/Core>
#include <cstddef>

#include "../config.hpp"
#include "../modes.hpp"
#include "../motion.hpp"
#include "sphere_kernels.hpp"
#include "../spheres.hpp"
#include "../status.hpp"
#include "../types.hpp"


ROLLKIN_BEGIN_NAMESPACE


namespace detail {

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
    sphere_travel(u, k, y);
  }
  template <class S, int D>
  static Status reference(const SphereContact<S, D>& c, const PairMotion<S, D>& m, S* y) {
    const auto r = rollkin::contact_travel(c, m);
    put<S, D>(y, r.value_or_fallback().dr_p);
    put<S, D>(y + D, r.value_or_fallback().dr_q);
    return r.status();
  }
};

}  // namespace detail

ROLLKIN_END_NAMESPACE

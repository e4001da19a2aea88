#pragma once
/// @file motion.hpp
/// @brief The incremental motion of a pair, `m = [du^p; du^q; dθ^p; dθ^q]` (theory §1).
///
/// du are the translations of the two reference points, dθ the rotation increments (in 2D a
/// scalar about e3 held in a 1-vector). Velocities work the same as increments: every measure
/// is linear in m.

#include <Eigen/Core>
#include <type_traits>

#include "config.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief Incremental (or rate) motion of a pair p, q. An aggregate: build it directly in hot
/// loops — `PairMotion<double,3>{du_p, du_q, dth_p, dth_q}` accepts `Eigen::Map`s — or with
/// `make_motion`, which also checks for NaN/Inf.
template <class Scalar_, int Dim_>
struct PairMotion {
  using Scalar = Scalar_;
  static constexpr int Dim = Dim_;
  static_assert(Dim == 2 || Dim == 3, "rollkin: Dim must be 2 (disks, planar curves) or 3");
  static constexpr int size = motion_dim(Dim);  ///< 6 in 2D, 12 in 3D
  using Vector = Eigen::Matrix<Scalar, size, 1>;

  Vec<Scalar, Dim> du_p = Vec<Scalar, Dim>::Zero();
  Vec<Scalar, Dim> du_q = Vec<Scalar, Dim>::Zero();
  Rot<Scalar, Dim> dth_p = Rot<Scalar, Dim>::Zero();
  Rot<Scalar, Dim> dth_q = Rot<Scalar, Dim>::Zero();

  /// The stacked vector [du^p; du^q; dθ^p; dθ^q] (the column order of B, W and T).
  Vector vector() const {
    Vector v;
    v << du_p, du_q, dth_p, dth_q;
    return v;
  }
  /// From a stacked vector [du^p; du^q; dθ^p; dθ^q].
  template <class Derived>
  static PairMotion from_vector(const Eigen::MatrixBase<Derived>& v) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, size);
    constexpr int R = rot_dim(Dim);
    PairMotion m;
    m.du_p = v.template segment<Dim>(0);
    m.du_q = v.template segment<Dim>(Dim);
    m.dth_p = v.template segment<R>(2 * Dim);
    m.dth_q = v.template segment<R>(2 * Dim + R);
    return m;
  }
  /// True when no component is NaN or infinite: x − x is 0 for finite x and NaN otherwise, so one
  /// sum over the four parts decides, without a branch per part (the check of every checked
  /// measure; docs/performance-history.md).
  ROLLKIN_INLINE bool finite() const {
    return (du_p - du_p).sum() + (du_q - du_q).sum() + (dth_p - dth_p).sum() +
               (dth_q - dth_q).sum() ==
           Scalar(0);
  }
};

/// @brief Builds and checks a pair motion from any Eigen vectors or `Map`s.
/// @return the motion, or zeros with `Status::non_finite_input` if any component is NaN/Inf.
template <class E1, class E2, class E3, class E4>
Checked<PairMotion<typename E1::Scalar, E1::RowsAtCompileTime>> make_motion(
    const Eigen::MatrixBase<E1>& du_p, const Eigen::MatrixBase<E2>& du_q,
    const Eigen::MatrixBase<E3>& dth_p, const Eigen::MatrixBase<E4>& dth_q) {
  using M = PairMotion<typename E1::Scalar, E1::RowsAtCompileTime>;
  M m{du_p, du_q, dth_p, dth_q};
  if (!m.finite()) return {M{}, Status::non_finite_input};
  return {m, Status::ok};
}

/// @brief 2D convenience: rotations given as plain scalars (about e3).
template <class E1, class E2, class Scalar,
          class = std::enable_if_t<!std::is_base_of_v<Eigen::EigenBase<Scalar>, Scalar>>>
Checked<PairMotion<typename E1::Scalar, 2>> make_motion(const Eigen::MatrixBase<E1>& du_p,
                                                        const Eigen::MatrixBase<E2>& du_q,
                                                        const Scalar& dth_p,
                                                        const Scalar& dth_q) {
  static_assert(E1::RowsAtCompileTime == 2, "rollkin: scalar rotations are for 2D motions");
  using S = typename E1::Scalar;
  return make_motion(du_p, du_q, Rot<S, 2>(S(dth_p)), Rot<S, 2>(S(dth_q)));
}

/// @brief The motion relabelled p ↔ q (theory §7): [du^q, du^p, dθ^q, dθ^p].
template <class S, int D>
PairMotion<S, D> swapped(const PairMotion<S, D>& m) {
  return PairMotion<S, D>{m.du_q, m.du_p, m.dth_q, m.dth_p};
}

ROLLKIN_END_NAMESPACE

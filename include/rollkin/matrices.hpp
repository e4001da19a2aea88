#pragma once
/// @file matrices.hpp
/// @brief The linear maps behind every measure (theory §2, §6), for users who assemble
/// stiffness-type operators: B (objective core), W (rigid motions), the rigid projectors P_C and
/// P_B, G (objective coordinates from the core) and T (all mode coordinates), and T⁻¹.
///
/// Column order of every 12-column (6 in 2D) matrix: m = [du^p; du^q; dθ^p; dθ^q].

#include <utility>

#include "contact.hpp"
#include "decomposition.hpp"
#include "modes.hpp"
#include "rigid.hpp"
#include "rolling_coordinates.hpp"

ROLLKIN_BEGIN_NAMESPACE

template <class S, int D>
using MotionMatrix = Eigen::Matrix<S, motion_dim(D), motion_dim(D)>;  ///< 12×12 / 6×6
template <class S, int D>
using CoreMatrix = Eigen::Matrix<S, core_dim(D), motion_dim(D)>;  ///< 6×12 / 3×6
template <class S, int D>
using RigidBasisMatrix = Eigen::Matrix<S, motion_dim(D), core_dim(D)>;  ///< 12×6 / 6×3

namespace detail {
/// Matrix of v ↦ l × v (3D: [l]×; 2D: the row (−l1, l0) giving (l × v)·e3).
template <class S, int D>
Eigen::Matrix<S, rot_dim(D), D> vec_cross_matrix(const Vec<S, D>& l) {
  Eigen::Matrix<S, rot_dim(D), D> M;
  if constexpr (D == 2) {
    M << -l(1), l(0);
  } else {
    M = cross_rot_matrix<S, D>(l);
  }
  return M;
}
}  // namespace detail

/// @brief B: `m ↦ (du^def, dθ^rel)` (theory §2); `rank B = 6` (3) and `ker B = range W`.
template <class S, int D>
CoreMatrix<S, D> core_matrix(const Contact<S, D>& c) {
  constexpr int R = rot_dim(D);
  CoreMatrix<S, D> B = CoreMatrix<S, D>::Zero();
  B.template block<D, D>(0, 0) = -Mat<S, D>::Identity();
  B.template block<D, D>(0, D) = Mat<S, D>::Identity();
  B.template block<D, R>(0, 2 * D) = -detail::rot_cross_matrix<S, D>(c.r_p());
  B.template block<D, R>(0, 2 * D + R) = detail::rot_cross_matrix<S, D>(c.r_q());
  B.template block<R, R>(D, 2 * D) = -Eigen::Matrix<S, R, R>::Identity();
  B.template block<R, R>(D, 2 * D + R) = Eigen::Matrix<S, R, R>::Identity();
  return B;
}

/// @brief W: `[dw_c; dΩ] ↦` the rigid pair motion with pole at the contact point (theory §2).
template <class S, int D>
RigidBasisMatrix<S, D> rigid_basis_matrix(const Contact<S, D>& c) {
  constexpr int R = rot_dim(D);
  RigidBasisMatrix<S, D> W = RigidBasisMatrix<S, D>::Zero();
  W.template block<D, D>(0, 0) = Mat<S, D>::Identity();
  W.template block<D, D>(D, 0) = Mat<S, D>::Identity();
  W.template block<D, R>(0, D) = detail::cross_rot_matrix<S, D>(c.r_p());
  W.template block<D, R>(D, D) = detail::cross_rot_matrix<S, D>(c.r_q());
  W.template block<R, R>(2 * D, D) = Eigen::Matrix<S, R, R>::Identity();
  W.template block<R, R>(2 * D + R, D) = Eigen::Matrix<S, R, R>::Identity();
  return W;
}

/// @brief The rigid-coordinate projector P_C (contact mean) or P_B (branch), with `P W = I`
/// (theory §5).
template <class S, int D>
CoreMatrix<S, D> rigid_projector(const Contact<S, D>& c,
                                 RigidCoordinates which = RigidCoordinates::contact_mean) {
  constexpr int R = rot_dim(D);
  const S half = S(1) / S(2);
  CoreMatrix<S, D> P = CoreMatrix<S, D>::Zero();
  P.template block<D, D>(0, 0) = half * Mat<S, D>::Identity();
  P.template block<D, D>(0, D) = half * Mat<S, D>::Identity();
  if (which == RigidCoordinates::contact_mean) {
    P.template block<D, R>(0, 2 * D) = half * detail::rot_cross_matrix<S, D>(c.r_p());
    P.template block<D, R>(0, 2 * D + R) = half * detail::rot_cross_matrix<S, D>(c.r_q());
    P.template block<R, R>(D, 2 * D) = half * Eigen::Matrix<S, R, R>::Identity();
    P.template block<R, R>(D, 2 * D + R) = half * Eigen::Matrix<S, R, R>::Identity();
  } else {
    const Vec<S, D> l = c.l();
    const S ell2 = l.squaredNorm();
    Eigen::Matrix<S, R, 2 * D + 2 * R> Om = Eigen::Matrix<S, R, 2 * D + 2 * R>::Zero();
    const Eigen::Matrix<S, R, D> L = detail::vec_cross_matrix<S, D>(l) / ell2;
    Om.template block<R, D>(0, 0) = -L;
    Om.template block<R, D>(0, D) = L;
    if constexpr (D == 3) {
      const Mat<S, 3> ee = l * l.transpose() / (S(2) * ell2);
      Om.template block<3, 3>(0, 6) = ee;
      Om.template block<3, 3>(0, 9) = ee;
    }
    const Vec<S, D> s = c.x_c() - (c.x_p() + c.x_q()) / S(2);
    P.template block<R, 2 * D + 2 * R>(D, 0) = Om;
    P.template block<D, 2 * D + 2 * R>(0, 0) += detail::rot_cross_matrix<S, D>(s) * Om;
  }
  return P;
}

namespace detail {
/// G (unchecked) and the status of its rolling rows.
template <class S, int D>
std::pair<Eigen::Matrix<S, core_dim(D), core_dim(D)>, Status> objective_coordinate_matrix(
    const Contact<S, D>& c, const TangentBasis<S, D>& basis, RollingCoordinates rolling) {
  constexpr int R = rot_dim(D), C = core_dim(D);
  using M = Modes<S, D>;
  Eigen::Matrix<S, C, C> G = Eigen::Matrix<S, C, C>::Zero();
  const auto& T = basis.matrix;
  G.template block<1, D>(M::i_normal, 0) = c.n().transpose();
  G.template block<D - 1, D>(M::i_tangential, 0) = T.transpose();
  const Status status = visit_rolling(rolling, [&](auto coordinate) {
    const RollingRows<S, D> rows = coordinate.rows(c, T);
    G.template block<D - 1, D>(M::i_rolling, 0) = rows.du_def;
    G.template block<D - 1, R>(M::i_rolling, D) = rows.dth_rel;
    return coordinate.status(c);
  });
  if constexpr (D == 3) G.template block<1, 3>(M::i_twist, 3) = c.n().transpose();
  return {G, status};
}
}  // namespace detail

/// @brief G: the objective mode coordinates `y[0:core_dim)` from `(du^def, dθ^rel)` (theory §6).
/// @return status `singular_curvature_sum` for Type 3 on a singular geometry (pseudo-inverse;
/// likewise `non_finite_result` from a contact whose `type3_status()` is `non_finite_result`:
/// rolling rows 0); `non_finite_result` (G = 0) when the finite geometry overflows.
template <class S, int D>
Checked<Eigen::Matrix<S, core_dim(D), core_dim(D)>> objective_coordinate_matrix(
    const Contact<S, D>& c, const TangentBasis<S, D>& basis,
    RollingCoordinates rolling = RollingCoordinates::type3) {
  using GMatrix = Eigen::Matrix<S, core_dim(D), core_dim(D)>;
  const auto [G, status] = detail::objective_coordinate_matrix(c, basis, rolling);
  if (!detail::all_finite(G)) return {GMatrix::Zero(), Status::non_finite_result};
  return {G, status};
}

/// @brief T: `m ↦ y` (theory §6), `T = [G B; P]`; `decompose(c, m).y == T m`.
/// @return the status of G (`objective_coordinate_matrix`); `non_finite_result` (T = 0) when
/// the finite geometry overflows.
template <class S, int D>
Checked<MotionMatrix<S, D>> decomposition_matrix(const Contact<S, D>& c,
                                                 const TangentBasis<S, D>& basis,
                                                 const DecompositionOptions& options = {}) {
  constexpr int C = core_dim(D);
  const auto [G, status] = detail::objective_coordinate_matrix(c, basis, options.rolling);
  MotionMatrix<S, D> T;
  T.template topRows<C>() = G * core_matrix(c);
  T.template bottomRows<C>() = rigid_projector(c, options.rigid);
  if (!detail::all_finite(T)) return {MotionMatrix<S, D>::Zero(), Status::non_finite_result};
  return {T, status};
}

/// @brief T on the robust basis `tangent_basis(c.n())`.
template <class S, int D>
Checked<MotionMatrix<S, D>> decomposition_matrix(const Contact<S, D>& c,
                                                 const DecompositionOptions& options = {}) {
  return decomposition_matrix(c, tangent_basis(c.n()), options);
}

/// @brief T⁻¹: `y ↦ m`, the matrix of `reconstruct` (columns = reconstructions of unit y).
/// @return the status of `reconstruct`; `non_finite_result` (T⁻¹ = 0) if a column overflowed.
template <class S, int D>
Checked<MotionMatrix<S, D>> reconstruction_matrix(const Contact<S, D>& c,
                                                  const TangentBasis<S, D>& basis,
                                                  const DecompositionOptions& options = {}) {
  MotionMatrix<S, D> Ti;
  Modes<S, D> modes;
  modes.basis = basis;
  modes.options = options;
  Status status = Status::ok;
  bool finite = true;
  for (int k = 0; k < motion_dim(D); ++k) {
    modes.y.setZero();
    modes.y(k) = S(1);
    const detail::Reconstruction<S, D> r = detail::reconstruct(c, modes);
    status = r.rolling_status;
    finite = finite && r.finite;
    Ti.col(k) = r.motion.vector();
  }
  if (!finite) return {MotionMatrix<S, D>::Zero(), Status::non_finite_result};
  return {Ti, status};
}

ROLLKIN_END_NAMESPACE

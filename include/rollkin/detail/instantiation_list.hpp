#pragma once
/// @file detail/instantiation_list.hpp
/// @brief Internal (`detail`): the list of the explicit instantiations of <rollkin/extern.hpp>
/// (declared there and, the general path's, in <rollkin/general.hpp>; defined by
/// <rollkin/instantiate.hpp>, whole or in four parts: ROLLKIN_INSTANTIATIONS and
/// ROLLKIN_INSTANTIATIONS_BATCHES of float and of double), as macros of X (`extern` or empty)
/// and the scalar S. The unit
/// tests reuse ROLLKIN_INSTANTIATIONS (tests/support/instantiations.hpp).
// The headers of the general path's functions (not general.hpp nor the umbrella, which include
// this list under ROLLKIN_EXTERN_TEMPLATES). Not batch_measures.hpp: where the batch's lines
// are expanded (extern.hpp, instantiate.hpp) it is included; the lean general.hpp parses none of it.
#include <cstdint>

#include "../contact.hpp"
#include "../curvature.hpp"
#include "../decomposition.hpp"
#include "../deformation.hpp"
#include "../embedding.hpp"
#include "../matrices.hpp"
#include "../motion.hpp"
#include "../reference_measures.hpp"
#include "../rigid.hpp"
#include "../rolling.hpp"
#include "../rolling_type2.hpp"
#include "../tangent_basis.hpp"

// X is `extern` (declaration) or empty (definition); S the scalar, D the dimension.
#define ROLLKIN_INSTANTIATIONS_COMMON(X, S, D)                                                 \
  X template rollkin::Checked<rollkin::Contact<S, D>>                                            \
  rollkin::make_contact<rollkin::Vec<S, D>, rollkin::Vec<S, D>, rollkin::Vec<S, D>,              \
                        rollkin::Vec<S, D>, rollkin::Mat<S, D>, rollkin::Mat<S, D>>(             \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&, const Eigen::MatrixBase<rollkin::Vec<S, D>>&, \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&, const Eigen::MatrixBase<rollkin::Vec<S, D>>&, \
      const Eigen::MatrixBase<rollkin::Mat<S, D>>&, const Eigen::MatrixBase<rollkin::Mat<S, D>>&); \
  X template rollkin::Checked<rollkin::TangentBasis<S, D>>                                       \
  rollkin::make_tangent_basis<rollkin::Vec<S, D>, rollkin::Vec<S, D>>(                          \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&, const Eigen::MatrixBase<rollkin::Vec<S, D>>&); \
  X template rollkin::TangentBasis<S, D> rollkin::geometric_tangent_basis<S, D>(                \
      const rollkin::Contact<S, D>&);                                                            \
  X template rollkin::Contact<S, D> rollkin::swapped<S, D>(const rollkin::Contact<S, D>&);       \
  X template rollkin::PairMotion<S, D> rollkin::swapped<S, D>(const rollkin::PairMotion<S, D>&); \
  X template S rollkin::normal_deformation<S, D>(const rollkin::Contact<S, D>&,                  \
                                                 const rollkin::PairMotion<S, D>&);              \
  X template rollkin::Vec<S, D> rollkin::tangential_deformation<S, D>(                          \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&);                          \
  X template rollkin::Rot<S, D> rollkin::rolling_type1<S, D>(const rollkin::Contact<S, D>&,      \
                                                             const rollkin::PairMotion<S, D>&);  \
  X template rollkin::Vec<S, D> rollkin::rolling_type1_cross_n<S, D>(                           \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&);                          \
  X template rollkin::Checked<rollkin::Vec<S, D>> rollkin::rolling_type3<S, D>(                 \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&);                          \
  X template rollkin::Checked<rollkin::ContactTravel<S, D>> rollkin::contact_travel<S, D>(      \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&);                          \
  X template rollkin::Checked<S> rollkin::rolling_type2<S, D, rollkin::Vec<S, D>>(              \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&,                          \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&);                                             \
  X template rollkin::Checked<rollkin::Vec<S, D>> rollkin::rolling_type2_vector<S, D>(          \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&);                          \
  X template rollkin::Checked<S> rollkin::rolling_type2_normal<S, D>(                           \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&);                          \
  X template S rollkin::tangential_average<S, D, rollkin::Vec<S, D>>(                           \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&,                          \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&);                                             \
  X template rollkin::Vec<S, D> rollkin::iwashita_oda_rolling<S, D>(                            \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&);                          \
  X template rollkin::Vec<S, D> rollkin::rolling_velocity_luding<S, D>(                         \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&, const S&);                \
  X template rollkin::PairMotion<S, D> rollkin::rigid_pair_motion<S, D>(                        \
      const rollkin::Contact<S, D>&, const rollkin::RigidMotion<S, D>&);                         \
  X template rollkin::PairMotion<S, D>                                                           \
  rollkin::superpose_rigid<S, D, rollkin::Vec<S, D>, rollkin::Rot<S, D>>(                       \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&,                          \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&, const Eigen::MatrixBase<rollkin::Rot<S, D>>&); \
  X template rollkin::Checked<rollkin::Modes<S, D>> rollkin::decompose<S, D>(                   \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&,                          \
      const rollkin::TangentBasis<S, D>&, const rollkin::DecompositionOptions&);                 \
  X template rollkin::Checked<rollkin::Modes<S, D>> rollkin::decompose<S, D>(                   \
      const rollkin::Contact<S, D>&, const rollkin::PairMotion<S, D>&,                          \
      const rollkin::DecompositionOptions&);                                                     \
  X template rollkin::Checked<rollkin::PairMotion<S, D>> rollkin::reconstruct<S, D>(           \
      const rollkin::Contact<S, D>&, const rollkin::Modes<S, D>&);                               \
  X template rollkin::CoreMatrix<S, D> rollkin::core_matrix<S, D>(const rollkin::Contact<S, D>&); \
  X template rollkin::RigidBasisMatrix<S, D> rollkin::rigid_basis_matrix<S, D>(                 \
      const rollkin::Contact<S, D>&);                                                            \
  X template rollkin::CoreMatrix<S, D> rollkin::rigid_projector<S, D>(                          \
      const rollkin::Contact<S, D>&, rollkin::RigidCoordinates);                                 \
  X template rollkin::Checked<Eigen::Matrix<S, rollkin::core_dim(D), rollkin::core_dim(D)>>      \
  rollkin::objective_coordinate_matrix<S, D>(const rollkin::Contact<S, D>&,                     \
                                             const rollkin::TangentBasis<S, D>&,                 \
                                             rollkin::RollingCoordinates);                       \
  X template rollkin::Checked<rollkin::MotionMatrix<S, D>> rollkin::decomposition_matrix<S, D>( \
      const rollkin::Contact<S, D>&, const rollkin::TangentBasis<S, D>&,                         \
      const rollkin::DecompositionOptions&);                                                     \
  X template rollkin::Checked<rollkin::MotionMatrix<S, D>> rollkin::decomposition_matrix<S, D>( \
      const rollkin::Contact<S, D>&, const rollkin::DecompositionOptions&);                      \
  X template rollkin::Checked<rollkin::MotionMatrix<S, D>> rollkin::reconstruction_matrix<S, D>( \
      const rollkin::Contact<S, D>&, const rollkin::TangentBasis<S, D>&,                         \
      const rollkin::DecompositionOptions&);                                                     \
  X template rollkin::Checked<rollkin::Mat<S, D>>                                                \
  rollkin::implicit_surface_curvature<rollkin::Vec<S, D>, rollkin::Mat<S, D>>(                  \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&, const Eigen::MatrixBase<rollkin::Mat<S, D>>&); \
  X template rollkin::Checked<rollkin::SurfacePoint<S, D>>                                       \
  rollkin::ellipsoid_at_point<rollkin::Vec<S, D>, rollkin::Mat<S, D>, rollkin::Vec<S, D>>(      \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&, const Eigen::MatrixBase<rollkin::Mat<S, D>>&, \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&);                                             \
  X template rollkin::Checked<rollkin::SurfacePoint<S, D>>                                       \
  rollkin::ellipsoid_at_normal<rollkin::Vec<S, D>, rollkin::Mat<S, D>, rollkin::Vec<S, D>>(     \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&, const Eigen::MatrixBase<rollkin::Mat<S, D>>&, \
      const Eigen::MatrixBase<rollkin::Vec<S, D>>&);

/// The 3D-only measures (a 2D instantiation does not compile: no twist in 2D).
#define ROLLKIN_INSTANTIATIONS_3D(X, S)                                                        \
  X template S rollkin::twist<S, 3>(const rollkin::Contact<S, 3>&, const rollkin::PairMotion<S, 3>&); \
  X template rollkin::Vec<S, 3> rollkin::twist_vector<S, 3>(const rollkin::Contact<S, 3>&,       \
                                                            const rollkin::PairMotion<S, 3>&);

/// The 2D-only ones: the embedding into 3D and the ellipse helper.
#define ROLLKIN_INSTANTIATIONS_2D(X, S)                                                        \
  X template rollkin::Contact<S, 3> rollkin::embed<S>(const rollkin::Contact<S, 2>&);           \
  X template rollkin::PairMotion<S, 3> rollkin::embed<S>(const rollkin::PairMotion<S, 2>&);     \
  X template rollkin::Checked<rollkin::SurfacePoint<S, 2>> rollkin::ellipse_at_parameter<S>(     \
      const S&, const S&, const S&, const S&);

/// Everything above for one scalar type, both dimensions.
#define ROLLKIN_INSTANTIATIONS(X, S)      \
  ROLLKIN_INSTANTIATIONS_COMMON(X, S, 2) \
  ROLLKIN_INSTANTIATIONS_COMMON(X, S, 3) \
  ROLLKIN_INSTANTIATIONS_2D(X, S)        \
  ROLLKIN_INSTANTIATIONS_3D(X, S)

/// The one-pass batched measures (batch_measures.hpp) for a contact list of index type I.
#define ROLLKIN_INSTANTIATIONS_BATCH(X, S, D, I)                                                 \
  X template void rollkin::batch::measures<S, D, I>(const rollkin::SphereBatch<S, D, I>&,       \
                                                    const rollkin::batch::Outputs<S, D>&,       \
                                                    rollkin::Status*, const rollkin::Execution&);

/// The batch for one scalar type: both dimensions, int and int64 contact lists.
#define ROLLKIN_INSTANTIATIONS_BATCHES(X, S)                 \
  ROLLKIN_INSTANTIATIONS_BATCH(X, S, 2, int)                 \
  ROLLKIN_INSTANTIATIONS_BATCH(X, S, 3, int)                 \
  ROLLKIN_INSTANTIATIONS_BATCH(X, S, 2, std::int64_t)        \
  ROLLKIN_INSTANTIATIONS_BATCH(X, S, 3, std::int64_t)

/// What rollkin::instantiations compiles for one scalar type: the general path and the batch.
#define ROLLKIN_INSTANTIATIONS_ALL(X, S) \
  ROLLKIN_INSTANTIATIONS(X, S)           \
  ROLLKIN_INSTANTIATIONS_BATCHES(X, S)


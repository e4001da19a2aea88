#pragma once
/// @file modes.hpp
/// @brief The mode coordinates `y` of the 12-mode (6 in 2D) decomposition and its options
/// (theory §6, §8).
///
/// Layout, 3D: `y = [du^def·n, du^def·t1, du^def·t2, u·t1, u·t2, dθ^rel·n, dw_c(3), dΩ(3)]`;
/// 2D: `y = [du^def·n, du^def·t1, u·t1, dw_c(2), dΩ]`, where u is Type 3 rolling (length
/// units) or `dθ^rel × n` (Type 1, rotation units) and (dw_c, dΩ) the rigid coordinates.
/// The first `core_dim(Dim)` entries are objective; the rest are the rigid coordinates.

#include <array>
#include <cstddef>

#include "contact.hpp"
#include "rigid.hpp"
#include "rolling_coordinates.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief Options of `decompose` / `decomposition_matrix` (defaults: Type 3 + Option C).
struct DecompositionOptions {
  RollingCoordinates rolling = RollingCoordinates::type3;
  RigidCoordinates rigid = RigidCoordinates::contact_mean;
};

/// @brief The names of the mode coordinates y, in their order (the layout above): 3D `normal,
/// slide_1, slide_2, roll_1, roll_2, twist, wc_x, wc_y, wc_z, omega_x, omega_y, omega_z`; 2D
/// `normal, slide, roll, wc_x, wc_y, omega` (theory §6, §8). Outputs that label mode columns
/// (the example driver's CSV, Python's `MODE_NAMES`) take them from here.
template <int Dim>
constexpr std::array<const char*, static_cast<std::size_t>(motion_dim(Dim))> mode_names() {
  static_assert(Dim == 2 || Dim == 3, "rollkin: Dim is 2 or 3");
  if constexpr (Dim == 3) {
    return {{"normal", "slide_1", "slide_2", "roll_1", "roll_2", "twist", "wc_x", "wc_y", "wc_z",
             "omega_x", "omega_y", "omega_z"}};
  } else {
    return {{"normal", "slide", "roll", "wc_x", "wc_y", "omega"}};
  }
}

/// @brief Mode coordinates of a pair motion, with the tangent basis and options they refer to.
template <class Scalar, int Dim>
struct Modes {
  static constexpr int size = motion_dim(Dim);       ///< 6 (2D) or 12 (3D)
  static constexpr int objective_size = core_dim(Dim);  ///< 3 (2D) or 6 (3D)
  static constexpr int i_normal = 0;                  ///< index of du^def·n
  static constexpr int i_tangential = 1;              ///< first index of du^def·t_i
  static constexpr int i_rolling = Dim;               ///< first index of u·t_i
  static constexpr int i_twist = 2 * Dim - 1;         ///< index of dθ^rel·n (3D only)
  static constexpr int i_translation = objective_size;  ///< first index of dw_c
  static constexpr int i_rotation = objective_size + Dim;  ///< first index of dΩ
  using Vector = Eigen::Matrix<Scalar, size, 1>;
  using Tangential = Eigen::Matrix<Scalar, Dim - 1, 1>;

  Vector y = Vector::Zero();
  TangentBasis<Scalar, Dim> basis;
  DecompositionOptions options;

  Scalar normal_deformation() const { return y(i_normal); }
  /// Components of dū^def on the basis.
  Tangential tangential_deformation() const { return y.template segment<Dim - 1>(i_tangential); }
  /// Components of the rolling coordinate u on the basis.
  Tangential rolling() const { return y.template segment<Dim - 1>(i_rolling); }
  /// dθ^rel·n. 3D only.
  Scalar twist() const {
    static_assert(Dim == 3, "rollkin: there is no twist mode in 2D");
    return y(i_twist);
  }
  RigidMotion<Scalar, Dim> rigid() const {
    return RigidMotion<Scalar, Dim>{y.template segment<Dim>(i_translation),
                                    y.template segment<rot_dim(Dim)>(i_rotation)};
  }
  /// The objective part y[0 : core_dim).
  Eigen::Matrix<Scalar, objective_size, 1> objective() const {
    return y.template head<objective_size>();
  }
};

ROLLKIN_END_NAMESPACE

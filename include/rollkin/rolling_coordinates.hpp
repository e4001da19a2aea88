#pragma once
/// @file rolling_coordinates.hpp
/// @brief The rolling coordinates of the 12-mode decomposition (theory §6): the choice
/// `RollingCoordinates`, and for each choice one traits struct `detail::Rolling<choice>` with
/// everything the decomposition needs of it — (a) its measure u from the objective core and
/// (a') its components on the contact's own tangent basis, (b) its inverse, dθ^rel × n from u
/// and du^def, (c) its rows of the matrix G and (d) its status. `decompose`, `reconstruct` and `objective_coordinate_matrix` use only these, through
/// the one switch `detail::visit_rolling`, so a new coordinate is added here and nowhere else.

#include "contact.hpp"
#include "deformation.hpp"
#include "rolling.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief Which rolling coordinates the decomposition uses (theory §6).
enum class RollingCoordinates {
  type3,  ///< Type 3 rolling (length units); rank-deficient when K^p + K^q is singular
  type1,  ///< Type 1 rolling `dθ^rel × n` (rotation units); always invertible
};

namespace detail {

/// The rolling rows of G on a tangent basis T: `y_rolling = du_def · du^def + dth_rel · dθ^rel`.
template <class S, int D>
struct RollingRows {
  Eigen::Matrix<S, D - 1, D> du_def;
  Eigen::Matrix<S, D - 1, rot_dim(D)> dth_rel;
};

/// A vector computed for a rolling coordinate (its measure u, or dθ^rel × n) and its status.
template <class S, int D>
struct RollingValue {
  Vec<S, D> value;
  Status status;
};

template <RollingCoordinates choice>
struct Rolling;

/// Type 3 rolling, eq. (11): u = du^roll,3 (theory §3.6).
template <>
struct Rolling<RollingCoordinates::type3> {
  /// (a) u = −(K^p+K^q)⁺ [dθ^rel × n + ½(K^p − K^q) dū^def].
  template <class S, int D>
  static ROLLKIN_INLINE Vec<S, D> measure(const Contact<S, D>& c, const ObjectiveCore<S, D>& core) {
    return type3_from_core(c, core);
  }
  /// (a') Tᵀu on the contact's own basis T = tangent_basis(n), given y_t = Tᵀ du^def.
  template <class S, int D>
  static ROLLKIN_INLINE Eigen::Matrix<S, D - 1, 1> own_components(
      const Contact<S, D>& c, const ObjectiveCore<S, D>& core, const Eigen::Matrix<S, D - 1, 1>& y_t) {
    return type3_tangent(c, core, y_t);
  }
  /// (b) dθ^rel × n = −(K^p+K^q) u − ½(K^p−K^q) P du^def: condition 2 of theory §3.6 read
  /// forwards (no inverse needed).
  template <class S, int D>
  static ROLLKIN_INLINE Vec<S, D> rotation_cross_n(const Contact<S, D>& c, const Vec<S, D>& u,
                                                   const Vec<S, D>& du_def) {
    return -(c.K_p() + c.K_q()) * u - (c.K_p() - c.K_q()) * (c.projector() * du_def) / S(2);
  }
  /// (c) Tᵀ times (a) as a matrix: `−Tᵀ A⁺ ½(K^p−K^q) P` on du^def, `−Tᵀ A⁺ [·]×n` on dθ^rel.
  template <class S, int D>
  static RollingRows<S, D> rows(const Contact<S, D>& c, const Eigen::Matrix<S, D, D - 1>& T) {
    const Mat<S, D>& Ai = c.curvature_sum_inverse();
    const Eigen::Matrix<S, D, rot_dim(D)> wxn = rot_cross_matrix<S, D>(c.n());  // w ↦ w × n
    return {-T.transpose() * Ai * (c.K_p() - c.K_q()) * c.projector() / S(2),
            -T.transpose() * Ai * wxn};
  }
  /// (d) `Contact::type3_status()`: undefined for a singular curvature sum (theory §9).
  template <class S, int D>
  static ROLLKIN_INLINE Status status(const Contact<S, D>& c) {
    return c.type3_status();
  }
};

/// Type 1 rolling in its order-free form, eq. (5): u = dθ^rel × n (theory §3.3).
template <>
struct Rolling<RollingCoordinates::type1> {
  /// (a) u = dθ^rel × n.
  template <class S, int D>
  static ROLLKIN_INLINE Vec<S, D> measure(const Contact<S, D>& c, const ObjectiveCore<S, D>& core) {
    return rot_cross<S, D>(core.dth_rel, c.n());
  }
  /// (a') Tᵀu on the contact's own basis T = tangent_basis(n).
  template <class S, int D>
  static ROLLKIN_INLINE Eigen::Matrix<S, D - 1, 1> own_components(
      const Contact<S, D>& c, const ObjectiveCore<S, D>& core, const Eigen::Matrix<S, D - 1, 1>& y_t) {
    (void)y_t;
    return ContactAccess::basis_transpose(c) * measure(c, core);
  }
  /// (b) dθ^rel × n = u.
  template <class S, int D>
  static ROLLKIN_INLINE Vec<S, D> rotation_cross_n(const Contact<S, D>& c, const Vec<S, D>& u,
                                                   const Vec<S, D>& du_def) {
    (void)c;
    (void)du_def;
    return u;
  }
  /// (c) `Tᵀ [·]×n` on dθ^rel, nothing on du^def.
  template <class S, int D>
  static RollingRows<S, D> rows(const Contact<S, D>& c, const Eigen::Matrix<S, D, D - 1>& T) {
    const Eigen::Matrix<S, D, rot_dim(D)> wxn = rot_cross_matrix<S, D>(c.n());  // w ↦ w × n
    return {Eigen::Matrix<S, D - 1, D>::Zero(), T.transpose() * wxn};
  }
  /// (d) Always defined.
  template <class S, int D>
  static ROLLKIN_INLINE Status status(const Contact<S, D>& c) {
    (void)c;
    return Status::ok;
  }
};

/// The one switch over `RollingCoordinates`: `f(Rolling<choice>{})`. Each use passes a generic
/// lambda, so both branches are compiled inline (no virtual call, no function pointer).
template <class F>
ROLLKIN_INLINE decltype(auto) visit_rolling(RollingCoordinates choice, F&& f) {
  switch (choice) {
    case RollingCoordinates::type1:
      return f(Rolling<RollingCoordinates::type1>{});
    case RollingCoordinates::type3:
      break;
  }
  return f(Rolling<RollingCoordinates::type3>{});
}

}  // namespace detail

ROLLKIN_END_NAMESPACE

#pragma once
/// @file detail/checks.hpp
/// @brief The input check shared by the checked entry points (namespace `detail`): the status
/// of a vector that must have unit length — a contact normal (`make_contact`,
/// `make_tangent_basis`), a Type 2 direction (`rolling_type2`), a surface normal
/// (`ellipsoid_at_normal`). Tolerances: theory §9.

#include <Eigen/Core>
#include <cmath>

#include "../config.hpp"
#include "../status.hpp"
#include "../types.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// @brief `non_finite_input` (an entry is NaN or infinite), `zero_normal` (‖v‖ = 0),
/// `non_unit_normal` (|‖v‖ − 1| > Tolerance::unit()) or `ok`, checked in that order.
template <class Derived>
ROLLKIN_INLINE Status unit_vector_status(const Eigen::MatrixBase<Derived>& v) {
  using S = typename Derived::Scalar;
  using std::abs;
  using std::sqrt;
  if (!all_finite(v)) return Status::non_finite_input;
  const S vv = v.squaredNorm();
  if (vv == S(0)) return Status::zero_normal;
  if (abs(sqrt(vv) - S(1)) > S(Tolerance<S>::unit())) return Status::non_unit_normal;
  return Status::ok;
}

}  // namespace detail

ROLLKIN_END_NAMESPACE

#pragma once
/// @file status.hpp
/// @brief Status codes, the exception type and `Checked<T>`, the value-plus-status result.
///
/// Bad-input policy (docs/api.md, "Bad input"): input enters the library through the checked
/// factories `make_contact` and `make_motion`, and through the few measures that can be
/// undefined for a valid geometry (Type 3 rolling with a singular curvature sum, Type 2 rolling
/// along a direction parallel to the branch vector). All of them return `Checked<T>`: a status
/// and a value that is always finite — the documented fallback when the status is not `ok`.
/// `Checked<T>::value()` throws `rollkin::Error` unless the status is `ok`. The unchecked fast
/// paths (constructing `PairMotion` directly, `Contact::unchecked`) assert their
/// preconditions in debug builds only.

#include <stdexcept>
#include <string>
#include <utility>

#include "config.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief What went wrong with an input, or why a measure is undefined.
enum class Status {
  ok = 0,                        ///< valid input, value defined
  non_finite_input,              ///< a NaN or Inf among the inputs
  zero_normal,                   ///< the normal (or direction) has zero length
  non_unit_normal,               ///< |‖n‖ − 1| > Tolerance::unit(): normalise it first
  coincident_reference_points,   ///< x^p = x^q: the branch vector is undefined
  curvature_not_tangent,         ///< K is not symmetric or K n ≠ 0 (not a tangent-plane tensor)
  invalid_size,                  ///< a radius or semi-axis ≤ 0, or a zero gradient
  singular_curvature_sum,        ///< K^p + K^q singular on the tangent plane (Type 3 undefined)
  direction_parallel_to_branch,  ///< Type 2 direction t ∥ l (ℓ^{⊥t} = 0)
  point_not_on_surface,          ///< a surface point given to a curvature helper is off the surface
  not_tangent,                   ///< a tangent vector given for a basis is not orthogonal to n
};

/// @brief A short English description of a status, for messages.
inline const char* describe(Status s) noexcept {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::non_finite_input:
      return "an input is NaN or infinite";
    case Status::zero_normal:
      return "the normal or direction vector has zero length";
    case Status::non_unit_normal:
      return "the normal or direction vector is not of unit length (normalise it first)";
    case Status::coincident_reference_points:
      return "the two reference points coincide, so the branch vector is undefined";
    case Status::curvature_not_tangent:
      return "a curvature tensor is not symmetric or does not annihilate the normal (K n != 0)";
    case Status::invalid_size:
      return "a radius, semi-axis or gradient is zero, negative or not finite";
    case Status::singular_curvature_sum:
      return "K^p + K^q is singular on the tangent plane: Type 3 rolling is undefined along its "
             "null direction (value: pseudo-inverse fallback)";
    case Status::direction_parallel_to_branch:
      return "the Type 2 direction is parallel to the branch vector (value: 0 fallback)";
    case Status::point_not_on_surface:
      return "the point given to the curvature helper does not lie on the surface";
    case Status::not_tangent:
      return "the tangent vector given for the basis is not orthogonal to the normal";
  }
  return "unknown status";
}

/// @brief Thrown by `Checked<T>::value()` on a status other than `ok`.
class Error : public std::invalid_argument {
 public:
  explicit Error(Status s, const std::string& where = std::string())
      : std::invalid_argument("rollkin: " + (where.empty() ? std::string() : where + ": ") +
                              describe(s)),
        status_(s) {}
  Status status() const noexcept { return status_; }

 private:
  Status status_;
};

/// @brief A value together with the status of the computation that produced it.
///
/// Class invariant: the stored value is finite, also when `!ok()` (it is then the documented
/// fallback of the function that returned it).
template <class T>
class Checked {
 public:
  Checked(T value, Status status) : value_(std::move(value)), status_(status) {}

  bool ok() const noexcept { return status_ == Status::ok; }
  explicit operator bool() const noexcept { return ok(); }
  Status status() const noexcept { return status_; }
  const char* message() const noexcept { return describe(status_); }

  /// @brief The value; throws `rollkin::Error` if the status is not `ok`.
  const T& value() const& {
    if (!ok()) throw Error(status_);
    return value_;
  }
  /// @brief The value moved out of a temporary (so `const auto& c = make_contact(...).value();`
  /// does not dangle); throws `rollkin::Error` if the status is not `ok`.
  T value() && {
    if (!ok()) throw Error(status_);
    return std::move(value_);
  }
  /// @brief The value if `ok()`, else the documented (finite) fallback. Never throws.
  const T& value_or_fallback() const& noexcept { return value_; }
  /// @brief As above, moved out of a temporary.
  T value_or_fallback() && noexcept { return std::move(value_); }

 private:
  T value_;
  Status status_;
};

ROLLKIN_END_NAMESPACE

#pragma once
/// @file status.hpp
/// @brief Status codes, the exception type and `Checked<T>`, the value-plus-status result.
///
/// Bad-input policy (docs/api.md, "Bad input"): input enters the library through the checked
/// factories `make_contact` and `make_motion`, and through the few measures that can be
/// undefined for a valid geometry (Type 3 rolling with a singular curvature sum, Type 2 rolling
/// along a direction parallel to the branch vector). All of them return `Checked<T>`: a status
/// and a value that is always finite — the documented fallback when the status is not `ok`.
/// Each checks what it returns, so finite inputs whose result overflows (magnitudes near the
/// limits of the scalar type) give `non_finite_result` and a finite fallback, never a silent
/// Inf or NaN.
/// `Checked<T>::value()` throws `rollkin::Error` unless the status is `ok`. The unchecked fast
/// paths (constructing `PairMotion` directly, `Contact::unchecked`) assert their
/// preconditions in debug builds only.

#include <stdexcept>
#include <string>
#include <utility>

#include "config.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief The one list of statuses: `X(name, description)` for every `Status`, in enum order.
/// The enum, `all_statuses`, `status_name` and `describe` are all generated from it, so a status
/// added here is known everywhere (docs/api.md's table is checked against it by a test).
#define ROLLKIN_STATUS_LIST(X)                                                                    \
  X(ok, "ok")                                                                                     \
  X(non_finite_input, "an input is NaN or infinite")                                              \
  X(zero_normal, "the normal or direction vector has zero length")                                \
  X(non_unit_normal,                                                                              \
    "the normal or direction vector is not of unit length (normalise it first)")                  \
  X(coincident_reference_points,                                                                  \
    "the two reference points coincide, so the branch vector is undefined")                       \
  X(curvature_not_tangent,                                                                        \
    "a curvature tensor is not symmetric or does not annihilate the normal (K n != 0)")           \
  X(invalid_size, "a radius, semi-axis or gradient is zero, negative or not finite")              \
  X(singular_curvature_sum,                                                                       \
    "K^p + K^q is singular on the tangent plane: Type 3 rolling is undefined along its null "     \
    "direction (value: pseudo-inverse fallback)")                                                 \
  X(direction_parallel_to_branch,                                                                 \
    "the Type 2 direction is parallel to the branch vector (value: 0 fallback)")                  \
  X(point_not_on_surface, "the point given to the curvature helper does not lie on the surface")  \
  X(not_tangent, "the tangent vector given for the basis is not orthogonal to the normal")        \
  X(non_finite_result,                                                                            \
    "the inputs are finite but a result overflowed to Inf or NaN (magnitudes too large for the "  \
    "scalar type; value: finite fallback)")                                                      \
  X(opposite_normals,                                                                             \
    "the new normal is opposite to the old one: the rotation carrying the contact frame is not "  \
    "unique (value: identity fallback)")                                                          \
  X(invalid_law_parameter,                                                                        \
    "a contact-law coefficient (stiffness, damping, friction) is negative or not finite")        \
  X(invalid_time_step, "the time step is zero, negative or not finite")                           \
  X(invalid_mass, "the effective mass is zero, negative or not finite")                           \
  X(overlap_too_large,                                                                            \
    "the overlap reaches a centre of curvature of a surface (1 + overlap/2 * kappa <= 0): no "   \
    "offset surface passes through the contact point (value: 0 fallback)")

/// @brief What went wrong with an input, or why a measure is undefined (descriptions: the list
/// `ROLLKIN_STATUS_LIST` above; docs/api.md, "Every status and when it arises").
enum class Status {
#define ROLLKIN_STATUS_ENUMERATOR(name, description) name,
  ROLLKIN_STATUS_LIST(ROLLKIN_STATUS_ENUMERATOR)
#undef ROLLKIN_STATUS_ENUMERATOR
};

/// @brief Every status, in enum order (`all_statuses[k]` has the value k).
inline constexpr Status all_statuses[] = {
#define ROLLKIN_STATUS_VALUE(name, description) Status::name,
    ROLLKIN_STATUS_LIST(ROLLKIN_STATUS_VALUE)
#undef ROLLKIN_STATUS_VALUE
};

/// @brief The enumerator's name of a status ("ok", "non_unit_normal", ...), for machine-readable
/// output (CSV columns, logs).
inline const char* status_name(Status s) noexcept {
  switch (s) {
#define ROLLKIN_STATUS_NAME(name, description) \
  case Status::name:                           \
    return #name;
    ROLLKIN_STATUS_LIST(ROLLKIN_STATUS_NAME)
#undef ROLLKIN_STATUS_NAME
  }
  return "unknown_status";
}

/// @brief A short English description of a status, for messages.
inline const char* describe(Status s) noexcept {
  switch (s) {
#define ROLLKIN_STATUS_DESCRIPTION(name, description) \
  case Status::name:                                  \
    return description;
    ROLLKIN_STATUS_LIST(ROLLKIN_STATUS_DESCRIPTION)
#undef ROLLKIN_STATUS_DESCRIPTION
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
/// fallback of the function that returned it). `[[nodiscard]]`: a discarded result (of
/// `make_contact`, `make_sphere_contact`, `make_motion`, any measure) is a compiler warning.
template <class T>
class Checked;

/// Out of line and cold (GCC/Clang): the throw of `Checked::value()`, so that only the test of
/// the status and a call are inlined into the hot path.
#if defined(__GNUC__) || defined(__clang__)
#define ROLLKIN_COLD_NOINLINE __attribute__((noinline, cold))
#elif defined(_MSC_VER)
#define ROLLKIN_COLD_NOINLINE __declspec(noinline)
#else
#define ROLLKIN_COLD_NOINLINE
#endif

namespace detail {
/// Builds a `Checked` in place (the hot kernels write their value straight into it, with no copy
/// of T): `Checked<T> c = CheckedAccess::make<T>(); fill(value(c)); set_status(c, s); return c;`.
struct CheckedAccess {
  template <class T>
  static Checked<T> make() { return Checked<T>(); }
  template <class T>
  static T& value(Checked<T>& c) noexcept { return c.value_; }
  template <class T>
  static void set_status(Checked<T>& c, Status s) noexcept { c.status_ = s; }
};

/// Throws `Error(s)`: `Checked::value()`'s failure path, never inlined.
[[noreturn]] ROLLKIN_COLD_NOINLINE inline void throw_status(Status s) { throw Error(s); }
}  // namespace detail

template <class T>
class [[nodiscard]] Checked {
 public:
  Checked(T value, Status status) : value_(std::move(value)), status_(status) {}

  bool ok() const noexcept { return status_ == Status::ok; }
  explicit operator bool() const noexcept { return ok(); }
  Status status() const noexcept { return status_; }
  const char* message() const noexcept { return describe(status_); }

  /// @brief The value; throws `rollkin::Error` if the status is not `ok`.
  const T& value() const& {
    if (!ok()) detail::throw_status(status_);
    return value_;
  }
  /// @brief The value moved out of a temporary (so `const auto& c = make_contact(...).value();`
  /// does not dangle); throws `rollkin::Error` if the status is not `ok`.
  T value() && {
    if (!ok()) detail::throw_status(status_);
    return std::move(value_);
  }
  /// @brief The value if `ok()`, else the documented (finite) fallback. Never throws.
  const T& value_or_fallback() const& noexcept { return value_; }
  /// @brief As above, moved out of a temporary.
  T value_or_fallback() && noexcept { return std::move(value_); }

 private:
  friend struct detail::CheckedAccess;
  Checked() = default;
  T value_;
  Status status_ = Status::ok;
};

ROLLKIN_END_NAMESPACE

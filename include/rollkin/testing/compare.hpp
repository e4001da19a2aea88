#pragma once
/// @file testing/compare.hpp
/// @brief The objectivity toolkit's values and comparisons (namespace `rollkin::check`, included
/// by testing.hpp): `default_tolerance`, `near` and its `NearResult`, `flatten` (any measure value
/// as a vector of doubles) and the seeded generator `Random`. Framework neutral.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "../config.hpp"
#include "../status.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace check {

/// @brief Default relative tolerance for identities of O(1) inputs: 1000 ε (2.2e-13 double,
/// 1.2e-4 float).
template <class Scalar>
double default_tolerance() {
  return 1000.0 * static_cast<double>(Tolerance<Scalar>::epsilon());
}

/// @brief Outcome of a comparison: `ok`, the largest error and what was allowed, and a message.
struct NearResult {
  bool ok = true;
  double max_error = 0;
  double allowed = 0;
  std::string message;
  explicit operator bool() const { return ok; }
  /// Prints `message` (Catch2 shows it as the expansion of `CHECK(near(...))`).
  friend std::ostream& operator<<(std::ostream& os, const NearResult& r) { return os << r.message; }
};

namespace detail {
/// Eigen objects and expressions (also those whose EigenBase is that of another type, such as
/// VectorBlock, whose base is Block's).
template <class Derived>
std::true_type is_eigen_impl(const Eigen::EigenBase<Derived>*);
std::false_type is_eigen_impl(...);
template <class T>
constexpr bool is_eigen_v = decltype(is_eigen_impl(std::declval<const T*>()))::value;

template <class T>
struct is_checked : std::false_type {};
template <class T>
struct is_checked<Checked<T>> : std::true_type {};

/// Max norm that propagates NaN (Eigen's plain maxCoeff() skips a NaN after the first entry).
inline double inf_norm(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() : 0.0;
}

inline std::string to_string(const Eigen::VectorXd& v, int precision = 17) {
  std::ostringstream os;
  os.precision(precision);
  os << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v(i);
  os << "]";
  return os.str();
}

}  // namespace detail

/// @brief Seeded, portable uniform numbers in [−1, 1) (splitmix64; no std distributions, whose
/// output differs between standard libraries): the same sequence on every platform. The
/// toolkit's checks draw their superposed motions from it; tests may use it for their own
/// seeded inputs (never seed from time).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  /// The next number, uniform in [−1, 1) (53 random bits).
  double uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
  }
  /// A fixed-size Eigen vector V whose entries are successive `uniform()` numbers.
  template <class V>
  V vector() {
    V v;
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = typename V::Scalar(uniform());
    return v;
  }

 private:
  std::uint64_t state_;
};

/// @brief Any measure value as a vector of doubles: a scalar (1 entry), an Eigen object or
/// expression (its entries in column-major order), or a `Checked` of those (its
/// `value_or_fallback()`). The form in which the toolkit compares measures.
template <class T>
Eigen::VectorXd flatten(const T& x) {
  if constexpr (detail::is_checked<T>::value) {
    return flatten(x.value_or_fallback());
  } else if constexpr (detail::is_eigen_v<T>) {
    const auto e = x.eval();
    Eigen::VectorXd v(e.size());
    Eigen::Index k = 0;
    for (Eigen::Index j = 0; j < e.cols(); ++j)
      for (Eigen::Index i = 0; i < e.rows(); ++i) v(k++) = static_cast<double>(e(i, j));
    return v;
  } else {
    Eigen::VectorXd v(1);
    v(0) = static_cast<double>(x);
    return v;
  }
}

/// @brief Compares two values (scalars or Eigen objects of equal size):
/// `‖a − b‖∞ ≤ max(abs_tol, rel_tol · max(‖a‖∞, ‖b‖∞))` — absolute near zero, relative
/// elsewhere.
template <class A, class B>
NearResult near(const A& a, const B& b, double rel_tol, double abs_tol = 0.0) {
  const Eigen::VectorXd va = flatten(a), vb = flatten(b);
  NearResult r;
  if (va.size() != vb.size()) {
    r.ok = false;
    r.message = "sizes differ: " + std::to_string(va.size()) + " vs " + std::to_string(vb.size());
    return r;
  }
  r.max_error = detail::inf_norm(va - vb);
  if (!std::isfinite(r.max_error)) r.max_error = INFINITY;
  r.allowed = std::max(abs_tol, rel_tol * std::max(detail::inf_norm(va), detail::inf_norm(vb)));
  r.ok = std::isfinite(r.max_error) && r.max_error <= r.allowed;  // NaN/Inf never pass
  std::ostringstream os;
  os.precision(6);
  os << (r.ok ? "near" : "NOT near") << ": max error " << r.max_error << " (allowed "
     << r.allowed << ")\n  a = " << detail::to_string(va) << "\n  b = " << detail::to_string(vb);
  r.message = os.str();
  return r;
}

}  // namespace check
ROLLKIN_END_NAMESPACE

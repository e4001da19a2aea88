#pragma once
/// @file testing/catch2.hpp
/// @brief Thin Catch2 adapter of the objectivity toolkit (v2.13 and v3): the matcher
/// `IsNear(expected, rel_tol, abs_tol)` and the checks `ROLLKIN_CHECK_OBJECTIVE(f, c, m)`,
/// `ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(f, c, m)` (c: a `Contact` or, for the first, a
/// `SphereContact`). The trajectory checker's macro is in testing/catch2_trajectory.hpp.
///
/// **Example**:
/// ```cpp
/// REQUIRE_THAT(rollkin::rolling_type3(c, m).value(), rollkin::check::IsNear(expected, 1e-12));
/// ROLLKIN_CHECK_OBJECTIVE([](auto& c, auto& m) { return my_rolling(c, m); }, c, m);
/// ```
/// A failed check reads, with the report as Catch2's expansion:
/// ```
/// CHECK( ::rollkin::check::objectivity_defect([](auto& c, auto& m) { ... }, c, m) )
/// with expansion:
///   NOT objective: relative defect 0.192 (..., seed 20261212)
///     worst superposed rigid motion: trial 17 (random): rotation dOmega = [...], ...
/// ```

#if __has_include(<catch2/matchers/catch_matchers.hpp>)
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers.hpp>
#define ROLLKIN_CATCH_MATCHER_BASE Catch::Matchers::MatcherBase
#else
#include <catch2/catch.hpp>
#define ROLLKIN_CATCH_MATCHER_BASE Catch::MatcherBase
#endif

#include <string>

#include "../testing.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace check {

/// @brief Catch2 matcher for `near(actual, expected, rel_tol, abs_tol)`.
template <class T>
class NearMatcher : public ROLLKIN_CATCH_MATCHER_BASE<T> {
 public:
  NearMatcher(T expected, double rel_tol, double abs_tol)
      : expected_(std::move(expected)), rel_(rel_tol), abs_(abs_tol) {}
  bool match(const T& actual) const override {
    last_ = near(actual, expected_, rel_, abs_).message;
    return near(actual, expected_, rel_, abs_).ok;
  }
  std::string describe() const override { return "is near the expected value; " + last_; }

 private:
  T expected_;
  double rel_, abs_;
  mutable std::string last_;
};

/// @brief `REQUIRE_THAT(actual, IsNear(expected, rel_tol, abs_tol))`; `actual` must have the
/// type of `expected` once evaluated (e.g. both `Eigen::Vector3d`, or both `double`).
template <class T>
auto IsNear(const T& expected, double rel_tol, double abs_tol = 0.0) {
  if constexpr (detail::is_eigen_v<T>) {
    using P = typename T::PlainObject;
    return NearMatcher<P>(P(expected), rel_tol, abs_tol);
  } else {
    return NearMatcher<T>(expected, rel_tol, abs_tol);
  }
}

}  // namespace check
ROLLKIN_END_NAMESPACE

/// `ROLLKIN_CHECK_OBJECTIVE(f, c, m [, options])`: fails the current Catch2 test case unless
/// measure `f` is objective at (c, m). The failure shows the call with the user's arguments and,
/// as its expansion, the report: the defect, the worst superposed motion (seed, trial, rotation,
/// spin about n, translation) and the values before and after it.
#define ROLLKIN_CHECK_OBJECTIVE(...) CHECK(::rollkin::check::objectivity_defect(__VA_ARGS__))

/// `ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(f, c, m [, options])`: as above, with the worst
/// shifts of the reference points.
#define ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(...) \
  CHECK(::rollkin::check::reference_point_defect(__VA_ARGS__))

/// The trajectory checker's macro lives in testing/catch2_trajectory.hpp (which includes this
/// header), so that an instantaneous check does not compile the trajectory checker; until it is
/// included, using the macro stops the build with this message.
#ifndef ROLLKIN_CHECK_OBJECTIVE_OVER_TIME
#define ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(...)                  \
  static_assert(sizeof(#__VA_ARGS__) == 0,                      \
                "ROLLKIN_CHECK_OBJECTIVE_OVER_TIME needs "     \
                "#include <rollkin/testing/catch2_trajectory.hpp>")
#endif

#pragma once
/// @file testing/catch2.hpp
/// @brief Thin Catch2 adapter of the objectivity toolkit (v2.13 and v3): the matcher
/// `IsNear(expected, rel_tol, abs_tol)` and the checks `ROLLKIN_CHECK_OBJECTIVE(f, c, m)`,
/// `ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(f, c, m)`.
///
/// **Example**:
/// ```cpp
/// REQUIRE_THAT(rollkin::rolling_type3(c, m).value(), rollkin::testing::IsNear(expected, 1e-12));
/// ROLLKIN_CHECK_OBJECTIVE([](auto& c, auto& m) { return my_rolling(c, m); }, c, m);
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
namespace testing {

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

}  // namespace testing
ROLLKIN_END_NAMESPACE

/// `ROLLKIN_CHECK_OBJECTIVE(f, c, m [, options])`: fails the current Catch2 test case unless
/// measure `f` is objective at (c, m); prints the worst superposed motion and the values.
#define ROLLKIN_CHECK_OBJECTIVE(...)                                               \
  do {                                                                                      \
    const auto rollkin_report_ = ::rollkin::testing::objectivity_defect(__VA_ARGS__); \
    INFO(rollkin_report_.message());                                                        \
    CHECK(rollkin_report_.ok);                                                              \
  } while (false)

/// `ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(f, c, m [, options])`.
#define ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(...)                                  \
  do {                                                                                           \
    const auto rollkin_report_ = ::rollkin::testing::reference_point_defect(__VA_ARGS__); \
    INFO(rollkin_report_.message());                                                             \
    CHECK(rollkin_report_.ok);                                                                   \
  } while (false)

// ---- Objectivity over time (testing/trajectory.hpp): incremental contact laws.
#include "trajectory.hpp"

/// `ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(model [, options])`: fails the current Catch2 test case
/// unless the incremental contact law `model` is objective over time on the trajectory
/// checker's seeded trajectories (`trajectory_check`; at least in the limit dt → 0, or exactly
/// with `options.require_exact`); prints the defect, order and worst step of every trajectory.
#define ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(...)                                         \
  do {                                                                                 \
    const auto rollkin_traj_report_ = ::rollkin::testing::trajectory_check(__VA_ARGS__); \
    INFO(rollkin_traj_report_.message());                                              \
    CHECK(rollkin_traj_report_.ok);                                                    \
  } while (false)

#pragma once
/// @file testing/gtest.hpp
/// @brief Thin GoogleTest adapter of the objectivity toolkit: predicates returning
/// `::testing::AssertionResult`, for `EXPECT_TRUE(...)` / `ASSERT_TRUE(...)`.
///
/// **Example**:
/// ```cpp
/// EXPECT_TRUE(rollkin::testing::gtest::IsObjective(my_rolling, c, m));
/// EXPECT_TRUE(rollkin::testing::gtest::IsNear(actual, expected, 1e-12));
/// ```

#include <gtest/gtest.h>

#include "../testing.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace testing {
namespace gtest {

/// @brief Success iff `near(actual, expected, rel_tol, abs_tol)`, with its message.
template <class A, class B>
::testing::AssertionResult IsNear(const A& actual, const B& expected, double rel_tol,
                                  double abs_tol = 0.0) {
  const NearResult r = near(actual, expected, rel_tol, abs_tol);
  return r.ok ? ::testing::AssertionSuccess() << r.message
              : ::testing::AssertionFailure() << r.message;
}

/// @brief Success iff measure `f` is objective at (c, m) (see `objectivity_defect`).
template <class F, class S, int D>
::testing::AssertionResult IsObjective(F&& f, const Contact<S, D>& c, const PairMotion<S, D>& m,
                                       const CheckOptions& options = {}) {
  const auto r = objectivity_defect(f, c, m, options);
  return r.ok ? ::testing::AssertionSuccess() << r.message()
              : ::testing::AssertionFailure() << r.message();
}

/// @brief Success iff measure `f` does not depend on the choice of reference points.
template <class F, class S, int D>
::testing::AssertionResult IsReferencePointIndependent(F&& f, const Contact<S, D>& c,
                                                       const PairMotion<S, D>& m,
                                                       const CheckOptions& options = {}) {
  const auto r = reference_point_defect(f, c, m, options);
  return r.ok ? ::testing::AssertionSuccess() << r.message()
              : ::testing::AssertionFailure() << r.message();
}

}  // namespace gtest
}  // namespace testing
ROLLKIN_END_NAMESPACE

// ---- Objectivity over time (testing/trajectory.hpp): incremental contact laws.
#include "trajectory.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace testing {
namespace gtest {

/// @brief Success iff the incremental contact law `model` is objective over time on the
/// trajectory checker's trajectories (`trajectory_check`), with the report as its message.
template <class Model>
::testing::AssertionResult IsObjectiveOverTime(const Model& model,
                                               const TrajectoryOptions& options = {}) {
  const auto r = trajectory_check(model, options);
  return r.ok ? ::testing::AssertionSuccess() << r.message()
              : ::testing::AssertionFailure() << r.message();
}

}  // namespace gtest
}  // namespace testing
ROLLKIN_END_NAMESPACE

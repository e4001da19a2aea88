#pragma once
/// @file testing/gtest_trajectory.hpp
/// @brief GoogleTest adapter of the trajectory checker (testing/trajectory.hpp), apart from
/// testing/gtest.hpp (which it includes) so that instantaneous checks do not compile it.
///
/// **Example**: `EXPECT_TRUE(rollkin::check::gtest::IsObjectiveOverTime(MySpring{}));`

#include "gtest.hpp"
#include "trajectory.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace check {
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
}  // namespace check
ROLLKIN_END_NAMESPACE

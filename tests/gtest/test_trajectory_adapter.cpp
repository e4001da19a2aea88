// The GoogleTest adapter of the trajectory checker (rollkin/testing/gtest.hpp,
// IsObjectiveOverTime) on a known-good and a known-bad model (tests/audit/peer_models.hpp).
#include <gtest/gtest.h>

#include <rollkin/testing/gtest_trajectory.hpp>

#include "audit/peer_models.hpp"

TEST(ObjectivityOverTime, RollkinStepRotationIsExact) {
  rollkin::check::TrajectoryOptions o;
  o.require_exact = true;
  EXPECT_TRUE(rollkin::check::gtest::IsObjectiveOverTime(audit::Rollkin<audit::Inc::exact, audit::Frame::step>{}, o));
}

TEST(ObjectivityOverTime, ProjectionIsNot) {
  EXPECT_FALSE(rollkin::check::gtest::IsObjectiveOverTime(audit::LammpsHookeHistory<audit::Inc::rate>{}));
}

#pragma once
/// @file testing/catch2_trajectory.hpp
/// @brief Catch2 adapter of the trajectory checker (testing/trajectory.hpp), apart from
/// testing/catch2.hpp (which it includes) so that instantaneous checks do not compile it:
/// `ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(model [, options])`.
///
/// **Example**: `ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(MySpring{});`

#include "catch2.hpp"
#include "trajectory.hpp"

/// `ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(model [, options])`: fails the current Catch2 test case
/// unless the incremental contact law `model` is objective over time on the trajectory
/// checker's seeded trajectories (`trajectory_check`; at least in the limit dt → 0, or exactly
/// with `options.require_exact`). The failure shows the call and, as its expansion, the report:
/// the defect, orders and growth of every trajectory.
#undef ROLLKIN_CHECK_OBJECTIVE_OVER_TIME
#define ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(...) CHECK(::rollkin::check::trajectory_check(__VA_ARGS__))

#pragma once
/// @file testing/gtest.hpp
/// @brief Thin GoogleTest adapter of the objectivity toolkit: predicates returning
/// `::testing::AssertionResult`, for `EXPECT_TRUE(...)` / `ASSERT_TRUE(...)`; on failure
/// GoogleTest prints the call and the report. The toolkit's namespace is `rollkin::check`, so
/// `using namespace rollkin;` leaves GoogleTest's `testing::` unambiguous. The trajectory
/// checker's predicate is in testing/gtest_trajectory.hpp.
///
/// **Example**:
/// ```cpp
/// EXPECT_TRUE(rollkin::check::gtest::IsObjective(my_rolling, c, m));
/// EXPECT_TRUE(rollkin::check::gtest::IsNear(actual, expected, 1e-12));
/// ```

#include <gtest/gtest.h>

#include "../testing.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace check {
namespace gtest {

/// @brief Success iff `near(actual, expected, rel_tol, abs_tol)`, with its message.
template <class A, class B>
::testing::AssertionResult IsNear(const A& actual, const B& expected, double rel_tol,
                                  double abs_tol = 0.0) {
  const NearResult r = near(actual, expected, rel_tol, abs_tol);
  return r.ok ? ::testing::AssertionSuccess() << r.message
              : ::testing::AssertionFailure() << r.message;
}

/// @brief Success iff measure `f` is objective at (c, m) (see `objectivity_defect`; c: a
/// `Contact` or a `SphereContact`).
template <class F, class C, class S, int D>
::testing::AssertionResult IsObjective(F&& f, const C& c, const PairMotion<S, D>& m,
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
}  // namespace check
ROLLKIN_END_NAMESPACE

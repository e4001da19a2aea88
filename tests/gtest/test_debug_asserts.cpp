// "Debug builds assert; release builds report" (docs/api.md, Bad input): the unchecked fast
// paths assert their preconditions when NDEBUG is not defined, while the checked factories
// report the same inputs through a Status in every build.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <rollkin/rollkin.hpp>

namespace {
using V3 = Eigen::Vector3d;
const V3 e3(0, 0, 1);

rollkin::Contact<double, 3> unchecked_with_normal(const V3& n) {
  return rollkin::Contact<double, 3>::unchecked(V3(0, 0, -1), V3(0, 0, 1), V3::Zero(), n,
                                                rollkin::sphere_curvature(1.0, e3),
                                                rollkin::sphere_curvature(1.0, e3));
}
}  // namespace

TEST(BadInputPolicy, CheckedFactoryReportsInEveryBuild) {
  const auto c = rollkin::make_contact(V3(0, 0, -1), V3(0, 0, 1), V3::Zero(), V3(0, 0, 2),
                                       rollkin::sphere_curvature(1.0, e3),
                                       rollkin::sphere_curvature(1.0, e3));
  EXPECT_EQ(c.status(), rollkin::Status::non_unit_normal);
  EXPECT_THROW(c.value(), rollkin::Error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto m = rollkin::make_motion(V3(nan, 0, 0), V3::Zero(), V3::Zero(), V3::Zero());
  EXPECT_EQ(m.status(), rollkin::Status::non_finite_input);
}

#ifdef NDEBUG
TEST(BadInputPolicy, ReleaseBuildDoesNotAssert) {
  // Release: no assertion; the unchecked path trusts its caller (validate() tells the truth).
  const auto c = unchecked_with_normal(V3(0, 0, 2));
  using C = rollkin::Contact<double, 3>;
  const rollkin::Status s = C::validate(c.x_p(), c.x_q(), c.x_c(), c.n(), c.K_p(), c.K_q());
  EXPECT_EQ(s, rollkin::Status::non_unit_normal);
}
#else
TEST(BadInputPolicyDeathTest, DebugBuildAssertsOnUncheckedContact) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(unchecked_with_normal(V3(0, 0, 2)), "invalid contact geometry");
}
TEST(BadInputPolicyDeathTest, DebugBuildAssertsOnNonFiniteMotion) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto c = unchecked_with_normal(e3);
  const rollkin::PairMotion<double, 3> m{V3(std::nan(""), 0, 0), V3::Zero(), V3::Zero(), V3::Zero()};
  EXPECT_DEATH(rollkin::deformation(c, m), "non-finite motion");
}
#endif

// The common `using namespace rollkin;` next to GoogleTest: unqualified `testing::` is still
// GoogleTest's (the toolkit is rollkin::check, not rollkin::testing), and the gtest adapter
// takes a SphereContact and `auto&` measures.
#include <gtest/gtest.h>

#include <rollkin/rollkin.hpp>
#include <rollkin/testing/gtest.hpp>

#include <type_traits>

using namespace rollkin;

namespace {
class UsingNamespaceRollkin : public testing::Test {  // would be ambiguous with a rollkin::testing
 protected:
  const Eigen::Vector3d n = Eigen::Vector3d(2, -1, 2) / 3;
  const SphereContact<double, 3> sc = make_sphere_contact(Eigen::Vector3d(0.1, 0.2, 0.3),
                                                          Eigen::Vector3d(0.1, 0.2, 0.3) + 2.9 * n, 1.0, 2.0).value();
  const PairMotion<double, 3> m{Eigen::Vector3d(1e-3, -2e-3, 5e-4), Eigen::Vector3d(-5e-4, 1e-3, 2e-3),
                                Eigen::Vector3d(2e-3, 1e-3, -1e-3), Eigen::Vector3d(-1e-3, 3e-3, 1e-3)};
};
}  // namespace

TEST_F(UsingNamespaceRollkin, TestingIsGoogleTest) {
  static_assert(std::is_same_v<testing::AssertionResult, ::testing::AssertionResult>);
  const testing::AssertionResult r =
      check::gtest::IsObjective([](auto& c, auto& mm) { return rolling_type3(c, mm); }, sc, m);
  EXPECT_TRUE(r);
  EXPECT_TRUE(check::gtest::IsObjective([](auto& c, auto& mm) { return rolling_type3(c, mm); }, sc.contact(), m));
  EXPECT_TRUE(check::gtest::IsReferencePointIndependent([](auto& c, auto& mm) { return rolling_type3(c, mm); },
                                                        sc.contact(), m));
}

TEST_F(UsingNamespaceRollkin, SphereMeasureFromRadiiNotObjective) {
  // the mean surface velocity ½(dθ^p × r^p + dθ^q × r^q), from the sphere contact's lever arms
  const auto mean = [](auto& c, auto& mm) {
    return Eigen::Vector3d((mm.dth_p.cross(c.r_p()) + mm.dth_q.cross(c.r_q())) / 2);
  };
  const testing::AssertionResult r = check::gtest::IsObjective(mean, sc, m);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("NOT objective"), std::string::npos) << r.message();
  EXPECT_NE(std::string(r.message()).find("worst superposed rigid motion: trial"), std::string::npos) << r.message();
}

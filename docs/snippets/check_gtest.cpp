// docs/unit-checking.md: the GoogleTest adapter (link -lgtest -lgtest_main -pthread).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing/gtest.hpp>

using C3 = rollkin::Contact<double, 3>;
using M3 = rollkin::PairMotion<double, 3>;
using Eigen::Vector3d;

namespace {
C3 two_spheres(double rho_p, double rho_q) {
  const Vector3d n = Vector3d(0.2, -0.4, 0.9).normalized(), x_c(0.3, -0.1, 0.2);
  return rollkin::make_contact(Vector3d(x_c - rho_p * n), Vector3d(x_c + rho_q * n), x_c, n,
                               rollkin::sphere_curvature(rho_p, n),
                               rollkin::sphere_curvature(rho_q, n))
      .value();
}
const M3 motion{Vector3d(1e-3, -2e-3, 5e-4), Vector3d(-5e-4, 1e-3, 2e-3),
                Vector3d(2e-3, 1e-3, -1e-3), Vector3d(-1e-3, 3e-3, 1e-3)};
}  // namespace

TEST(Rolling, Type3IsObjective) {
  const auto type3 = [](const C3& c, const M3& m) { return rollkin::rolling_type3(c, m); };
  EXPECT_TRUE(rollkin::check::gtest::IsObjective(type3, two_spheres(1.0, 2.0), motion));
  EXPECT_TRUE(rollkin::check::gtest::IsReferencePointIndependent(type3, two_spheres(1.0, 2.0), motion));
}

TEST(Rolling, TangentialAverageIsNotObjective) {
  const auto avr = [](const C3& c, const M3& m) {
    return rollkin::tangential_average(c, m, rollkin::tangent_basis(c.n()).t1());
  };
  EXPECT_FALSE(rollkin::check::gtest::IsObjective(avr, two_spheres(1.0, 2.0), motion));
}

TEST(Rolling, SphereClosedForm) {
  const C3 c = two_spheres(1.0, 2.0);
  const Vector3d expected = 2.0 / 3.0 * rollkin::relative_rotation(c, motion).cross(c.n()) -
                            1.0 / 6.0 * rollkin::tangential_deformation(c, motion);
  EXPECT_TRUE(rollkin::check::gtest::IsNear(rollkin::rolling_type3(c, motion).value(), expected,
                                              1e-12, 1e-18));
}

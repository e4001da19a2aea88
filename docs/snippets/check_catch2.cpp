// docs/unit-checking.md: the Catch2 adapter (link Catch2WithMain; works with v2.13 and v3).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing/catch2.hpp>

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

// The measure under test.
Vector3d my_rolling(const C3& c, const M3& m) {
  return c.projector() * (m.dth_p.cross(c.r_p()) + m.dth_q.cross(c.r_q())) / 2;
}
}  // namespace

TEST_CASE("Type 3 rolling is objective and reference-point independent", "[rolling]") {
  const C3 c = two_spheres(1.0, 2.0);
  const auto type3 = [](const C3& c, const M3& m) { return rollkin::rolling_type3(c, m); };
  ROLLKIN_CHECK_OBJECTIVE(type3, c, motion);
  ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(type3, c, motion);
}

TEST_CASE("Type 3 rolling of spheres has the closed form", "[rolling]") {
  const C3 c = two_spheres(1.0, 2.0);
  const Vector3d expected = 2.0 / 3.0 * rollkin::relative_rotation(c, motion).cross(c.n()) -
                            1.0 / 6.0 * rollkin::tangential_deformation(c, motion);
  REQUIRE_THAT(rollkin::rolling_type3(c, motion).value(),
               rollkin::check::IsNear(expected, 1e-12, 1e-18));
}

TEST_CASE("my_rolling is objective only for equal radii", "[rolling]") {
  ROLLKIN_CHECK_OBJECTIVE(my_rolling, two_spheres(1.0, 1.0), motion);
  // A non-objective measure: use the report directly to assert the failure.
  const auto report = rollkin::check::objectivity_defect(my_rolling, two_spheres(1.0, 2.0), motion);
  INFO(report.message());
  CHECK_FALSE(report.ok);
}

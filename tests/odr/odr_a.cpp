// ODR test, first TU: includes the umbrella and the testing helpers (as odr_b.cpp does) and is
// linked with odr_b.cpp. A non-inline function, variable or full specialisation defined in a
// header would be defined twice and fail the link.
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "odr.hpp"

double rollkin_odr_a() {
  // Unit spheres touching at x = 1; q spins about the normal by 0.25: twist = 0.25.
  const Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d K = rollkin::sphere_curvature(1.0, n);
  const rollkin::Contact<double, 3> c =
      rollkin::make_contact(Eigen::Vector3d::Zero(), 2.0 * n, n, n, K, K).value();
  const rollkin::PairMotion<double, 3> m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                         Eigen::Vector3d::Zero(), 0.25 * n};
  return rollkin::twist(c, m);
}

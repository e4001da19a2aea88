// ODR test, second TU (see odr_a.cpp).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "odr.hpp"

double rollkin_odr_b() {
  // The same contact seen from q (n → −n): twist is order-free, so it is again 0.25.
  const Eigen::Vector3d n = -Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d K = rollkin::sphere_curvature(1.0, n);
  const rollkin::Contact<double, 3> c =
      rollkin::make_contact(2.0 * Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(),
                            Eigen::Vector3d::UnitX(), n, K, K)
          .value();
  const rollkin::PairMotion<double, 3> m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                         -0.25 * n, Eigen::Vector3d::Zero()};
  return rollkin::twist(c, m);
}

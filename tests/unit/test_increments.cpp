// increments.hpp: the finite-increment helpers (theory §10).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include <cmath>

#include "support/catch.hpp"

TEST_CASE("rotation_increment is the log map of R1 R0^T", "[increments]") {
  rollkin::check::Random rng(7);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d a = rng.vector<Eigen::Vector3d>();
    const Eigen::Vector3d w = 2.5 * rng.vector<Eigen::Vector3d>().normalized() * std::abs(rng.uniform());
    const Eigen::Matrix3d R0 = Eigen::AngleAxisd(a.norm(), a.normalized()).toRotationMatrix();
    const Eigen::Matrix3d R1 = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * R0;
    const Eigen::Vector3d d = rollkin::rotation_increment(R0, R1);
    CHECK((d - w).norm() <= 1e-12);
  }
  CHECK(rollkin::rotation_increment(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()).norm() == 0.0);
}

TEST_CASE("angle_increment wraps to the interval from -pi to pi", "[increments]") {
  CHECK(rollkin::angle_increment(0.1, 0.3) == Catch::Approx(0.2).epsilon(1e-14));
  CHECK(rollkin::angle_increment(3.1, -3.1) == Catch::Approx(2 * M_PI - 6.2).epsilon(1e-12));
  CHECK(rollkin::angle_increment(-3.1, 3.1) == Catch::Approx(6.2 - 2 * M_PI).epsilon(1e-12));
  CHECK(rollkin::angle_increment(1.0f, 1.5f) == Catch::Approx(0.5f).epsilon(1e-6));
}

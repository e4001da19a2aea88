// A program built against rollkin as a user would: through the installed CMake package, through
// add_subdirectory() of the source tree, or with plain `c++ $(pkg-config --cflags rollkin)`.
// Returns nonzero on any failure.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <rollkin/rollkin.hpp>

#ifndef ROLLKIN_EXPECTED_VERSION
#error "compile with -DROLLKIN_EXPECTED_VERSION=\"<major.minor.patch>\""
#endif

#if ROLLKIN_VERSION != \
    ROLLKIN_VERSION_MAJOR * 10000 + ROLLKIN_VERSION_MINOR * 100 + ROLLKIN_VERSION_PATCH
#error "ROLLKIN_VERSION is inconsistent with its components"
#endif

int main() {
  int failures = 0;
  if (std::strcmp(ROLLKIN_VERSION_STRING, ROLLKIN_EXPECTED_VERSION) != 0) {
    std::printf("version mismatch: header %s, package %s\n", ROLLKIN_VERSION_STRING,
                ROLLKIN_EXPECTED_VERSION);
    ++failures;
  }

  // Two unit spheres touching at x = 1, q spinning about the normal: twist = dθ^rel·n = 0.25.
  const Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d K = rollkin::sphere_curvature(1.0, n);
  const auto contact = rollkin::make_contact(Eigen::Vector3d::Zero(), 2.0 * n, n, n, K, K);
  if (!contact.ok()) {
    std::printf("make_contact failed\n");
    return 1;
  }
  const rollkin::PairMotion<double, 3> m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                         Eigen::Vector3d::Zero(), 0.25 * n};
  const double twist = rollkin::twist(contact.value(), m);
  if (std::abs(twist - 0.25) > 1e-12) {
    std::printf("twist = %.17g, expected 0.25\n", twist);
    ++failures;
  }

  std::printf("rollkin %s consumer: %s\n", ROLLKIN_VERSION_STRING, failures ? "FAILED" : "ok");
  return failures == 0 ? 0 : 1;
}

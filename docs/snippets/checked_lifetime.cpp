// docs/api.md "Checked and temporaries": value() on a named Checked returns a reference into
// it; on a temporary it moves the value out, so binding a const reference is safe too.
#include <rollkin/rollkin.hpp>

#include <cstdio>

int main() {
  using Eigen::Vector3d;
  const Vector3d n(0, 0, 1);
  // Fine: a copy of the value (the temporary Checked dies at the end of the statement).
  const auto c1 = rollkin::make_contact(Vector3d(0, 0, 0), Vector3d(0, 0, 3), Vector3d(0, 0, 1), n,
                                        rollkin::sphere_curvature(1.0, n),
                                        rollkin::sphere_curvature(2.0, n))
                      .value();
  // Fine: keep the Checked in a named variable, then refer into it.
  const auto checked = rollkin::make_contact(Vector3d(0, 0, 0), Vector3d(0, 0, 3), Vector3d(0, 0, 1),
                                             n, rollkin::sphere_curvature(1.0, n),
                                             rollkin::sphere_curvature(2.0, n));
  const rollkin::Contact<double, 3>& c2 = checked.value();
  // Also fine: a const reference to the value moved out of the temporary (lifetime extended).
  const auto& c3 = rollkin::make_contact(Vector3d(0, 0, 0), Vector3d(0, 0, 3), Vector3d(0, 0, 1), n,
                                         rollkin::sphere_curvature(1.0, n),
                                         rollkin::sphere_curvature(2.0, n))
                       .value();
  std::printf("x_q: %g %g %g\n", c1.x_q()(2), c2.x_q()(2), c3.x_q()(2));
  return (c1.x_q()(2) == 3 && c2.x_q()(2) == 3 && c3.x_q()(2) == 3) ? 0 : 1;
}

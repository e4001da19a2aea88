#pragma once
/// The driver's frictionless, undamped two-body collisions (ellipses in 2D, spheroids in 3D):
/// what one run measured, and the check shared by both dimensions that the step conserves
/// energy to O(dt²) and the momenta to rounding.

#include <algorithm>

#include "support/catch.hpp"

namespace dem_test {

/// What one collision run measured.
struct Collision {
  double energy_error = 0;  ///< max |E − E0| over the run
  double max_overlap = 0;
  double momentum_error = 0, angular_momentum_error = 0;
  double turned = 0;  ///< rotation angle of p over the run
};

/// Runs `collide(dt)` at dt = 4e-4, 1e-4, 2.5e-5 over the same time: the bodies collide
/// (overlap > 1e-3) and rotate, momentum and angular momentum are kept to rounding, and the
/// energy error over dt² stays within a band (the stiffness jumps at δ = 0 inside a step, so not
/// exactly 4× per halving): second order.
template <class Collide>
void check_collision_second_order(const char* what, Collide collide) {
  const double dts[3] = {4e-4, 1e-4, 2.5e-5};
  double scaled[3];
  for (int k = 0; k < 3; ++k) {
    const Collision c = collide(dts[k]);
    CAPTURE(what, dts[k], c.energy_error, c.max_overlap, c.momentum_error, c.angular_momentum_error);
    CHECK(c.max_overlap > 1e-3);  // they did collide
    CHECK(c.turned > 0.05);       // and rotate
    CHECK(c.momentum_error < 1e-12);
    CHECK(c.angular_momentum_error < 1e-11);
    scaled[k] = c.energy_error / (dts[k] * dts[k]);
    WARN(what << " collision through System::step, dt " << dts[k] << ": max |E - E0| "
              << c.energy_error << " (/dt^2: " << scaled[k] << "), peak overlap " << c.max_overlap
              << ", momentum " << c.momentum_error << ", angular momentum "
              << c.angular_momentum_error);
  }
  const double lo = std::min({scaled[0], scaled[1], scaled[2]});
  const double hi = std::max({scaled[0], scaled[1], scaled[2]});
  CHECK(hi < 2.5 * lo);
}

}  // namespace dem_test

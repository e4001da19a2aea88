// docs/api.md "Scalar and Dim": the same calls for float 2D disks, long double 3D spheres and
// an automatic-differentiation scalar (derivative of Type 3 rolling w.r.t. a radius).
#include <rollkin/rollkin.hpp>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <cstdio>

int main() {
  int failures = 0;

  // ---- float, Dim = 2: meshing gears (docs/theory.md §11.1), Type 3 = -a*omega = -0.01.
  {
    using V = Eigen::Vector2f;
    const V n(1, 0);
    const auto c = rollkin::make_contact(V(0, 0), V(3, 0), V(1, 0), n,
                                         rollkin::sphere_curvature(1.0f, n),
                                         rollkin::sphere_curvature(2.0f, n));
    const auto m = rollkin::make_motion(V::Zero(), V::Zero(), 0.01f, -0.005f);  // scalar rotations
    const Eigen::Vector2f u3 = rollkin::rolling_type3(c.value(), m.value()).value();
    const float along_t = u3.dot(rollkin::tangent_basis(n).t1());  // t = perp(n) = e2
    std::printf("float 2D gears: Type 3 along t = %.7f (expected -0.01)\n", along_t);
    failures += std::abs(along_t + 0.01f) > 1e-6f;
  }

  // ---- long double, Dim = 3: sphere rolling on a fixed sphere (docs/theory.md §11.2).
  {
    using V = Eigen::Matrix<long double, 3, 1>;
    const V n(0, 0, 1);
    const auto c = rollkin::make_contact(V(0, 0, 0), V(0, 0, 1.5L), V(0, 0, 1), n,
                                         rollkin::sphere_curvature(1.0L, n),
                                         rollkin::sphere_curvature(0.5L, n));
    const long double dx = 1e-3L;
    const auto m = rollkin::make_motion(V::Zero(), V(dx, 0, 0), V::Zero(), V(0, dx / 0.5L, 0));
    const V u3 = rollkin::rolling_type3(c.value(), m.value()).value();
    std::printf("long double 3D: Type 3 = %.18Lf e1 (expected 2/3 * 1e-3)\n", u3(0));
    failures += std::abs(u3(0) - dx * 2 / 3) > 1e-18L;
  }

  // ---- AutoDiffScalar: d(Type 3)/d(rho_q) for two spheres rolling without slip.
  // Type 3 = R* (dθ^rel × n), R* = ρp ρq/(ρp + ρq), so d/dρq = ρp²/(ρp+ρq)² · (dθ^rel × n).
  {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
    using V = Eigen::Matrix<AD, 3, 1>;
    const AD rho_p(1.0), rho_q(2.0, 1, 0);  // seed the derivative direction on rho_q
    const V n(AD(0), AD(0), AD(1));
    const V x_p(AD(0), AD(0), AD(0));
    const V x_q = (rho_p + rho_q) * n;
    const V x_c = rho_p * n;
    const auto c = rollkin::make_contact(x_p, x_q, x_c, n, rollkin::sphere_curvature(rho_p, n),
                                         rollkin::sphere_curvature(rho_q, n));
    // q rolls on p without slip: its contact point is at rest, du^q = -dθ^q × r^q.
    const V dth_q(AD(0), AD(0.03), AD(0));
    const V r_q = x_c - x_q;
    const V du_q = -dth_q.cross(r_q);
    const auto m = rollkin::make_motion(V::Zero(), du_q, V::Zero(), dth_q);
    const V u3 = rollkin::rolling_type3(c.value(), m.value()).value();
    const double expected = 1.0 / 9.0 * 0.03;  // ρp²/(ρp+ρq)² · |dθ^rel × n|
    std::printf("AutoDiff: Type 3 x = %.6f (expected 0.02), d/d(rho_q) = %.9f (expected %.9f)\n",
                u3(0).value(), u3(0).derivatives()(0), expected);
    failures += std::abs(u3(0).derivatives()(0) - expected) > 1e-15;
  }
  return failures;
}

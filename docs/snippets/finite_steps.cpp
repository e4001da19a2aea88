// docs/theory.md "Finite increments": mid-step geometry and the rotation log map.
// Sphere q (radius b) rolls without slip over a fixed sphere p (radius a) through the angle
// PHI about p's centre. The contact point then travels a*PHI over p's surface; the sum of the
// per-step Type 3 magnitudes converges to it as h^2.
#include <rollkin/rollkin.hpp>

#include <cmath>
#include <cstdio>

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// Rotation increment of a finite step: the rotation vector of R_{k+1} R_kᵀ (log map).
Vector3d rotation_increment(const Matrix3d& R0, const Matrix3d& R1) {
  const AngleAxisd aa(R1 * R0.transpose());
  return aa.angle() * aa.axis();
}

double travelled(int steps, double a, double b, double PHI) {
  auto centre_q = [&](double phi) { return Vector3d((a + b) * std::sin(phi), 0, (a + b) * std::cos(phi)); };
  // No slip: q turns by (a+b)/b times the angle of its centre about e2.
  auto orient_q = [&](double phi) { return AngleAxisd((a + b) / b * phi, Vector3d::UnitY()).toRotationMatrix(); };
  double sum = 0;
  for (int k = 0; k < steps; ++k) {
    const double phi0 = PHI * k / steps, phi1 = PHI * (k + 1) / steps;
    const Vector3d xq0 = centre_q(phi0), xq1 = centre_q(phi1);
    // Mid-step geometry: from the mid-step positions.
    const Vector3d x_p = Vector3d::Zero(), x_q = (xq0 + xq1) / 2;
    const Vector3d n = (x_q - x_p).normalized();
    const Vector3d x_c = x_p + a * n;
    const auto c = rollkin::make_contact(x_p, x_q, x_c, n, rollkin::sphere_curvature(a, n),
                                         rollkin::sphere_curvature(b, n)).value();
    // Finite increments: Δx and log(R_{k+1} R_kᵀ).
    const rollkin::PairMotion<double, 3> m{Vector3d::Zero(), xq1 - xq0, Vector3d::Zero(),
                                           rotation_increment(orient_q(phi0), orient_q(phi1))};
    sum += rollkin::rolling_type3(c, m).value().norm();
  }
  return sum;
}

int main() {
  const double a = 1.0, b = 0.5, PHI = 1.0;
  double prev = 0;
  int failures = 0;
  for (int steps = 4; steps <= 64; steps *= 2) {
    const double err = std::abs(travelled(steps, a, b, PHI) - a * PHI);
    std::printf("steps %3d: |sum Type 3 - a*PHI| = %.3e%s\n", steps, err,
                prev > 0 ? (" (ratio " + std::to_string(prev / err) + ")").c_str() : "");
    if (prev > 0 && std::abs(prev / err - 4) > 0.1) ++failures;  // second order: ratio 4
    prev = err;
  }
  return failures;
}

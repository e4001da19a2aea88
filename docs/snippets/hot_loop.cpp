// docs/api.md "Performance": validate once, then use the unchecked fast paths in the hot loop.
#include <rollkin/rollkin.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
  using Eigen::Map;
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  // A chain of N equal spheres along x, touching, as flat arrays (x, v, omega: 3 per particle).
  const int N = 1000;
  const double rad = 0.5;
  std::vector<double> x(3 * N), v(3 * N), w(3 * N);
  for (int k = 0; k < N; ++k) {
    x[3 * k] = k * 2 * rad;
    x[3 * k + 1] = x[3 * k + 2] = 0;
    for (int d = 0; d < 3; ++d) {
      v[3 * k + d] = 1e-3 * ((k * 7 + d * 3) % 11 - 5);
      w[3 * k + d] = 1e-3 * ((k * 5 + d * 2) % 13 - 6);
    }
  }
  const Vector3d n(1, 0, 0);
  const Matrix3d K = rollkin::sphere_curvature(rad, n);  // the same for every contact here

  double sum_roll = 0, sum_twist = 0;
  for (int k = 0; k + 1 < N; ++k) {  // contact between p = k and q = k + 1
    const Map<const Vector3d> xp(&x[3 * k]), xq(&x[3 * k + 3]);
    const Vector3d xc = xp + rad * n;
    // The caller guarantees validity (unit n, proper K): no checks in release builds,
    // asserts in debug builds. (K^p + K^q)⁺ is still precomputed once per contact.
    const auto c = rollkin::Contact<double, 3>::unchecked(xp, xq, xc, n, K, K);
    // PairMotion is an aggregate; Maps convert directly.
    const rollkin::PairMotion<double, 3> m{Map<const Vector3d>(&v[3 * k]),
                                           Map<const Vector3d>(&v[3 * k + 3]),
                                           Map<const Vector3d>(&w[3 * k]),
                                           Map<const Vector3d>(&w[3 * k + 3])};
    // Checked<T>: value_or_fallback() never throws; equal spheres are never singular.
    sum_roll += rollkin::rolling_type3(c, m).value_or_fallback().norm();
    sum_twist += std::abs(rollkin::twist(c, m));
  }
  std::printf("mean |Type 3| = %.3e, mean |twist| = %.3e over %d contacts\n",
              sum_roll / (N - 1), sum_twist / (N - 1), N - 1);
  return 0;
}

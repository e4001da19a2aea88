// Must not compile: there is no twist mode in 2D, so rollkin::twist rejects a 2D contact at
// compile time. With -DROLLKIN_COMPILE_FAIL_CONTROL the same code is 3D and must compile.
// expect-error: In instantiation of [^\n]*twist\(
// expect-error: include/rollkin/[a-z_/.]+\.hpp:[0-9]+:[0-9]+: error: static assertion failed
#include <rollkin/rollkin.hpp>

#ifdef ROLLKIN_COMPILE_FAIL_CONTROL
constexpr int kDim = 3;
#else
constexpr int kDim = 2;
#endif

using Vec = Eigen::Matrix<double, kDim, 1>;
using Mat = Eigen::Matrix<double, kDim, kDim>;
using Rot = Eigen::Matrix<double, kDim == 2 ? 1 : 3, 1>;

double rollkin_compile_fail_twist_2d() {
  // Two unit spheres/disks touching at x = 1.
  const Vec n = Vec::Unit(0);
  const Vec x_p = Vec::Zero();
  const Vec x_q = 2.0 * n;
  const Mat K_p = rollkin::sphere_curvature(1.0, n);
  const Mat K_q = rollkin::sphere_curvature(1.0, -n);
  const rollkin::Contact<double, kDim> c = rollkin::make_contact(x_p, x_q, n, n, K_p, K_q).value();
  const rollkin::PairMotion<double, kDim> m{Vec::Zero(), Vec::Zero(), Rot::Zero(), Rot::Ones()};
  return rollkin::twist(c, m);
}

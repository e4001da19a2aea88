// classic_contacts: decomposes the worked examples of docs/theory.md (theory §11) and prints
// their modes.
// A small, complete example of the rollkin public API.
#include <rollkin/rollkin.hpp>

#include <cstdio>
#include <string>

namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

template <int D>
void print_modes(const char* name, const rollkin::Contact<double, D>& c,
                 const rollkin::PairMotion<double, D>& m) {
  const auto modes = rollkin::decompose(c, m);
  const auto t3 = rollkin::rolling_type3(c, m);
  const auto t2 = rollkin::rolling_type2_vector(c, m);
  std::printf("%-34s", name);
  const auto& y = modes.value_or_fallback().y;
  for (int i = 0; i < y.size(); ++i) std::printf(" %9.2e", y(i));
  std::printf("\n%-34s |Type3| %.3e  |Type2| %.3e  %s\n", "", t3.value_or_fallback().norm(),
              t2.value_or_fallback().norm(), t3.ok() ? "" : t3.message());
}

}  // namespace

int main() {
  std::printf("rollkin %s — modes of classic contacts (docs/theory.md §11). Columns:\n",
              ROLLKIN_VERSION_STRING);
  std::printf("  2D: d_n d_t roll | dw_c(x y) dOmega      3D: d_n d_t1 d_t2 roll1 roll2 twist | dw_c(3) dOmega(3)\n\n");

  {  // theory §11.1: meshing gears, a = 1 at the origin, b = 2 at (3, 0)
    const V2 n(1, 0);
    const auto c = rollkin::make_contact(V2(0, 0), V2(3, 0), V2(1, 0), n,
                                         rollkin::sphere_curvature(1.0, n),
                                         rollkin::sphere_curvature(2.0, n));
    print_modes("11.1 meshing gears (2D)", c.value(), rollkin::make_motion(V2(0, 0), V2(0, 0), 0.01, -0.005).value());
  }
  {  // theory §11.5: disk sliding on a flat
    const V2 n(0, 1);
    const auto c = rollkin::make_contact(V2(0, -1), V2(0, 1), V2(0, 0), n,
                                         rollkin::plane_curvature<double, 2>(),
                                         rollkin::sphere_curvature(1.0, n));
    print_modes("11.5 disk sliding on a flat (2D)", c.value(),
                rollkin::make_motion(V2(0, 0), V2(2e-3, 0), 0.0, 0.0).value());
  }
  const V3 e3(0, 0, 1);
  {  // theory §11.2: sphere b = 0.5 rolling without slip on a fixed sphere a = 1
    const auto c = rollkin::make_contact(V3(0, 0, 0), V3(0, 0, 1.5), V3(0, 0, 1), e3,
                                         rollkin::sphere_curvature(1.0, e3),
                                         rollkin::sphere_curvature(0.5, e3));
    const double dx = 1e-3;
    print_modes("11.2 sphere rolling on a sphere", c.value(),
                rollkin::PairMotion<double, 3>{V3::Zero(), dx * V3::UnitX(), V3::Zero(), dx / 0.5 * V3::UnitY()});
  }
  {  // theory §11.3: the same sphere rolling on a plane
    const auto c = rollkin::make_contact(V3(0, 0, -1), V3(0, 0, 0.5), V3(0, 0, 0), e3,
                                         rollkin::plane_curvature<double, 3>(),
                                         rollkin::sphere_curvature(0.5, e3));
    const double dx = 1e-3;
    print_modes("11.3 sphere rolling on a plane", c.value(),
                rollkin::PairMotion<double, 3>{V3::Zero(), dx * V3::UnitX(), V3::Zero(), dx / 0.5 * V3::UnitY()});
  }
  {  // theory §11.4: sphere b = 1 rolling inside a spherical cup a = 3
    const auto c = rollkin::make_contact(V3(0, 0, 0), V3(0, 0, -2), V3(0, 0, -3), e3,
                                         rollkin::cup_curvature(3.0, e3),
                                         rollkin::sphere_curvature(1.0, e3));
    const double dx = 1e-3;
    print_modes("11.4 sphere rolling in a cup", c.value(),
                rollkin::PairMotion<double, 3>{V3::Zero(), dx * V3::UnitX(), V3::Zero(), dx * V3::UnitY()});
  }
  {  // theory §11.6 twist and §11.7 approach of two unit spheres
    const auto c = rollkin::make_contact(V3(0, 0, -1), V3(0, 0, 1), V3(0, 0, 0), e3,
                                         rollkin::sphere_curvature(1.0, e3),
                                         rollkin::sphere_curvature(1.0, e3));
    print_modes("11.6 twist", c.value(), rollkin::PairMotion<double, 3>{V3::Zero(), V3::Zero(), V3::Zero(), 3e-3 * e3});
    print_modes("11.7 approach", c.value(), rollkin::PairMotion<double, 3>{V3::Zero(), -1e-4 * e3, V3::Zero(), V3::Zero()});
  }
  {  // flat on flat: Type 3 is undefined; the status says so and the fallback is finite
    const auto c = rollkin::make_contact(V3(0, 0, -1), V3(0, 0, 1), V3(0, 0, 0), e3,
                                         rollkin::plane_curvature<double, 3>(),
                                         rollkin::plane_curvature<double, 3>());
    print_modes("flat block on a flat (singular)", c.value(),
                rollkin::PairMotion<double, 3>{V3::Zero(), 1e-3 * V3::UnitX(), V3::Zero(), V3::Zero()});
  }
  return 0;
}

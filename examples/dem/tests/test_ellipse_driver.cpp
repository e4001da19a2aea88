// Tests of the driver on ellipses (--shape ellipse; system.hpp, force_pass.hpp,
// shapes/ellipse_law.hpp): a frictionless undamped collision of two ellipses through the
// driver's step conserves energy to O(dt²) and momenta to rounding; at aspect 1 the ellipse
// path is the disk path to the solver's tolerance; a small dense packing of elongated ellipses
// runs without any refusal; the shape options are validated; the disk path with the shape
// options given is bitwise the default one.
#include "params_validate.hpp"
#include "placement.hpp"
#include "protocol.hpp"
#include "shapes/ellipse_law.hpp"
#include "cloud_check.hpp"
#include "collision_check.hpp"
#include "driver_test_support.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace dem;

namespace {

/// A random cloud of n particles of the run's shape, compressed to the solid fraction `phi` in
/// `steps` steps (cloud_check.hpp).
Run<2> dense_cloud(const std::string& shape, double aspect, int n, double phi = 0.75,
                   int steps = 400) {
  return dem_test::cloud_2d(shape, aspect, n, phi, steps, "ellipse_cloud");
}

}  // namespace

TEST_CASE("ellipses in the driver: a frictionless undamped collision conserves energy, O(dt^2)",
          "[dem][ellipse]") {
  dem_test::check_collision_second_order("ellipse", [](double dt) {
    return dem_test::collide_2d(dt, false, [](const System<2>& s, std::size_t i, std::size_t j) {
      return shapes::ellipsoid_contact<2>(shapes::ellipse(s.x[i], s.rad[i], s.aspect, s.angle[i]),
                                          shapes::ellipse(s.x[j], s.rad[j], s.aspect, s.angle[j]));
    });
  });
}

TEST_CASE("ellipses in the driver: at aspect 1 the ellipse path is the disk path",
          "[dem][ellipse]") {
  const dem_test::AgainstDisks r = dem_test::aspect1_against_disks("ellipse");
  WARN("aspect 1 against disks over 400 steps (60 particles, up to " << r.contacts
       << " contacts): max |dx| + |dw| = " << r.worst);
  CHECK(r.contacts > 30);
  CHECK(r.worst < 1e-9);
}

TEST_CASE("ellipses in the driver: a dense packing of elongated ellipses runs without refusal",
          "[dem][ellipse]") {
  dem_test::check_dense_packing_2d(
      "ellipse",
      [](const System<2>& s, std::size_t i, std::size_t j, const Vec<2>& shift) {
        return shapes::ellipsoid_contact<2>(
            shapes::ellipse(s.x[i], s.rad[i], s.aspect, s.angle[i]),
            shapes::ellipse(s.x[j] + shift, s.rad[j], s.aspect, s.angle[j]));
      },
      [](const Run<2>&, double) {});
}

TEST_CASE("ellipses in the driver: a checkpoint keeps the orientations", "[dem][ellipse]") {
  Run<2> a = dense_cloud("ellipse", 2, 40);
  for (int k = 0; k < 50; ++k) a.sys.step();
  a.save_checkpoint();
  Run<2> b(a.P, a.dir);
  b.load_checkpoint();
  CHECK(b.sys.ellipses);
  CHECK(b.sys.angle == a.sys.angle);
  CHECK(b.sys.x == a.sys.x);
}

TEST_CASE("the shape options are checked before any work", "[dem][ellipse][params]") {
  const auto refused = [](void (*set)(Params&), const std::string& what) {
    return dem_test::refused_2d(set, what, dem_test::fresh_temp_dir("rollkin_dem_test_ellipse_params"));
  };
  CHECK(refused([](Params& p) { p.shape = "square"; }, "--shape must be one of"));
  CHECK(refused([](Params& p) { p.shape = "ellipse"; p.aspect = 0.9; }, "--aspect must be in [1, 3]"));
  CHECK(refused([](Params& p) { p.shape = "ellipse"; p.aspect = 3.01; }, "--aspect must be in [1, 3]"));
  CHECK(refused([](Params& p) { p.shape = "ellipse"; p.aspect = NAN; }, "--aspect must be in [1, 3]"));
  CHECK(refused([](Params& p) { p.aspect = 2; }, "needs --shape ellipse"));
  CHECK(refused([](Params& p) { p.shape = "ellipse"; p.dim = 0; }, "needs --dim 2"));
  CHECK(refused([](Params& p) { p.shape = "ellipse"; p.dim = 3; }, "needs --dim 2"));
  // the in-situ probe takes ellipses (test_step_paths.cpp)
  CHECK_FALSE(refused([](Params& p) { p.shape = "ellipse"; p.measure_every_step = true; }, ""));
  // the stability limit counts the ellipse's smaller inertia (R² m / I = 4 A²/(1 + A²) > 2)
  Params d, e;
  e.shape = "ellipse";
  e.aspect = 2;
  CHECK(stability_limit(e, 2) < stability_limit(d, 2));
  CHECK(e.physics_signature(2) != d.physics_signature(2));
  CHECK(e.physics_signature(3) == d.physics_signature(3));
}

TEST_CASE("disks with the shape options given are bitwise the default run", "[dem][ellipse]") {
  Run<2> a = dense_cloud("disk", 1, 60);
  Params p = a.P;  // the same, with the shape options left at their defaults
  p.shape = Params{}.shape;
  p.aspect = Params{}.aspect;
  Run<2> b(p, a.dir);
  b.quiet = true;
  b.setup();
  std::mt19937_64 g(7);
  for (auto& v : b.sys.v) v = Vec<2>(uniform01(g) - 0.5, uniform01(g) - 0.5);
  b.sys.Hdot = a.sys.Hdot;
  CHECK(!a.sys.ellipses);
  CHECK(a.sys.angle.empty());
  for (int k = 0; k < 200; ++k) {
    a.sys.step();
    b.sys.step();
  }
  CHECK(std::memcmp(a.sys.x.data(), b.sys.x.data(), a.sys.x.size() * sizeof(Vec<2>)) == 0);
  CHECK(std::memcmp(a.sys.w.data(), b.sys.w.data(), a.sys.w.size() * sizeof(Rot<2>)) == 0);
  CHECK(a.P.physics_signature(2) == b.P.physics_signature(2));
}

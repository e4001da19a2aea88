// Tests of the driver on triaxial ellipsoids (--axes a:b:c; params.hpp's parse_axes and
// axis_divisors, system.hpp, placement.hpp): the placed bodies' semi-axes, mass, principal
// moments, solid volume and stability limit are the closed forms; --axes A:1:1 is --aspect A
// bitwise; a dense triaxial packing runs without refusal; a frictionless undamped triaxial
// collision conserves energy to O(dt²); the options are refused before any work; a checkpoint
// written with other axes is refused.
#include "analysis_test_support.hpp"
#include "ellipsoid_runs.hpp"
#include "params_validate.hpp"
#include "placement.hpp"
#include "protocol.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace dem;

namespace {

/// The tiny preset's 3D run of n ellipsoids of semi-axes in proportion `axes` (or, with axes
/// empty, the spheroids of `aspect`), into a fresh folder of this name (one per test case).
Params triaxial_params(const std::string& axes, double aspect, int n, const std::string& dir) {
  Params p;
  apply_preset("tiny", p);
  p.dim = 3;
  p.n3 = n;
  p.shape = "ellipsoid";
  p.axes = axes;
  p.aspect = aspect;
  p.phi0_3 = 0.3;
  p.out = analysis_test::fresh_dir("triaxial_" + dir);
  return p;
}

}  // namespace

TEST_CASE("triaxial ellipsoids: semi-axes, mass, moments, volume and time step are the closed forms",
          "[dem][ellipsoid][triaxial]") {
  for (const char* axes : {"2:1.5:1", "1:2:1.5"}) {
    const Params p = triaxial_params(axes, 1, 50, "closed");
    validate(p);
    System<3> s;
    place_random<3>(s, p, placement_seed(p.seed, 3));
    std::mt19937_64 g(placement_seed(p.seed, 3));  // the placement's diameters, in its order
    const std::vector<double> diam = draw_diameters(g, p.n3, p.d3_min, p.d3_max);
    const std::array<double, 3> ratio = parse_axes(axes);
    const double scale = 1 / std::cbrt(ratio[0] * ratio[1] * ratio[2]);  // the sphere's volume
    double volume = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double D = diam[k];
      const Vec<3> A = 0.5 * D * scale * Vec<3>(ratio[0], ratio[1], ratio[2]);
      const double m = p.density * 4.0 / 3.0 * M_PI * A.prod();
      const Vec<3> I = m / 5 * Vec<3>(A(1) * A(1) + A(2) * A(2), A(0) * A(0) + A(2) * A(2),
                                      A(0) * A(0) + A(1) * A(1));
      CAPTURE(axes, k, D);
      CHECK((s.body(k).semi_axes - A).norm() < 1e-14 * A.norm());
      CHECK(s.rad[k] == Catch::Approx(A.maxCoeff()).epsilon(1e-14));  // the bounding radius
      CHECK(s.mass[k] == Catch::Approx(p.density * M_PI / 6 * D * D * D).epsilon(1e-14));
      CHECK(s.mass[k] == Catch::Approx(m).epsilon(1e-14));
      CHECK((s.inertia[k] - I).norm() < 1e-13 * I.norm());
      volume += M_PI / 6 * D * D * D;
    }
    CHECK(s.solid_volume() == Catch::Approx(volume).epsilon(1e-13));
    // the largest (lever arm)² m / I over the principal axes: 5 a²/(a² + c²) = 4 at a = 2 c
    const double m_min = p.density * M_PI / 6 * std::pow(p.d3_min, 3);
    CHECK(stability_limit(p, 3) ==
          Catch::Approx(2 / std::sqrt(2 * 12 * (p.kn + p.kt * 4) / m_min)).epsilon(1e-14));
  }
}

TEST_CASE("triaxial ellipsoids: --axes A:1:1 is --aspect A, bitwise", "[dem][ellipsoid][triaxial]") {
  Run<3> a = dem_test::ellipsoid_cloud(triaxial_params("1.5:1:1", 1, 40, "aspect"), 0.5, 150);
  Run<3> b = dem_test::ellipsoid_cloud(triaxial_params("", 1.5, 40, "aspect"), 0.5, 150);
  CHECK(a.sys.dt == b.sys.dt);
  CHECK(a.sys.rad == b.sys.rad);
  CHECK(a.sys.inertia == b.sys.inertia);
  std::size_t contacts = 0;
  for (int k = 0; k < 150; ++k) {
    a.sys.step();
    b.sys.step();
    contacts = std::max(contacts, a.sys.n_contacts);
  }
  CHECK(contacts > 20);
  CHECK(std::memcmp(a.sys.x.data(), b.sys.x.data(), a.sys.x.size() * sizeof(Vec<3>)) == 0);
  CHECK(std::memcmp(a.sys.w.data(), b.sys.w.data(), a.sys.w.size() * sizeof(Vec<3>)) == 0);
  CHECK(std::memcmp(a.sys.Lmom.data(), b.sys.Lmom.data(), a.sys.Lmom.size() * sizeof(Vec<3>)) == 0);
  for (std::size_t i = 0; i < a.sys.size(); ++i)
    CHECK(a.sys.orient[i].coeffs() == b.sys.orient[i].coeffs());
}

TEST_CASE("triaxial ellipsoids: a dense packing runs without refusal", "[dem][ellipsoid][triaxial]") {
  for (const char* axes : {"2:1.5:1", "3:2:1"}) {
    Run<3> r = dem_test::ellipsoid_cloud(triaxial_params(axes, 1, 80, "dense"), 0.5, 400);
    std::size_t contacts = 0;
    for (int k = 0; k < 400; ++k) {
      REQUIRE_NOTHROW(r.sys.step());
      contacts = std::max(contacts, r.sys.n_contacts);
    }
    CAPTURE(axes, contacts);
    WARN("triaxial ellipsoids " << axes << ": up to " << contacts << " contacts among 80 in 400 steps");
    CHECK(contacts > 40);
    dem_test::check_list_is_solver(r.sys);
  }
}

TEST_CASE("triaxial ellipsoids: a frictionless undamped collision conserves energy, O(dt^2)",
          "[dem][ellipsoid][triaxial]") {
  // the long axis second: in the collision's geometry the long axis first starts touching
  const std::array<double, 3> q = axis_divisors(triaxial_params("1.5:2:1", 1, 2, "energy"));
  dem_test::check_collision_second_order("triaxial 1.5:2:1", [&](double dt) {
    return dem_test::ellipsoid_collision(dt, Vec<3>(q[0], q[1], q[2]));
  });
}

TEST_CASE("triaxial ellipsoids: the options are checked before any work",
          "[dem][ellipsoid][triaxial][params]") {
  Params p = triaxial_params("2:1.5:1", 1, 300, "options");
  CHECK_NOTHROW(validate(p));
  const std::pair<const char*, const char*> bad[] = {
      {"2:1.5", "must be three ratios"},  {"2:1.5:1:1", "must be three ratios"},
      {"2:x:1", "must be three ratios"},  {"2::1", "must be three ratios"},
      {"2:1.5:1x", "must be three ratios"}, {"2:nan:1", "must be finite"},
      {"inf:1:1", "must be finite"},      {"2:0:1", "must be positive"},
      {"2:-1.5:1", "must be positive"},   {"3.5:1.5:1", "largest ratio over the smallest is 3.5"}};
  for (const auto& [axes, msg] : bad) {
    p.axes = axes;
    CAPTURE(axes);
    CHECK_THROWS_WITH(validate(p), Catch::Contains(msg) && Catch::Contains(axes));
  }
  p.axes = "3:2:1";
  CHECK_NOTHROW(validate(p));
  p.aspect = 2;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("--axes and --aspect exclude each other"));
  p.aspect = 1;
  p.shape = "disk";
  CHECK_THROWS_WITH(validate(p), Catch::Contains("--axes needs --shape ellipsoid"));
  p.shape = "ellipse";
  p.dim = 2;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("--axes needs --shape ellipsoid"));
  // the axes are physics: a checkpoint written with others is refused
  const Params e = triaxial_params("2:1.5:1", 1, 2, "options");
  const Params f = triaxial_params("2:1.2:1", 1, 2, "options");
  const Params g = triaxial_params("", 1.5, 2, "options");
  CHECK(e.physics_signature(3) != f.physics_signature(3));
  CHECK(e.physics_signature(3) != g.physics_signature(3));
}

TEST_CASE("triaxial ellipsoids: a checkpoint keeps the axes and refuses others",
          "[dem][ellipsoid][triaxial]") {
  Run<3> a = dem_test::ellipsoid_cloud(triaxial_params("2:1.5:1", 1, 40, "checkpoint"), 0.5, 100);
  for (int k = 0; k < 30; ++k) a.sys.step();
  a.save_checkpoint();
  Params other = a.P;
  other.axes = "2:1.2:1";
  Run<3> c(other, a.dir);
  CHECK_THROWS_AS(c.load_checkpoint(), ParameterError);
  Run<3> b(a.P, a.dir);
  b.load_checkpoint();
  CHECK(b.sys.inertia == a.sys.inertia);
  for (int k = 0; k < 20; ++k) {  // the continued runs agree bitwise
    a.sys.step();
    b.sys.step();
  }
  CHECK(b.sys.x == a.sys.x);
  CHECK(b.sys.w == a.sys.w);
  // the bodies (a measured state's semi-axes in the CSV and VTK, Run::state_now) after reading
  for (std::size_t k = 0; k < b.sys.size(); ++k) {
    const Vec<3> A = b.sys.body(k).semi_axes;
    CHECK(A(0) == b.sys.rad[k]);
    CHECK(A(1) == Catch::Approx(0.75 * A(0)).epsilon(1e-14));
    CHECK(A(2) == Catch::Approx(0.5 * A(0)).epsilon(1e-14));
  }
}

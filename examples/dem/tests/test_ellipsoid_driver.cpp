// Tests of the driver on ellipsoids (--shape ellipsoid; system.hpp, force_pass.hpp,
// shapes/ellipse_law.hpp, rigid_body.hpp's rotate_free): a frictionless undamped collision of
// two spinning spheroids through the driver's step conserves energy to O(dt²) and momenta to
// rounding; at aspect 1 the ellipsoid path is the sphere path to the solver's tolerance and the
// rotor splitting's error; a small dense packing of spheroids runs without refusal; a solver
// failure stops the run naming the pair; a checkpoint keeps the orientations and momenta; a
// measured state goes through the general path; spheres with the shape options given are
// bitwise the default run.
#include "analysis.hpp"
#include "analysis_test_support.hpp"
#include "driver_test_support.hpp"
#include "params_validate.hpp"
#include "placement.hpp"
#include "protocol.hpp"
#include "ellipsoid_runs.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace dem;

namespace {

std::string spheroid_dir(const std::string& name) {
  return dem_test::fresh_temp_dir("rollkin_dem_spheroids_" + name);
}

/// A random cloud of n spheres or spheroids (placed as the driver does), with seeded random
/// velocities and spins, compressed at a constant rate to solid fraction phi in `steps` steps.
Run<3> spheroid_cloud(const std::string& shape, double aspect, int n, double phi, int steps) {
  Params p;
  apply_preset("tiny", p);
  p.dim = 3;
  p.n3 = n;
  p.shape = shape;
  p.aspect = aspect;
  p.phi0_3 = 0.3;
  p.out = spheroid_dir("cloud");
  return dem_test::ellipsoid_cloud(p, phi, steps);
}

}  // namespace

TEST_CASE("ellipsoids in the driver: a frictionless undamped collision conserves energy, O(dt^2)",
          "[dem][ellipsoid]") {
  dem_test::check_collision_second_order(
      "spheroid", [](double dt) { return dem_test::ellipsoid_collision(dt, Vec<3>(1, 2, 2)); });
}

TEST_CASE("ellipsoids in the driver: at aspect 1 the ellipsoid path is the sphere path",
          "[dem][ellipsoid]") {
  Run<3> s = spheroid_cloud("disk", 1, 60, 0.6, 300);
  Run<3> e = spheroid_cloud("ellipsoid", 1, 60, 0.6, 300);
  REQUIRE(e.sys.ellipses);
  REQUIRE(s.sys.x == e.sys.x);
  double dx = 0, dw = 0, wmax = 0;
  std::size_t contacts = 0;
  for (int k = 0; k < 300; ++k) {
    s.sys.step();
    e.sys.step();
    contacts = std::max(contacts, s.sys.n_contacts);
    REQUIRE(s.sys.n_contacts == e.sys.n_contacts);
    for (std::size_t i = 0; i < s.sys.size(); ++i) {
      dx = std::max(dx, (s.sys.x[i] - e.sys.x[i]).norm());
      dw = std::max(dw, (s.sys.w[i] - e.sys.w[i]).norm());
      wmax = std::max(wmax, s.sys.w[i].norm());
    }
  }
  // the rotor splitting (rigid_body.hpp) is exact in 2D, not in 3D: O((dt ω)³) per step, here
  // with dt ω up to 0.012 (the sphere path turns by the exact rotation dt ω)
  WARN("aspect 1 against spheres over 300 steps (60 particles, up to " << contacts
       << " contacts, spins up to " << wmax << ", dt " << s.sys.dt << "): max |dx| " << dx
       << ", max |dw| " << dw);
  CHECK(contacts > 30);
  CHECK(dx < 1e-6);
  CHECK(dw < 1e-4 * wmax);
}

TEST_CASE("ellipsoids in the driver: a dense packing of spheroids runs without refusal",
          "[dem][ellipsoid]") {
  for (double aspect : {1.5, 3.0}) {
    Run<3> r = spheroid_cloud("ellipsoid", aspect, 80, 0.5, 800);
    const std::vector<Eigen::Quaterniond> q0 = r.sys.orient;
    std::size_t contacts = 0;
    for (int k = 0; k < 800; ++k) {
      REQUIRE_NOTHROW(r.sys.step());
      contacts = std::max(contacts, r.sys.n_contacts);
    }
    double turned = 0, unit = 0;
    for (std::size_t i = 0; i < q0.size(); ++i) {
      turned = std::max(turned, r.sys.orient[i].angularDistance(q0[i]));
      unit = std::max(unit, std::abs(r.sys.orient[i].norm() - 1));
    }
    CAPTURE(aspect, contacts, turned, unit);
    WARN("spheroids of aspect " << aspect << ": up to " << contacts << " contacts among 80 in 800 steps");
    CHECK(contacts > 40);
    CHECK(turned > 1e-3);
    CHECK(unit < 1e-14);
    dem_test::check_list_is_solver(r.sys);
  }
}

TEST_CASE("ellipsoids in the driver: the measured state through the general path and its files",
          "[dem][ellipsoid][measures]") {
  Run<3> r = spheroid_cloud("ellipsoid", 2, 80, 0.5, 800);
  for (int k = 0; k < 800; ++k) r.sys.step();
  r.sys.Hdot.setZero();
  r.phase = Run<3>::Loading;
  r.H0v = r.sys.H(2, 2);
  const StateIncrement<3> st = r.measure("m", r.sys, r.step, r.servo_int);
  REQUIRE(st.semi_axes.size() == st.x.size());
  REQUIRE(st.contacts.size() > 40);
  const std::string dir = spheroid_dir("measured");
  const StateSummary sum = analyse_state<3>(st, dir);
  WARN("spheroids of aspect 2, a measured increment: " << st.contacts.size() << " contacts, ratio "
       << sum.t3_t1_ratio << ", angle T2 vs -T3 " << sum.t2t3_angle << " deg");
  CHECK(sum.not_ok == 0);
  CHECK(sum.t2t3_angle > 1.0);
  int loaded = 0;
  for (const ContactRecord<3>& c : st.contacts) {  // the solver's normal carries the force
    const ContactMeasures<3> m = measure_contact(contact_input(st, c));
    REQUIRE(m.ok());
    if (c.force_n.norm() == 0) continue;  // a contact whose dashpot cancels its spring
    CHECK(c.force_n.normalized().dot(m.n) > 1 - 1e-6);  // on q, out of p
    ++loaded;
  }
  CHECK(loaded > 40);
  const analysis_test::Csv pc = analysis_test::read_csv(dir + "/particles_m.csv");
  for (std::size_t k = 0; k < st.x.size(); ++k) {
    const Eigen::Quaterniond q(pc.num(k, "q_w"), pc.num(k, "q_x"), pc.num(k, "q_y"), pc.num(k, "q_z"));
    CHECK(pc.num(k, "q_w") >= 0);
    CHECK((q.toRotationMatrix() - st.orientation[k]).norm() < 1e-8);
    CHECK(pc.num(k, "semi_axis_z") == Catch::Approx(st.semi_axes[k](2)));
  }
}

TEST_CASE("ellipsoids in the driver: a solver failure stops the run naming the pair",
          "[dem][ellipsoid]") {
  System<3> s;
  s.ellipses = true;
  s.aspect = 1;
  s.H = Mat<3>::Identity() * 20;
  s.add(Vec<3>(10, 10, 10), 0.9, 1.0);
  s.add(Vec<3>(10.05, 10, 10), 0.9, 1.0);  // nearly concentric: the normal is ill-conditioned
  try {
    s.prepare();
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CAPTURE(e.what());
    CHECK(std::string(e.what()).find("ellipsoid contact solver: too_deep at the pair (") !=
          std::string::npos);
  }
}

TEST_CASE("ellipsoids in the driver: a checkpoint keeps the orientations and momenta",
          "[dem][ellipsoid]") {
  Run<3> a = spheroid_cloud("ellipsoid", 2, 40, 0.5, 100);
  for (int k = 0; k < 50; ++k) a.sys.step();
  a.save_checkpoint();
  Run<3> b(a.P, a.dir);
  b.load_checkpoint();
  CHECK(b.sys.ellipses);
  CHECK(b.sys.Lmom == a.sys.Lmom);
  CHECK(b.sys.inertia == a.sys.inertia);
  for (std::size_t i = 0; i < a.sys.size(); ++i)
    CHECK(b.sys.orient[i].coeffs() == a.sys.orient[i].coeffs());
  for (int k = 0; k < 20; ++k) {  // and the continued runs agree bitwise
    a.sys.step();
    b.sys.step();
  }
  CHECK(b.sys.x == a.sys.x);
  CHECK(b.sys.w == a.sys.w);
}

TEST_CASE("the ellipsoid options are checked before any work", "[dem][ellipsoid][params]") {
  Params p;
  apply_preset("tiny", p);
  p.out = spheroid_dir("params");
  p.shape = "ellipsoid";
  p.aspect = 2;
  p.dim = 2;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("--shape ellipsoid needs --dim 3"));
  p.dim = 0;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("--shape ellipsoid needs --dim 3"));
  p.dim = 3;
  CHECK_NOTHROW(validate(p));
  p.measure_every_step = true;  // the in-situ probe takes ellipsoids (test_step_paths.cpp)
  CHECK_NOTHROW(validate(p));
  // the stability limit counts the spheroid's smaller transverse inertia (5 A²/(1 + A²) > 2.5)
  Params d, e;
  e.shape = "ellipsoid";
  e.aspect = 2;
  CHECK(stability_limit(e, 3) < stability_limit(d, 3));
  CHECK(e.physics_signature(3) != d.physics_signature(3));
  CHECK(e.physics_signature(2) == d.physics_signature(2));
}

TEST_CASE("spheres with the shape options given are bitwise the default run", "[dem][ellipsoid]") {
  Run<3> a = spheroid_cloud("disk", 1, 60, 0.5, 200);
  Params p = a.P;  // the same, with the shape options left at their defaults
  p.shape = Params{}.shape;
  p.aspect = Params{}.aspect;
  Run<3> b(p, a.dir);
  b.quiet = true;
  b.setup();
  b.sys.law = a.sys.law;
  b.sys.v = a.sys.v;
  b.sys.w = a.sys.w;
  b.sys.Hdot = a.sys.Hdot;
  CHECK(!a.sys.ellipses);
  CHECK(a.sys.orient.empty());
  CHECK(a.sys.Lmom.empty());
  for (int k = 0; k < 200; ++k) {
    a.sys.step();
    b.sys.step();
  }
  CHECK(std::memcmp(a.sys.x.data(), b.sys.x.data(), a.sys.x.size() * sizeof(Vec<3>)) == 0);
  CHECK(std::memcmp(a.sys.w.data(), b.sys.w.data(), a.sys.w.size() * sizeof(Rot<3>)) == 0);
  CHECK(a.P.physics_signature(3) == b.P.physics_signature(3));
}

TEST_CASE("ellipsoids in the driver: the placement keeps the bounding spheres apart",
          "[dem][ellipsoid]") {
  Params p;
  apply_preset("tiny", p);
  p.dim = 3;
  p.shape = "ellipsoid";
  p.aspect = 3;
  p.n3 = 400;
  p.d3_min = 0.99;  // nearly equal sizes: every close pair is as wide as the largest
  p.d3_max = 1.05;
  p.out = spheroid_dir("placement");
  validate(p);
  System<3> s;
  place_random<3>(s, p, placement_seed(p.seed, 3));
  REQUIRE(s.size() == static_cast<std::size_t>(p.n3));
  const double L = s.H(0, 0);
  double worst = 1e300;  // smallest |l| / (r_i + r_j) over the pairs (minimum image)
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      Vec<3> l = s.x[j] - s.x[i];
      for (int d = 0; d < 3; ++d) l(d) -= L * std::round(l(d) / L);
      worst = std::min(worst, l.norm() / (s.rad[i] + s.rad[j]));
    }
  CAPTURE(worst);
  CHECK(worst >= 1.0);
}

// Tests of the driver on four-arc ovals (--shape oval; system.hpp, force_pass.hpp,
// shapes/oval_law.hpp): a frictionless undamped collision through the driver's step conserves
// energy to O(dt²) and momenta to rounding; at aspect 1 the oval path is the disk path to
// rounding; a dense packing runs without refusal and its touching pairs are the closed form's;
// a checkpoint keeps the angles; the options, mass, inertia and sizes; a measured state's Type 3
// is eq. (11) with the curvatures of the arcs at the contact (found here from the surface points),
// and its CSV and VTK files carry the arc radii r1, r2.
#include "analysis.hpp"
#include "analysis_test_support.hpp"
#include "cloud_check.hpp"
#include "collision_check.hpp"
#include "driver_test_support.hpp"
#include "params_validate.hpp"
#include "placement.hpp"
#include "protocol.hpp"
#include "shapes/oval_law.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace dem;

namespace {
namespace oval_driver {

std::string out_dir(const std::string& name) {
  return dem_test::fresh_temp_dir("rollkin_dem_oval_" + name);
}

/// The curvature 1/r of the arc of oval o (body frame) that holds the body-frame point X: the arc
/// whose circle passes through X with X's direction from its centre in its normal range.
double arc_curvature(const shapes::Oval& o, const Vec<2>& X) {
  double best = 1e300, kappa = 0;
  for (int k = 0; k < 4; ++k) {
    const shapes::OvalArc a = o.arc(k);
    const Vec<2> d = X - a.centre;
    const double phi = std::atan2(d(1), d(0));
    const double off = std::abs(d.norm() - a.radius);
    const double two_pi = 2 * M_PI;
    const double in = std::fmod(std::fmod(phi - a.from, two_pi) + two_pi, two_pi);
    if (in <= a.to - a.from + 1e-9 && off < best) best = off, kappa = 1 / a.radius;
  }
  return kappa;
}

}  // namespace oval_driver
}  // namespace

TEST_CASE("ovals in the driver: a frictionless undamped collision conserves energy, O(dt^2)",
          "[dem][oval]") {
  dem_test::check_collision_second_order("oval", [](double dt) {
    return dem_test::collide_2d(dt, true, [](const System<2>& s, std::size_t i, std::size_t j) {
      return shapes::oval_contact(s.oval_body(i, s.x[i]), s.oval_body(j, s.x[j]));
    });
  });
}

TEST_CASE("ovals in the driver: at aspect 1 the oval path is the disk path", "[dem][oval]") {
  const dem_test::AgainstDisks r = dem_test::aspect1_against_disks("oval");
  WARN("ovals of aspect 1 against disks over 400 steps (60 particles, up to " << r.contacts
       << " contacts): max |dx| + |dw| = " << r.worst);
  CHECK(r.contacts > 30);
  CHECK(r.worst < 1e-12);
}

TEST_CASE("ovals in the driver: a dense packing runs without refusal, checkpoints keep the "
          "angles", "[dem][oval]") {
  dem_test::check_dense_packing_2d(
      "oval",
      [](const System<2>& s, std::size_t i, std::size_t j, const Vec<2>& shift) {
        return shapes::oval_contact(s.oval_body(i, s.x[i]), s.oval_body(j, s.x[j] + shift));
      },
      [](const Run<2>& r, double aspect) {
        if (aspect != 3.0) return;  // a checkpoint keeps the angles and the shape
        r.save_checkpoint();
        Run<2> b(r.P, r.dir);
        b.load_checkpoint();
        CHECK(b.sys.ovals);
        CHECK(b.sys.angle == r.sys.angle);
        CHECK(b.sys.x == r.sys.x);
        CHECK(b.sys.mass == r.sys.mass);
      });
}

TEST_CASE("ovals in the driver: options, sizes, mass and inertia", "[dem][oval][params]") {
  const auto refused = [](void (*set)(Params&), const std::string& what) {
    return dem_test::refused_2d(set, what, oval_driver::out_dir("params"));
  };
  CHECK(refused([](Params& p) { p.shape = "oval"; p.dim = 3; }, "--shape oval needs --dim 2"));
  CHECK(refused([](Params& p) { p.shape = "oval"; p.dim = 0; }, "--shape oval needs --dim 2"));
  CHECK(refused([](Params& p) { p.shape = "oval"; p.aspect = 3.5; }, "--aspect must be in [1, 3]"));
  // the in-situ probe takes ovals (test_step_paths.cpp)
  CHECK_FALSE(refused([](Params& p) { p.shape = "oval"; p.measure_every_step = true; }, ""));
  Params o, e, d;
  o.shape = "oval";
  o.aspect = e.aspect = 1.5;
  e.shape = "ellipse";
  CHECK(o.shaped(2));
  CHECK_FALSE(o.shaped(3));
  CHECK(o.physics_signature(2) != e.physics_signature(2));
  // the oval of the bounding diameter has the disk's area
  for (double D : {0.6, 1.0, 1.7}) {
    const double a = 0.5 * bounding_diameters({D}, o, 2)[0];
    CHECK(shapes::oval_of_aspect(a, 1.5).area() == Catch::Approx(M_PI * D * D / 4).epsilon(1e-14));
  }
  // R² m / I = a² area / J: above the disk's 2 (2.82 at aspect 1.5; the ellipse's 2.77)
  const shapes::Oval u = shapes::oval_of_aspect(1, 1.5);
  CHECK(stability_limit(o, 2) < stability_limit(d, 2));
  CHECK(u.area() / u.polar_moment() > 2);
  // add(): m = ρ area, I = ρ J
  System<2> s;
  s.ellipses = s.ovals = true;
  s.aspect = 1.5;
  s.add(Vec<2>::Zero(), 0.7, 2.5);
  const shapes::Oval o7 = shapes::oval_of_aspect(0.7, 1.5);
  CHECK(s.mass[0] == Catch::Approx(2.5 * o7.area()).epsilon(1e-15));
  CHECK(1 / s.inv_I[0] == Catch::Approx(2.5 * o7.polar_moment()).epsilon(1e-15));
  CHECK(s.solid_volume() == Catch::Approx(o7.area()).epsilon(1e-14));
}

TEST_CASE("oval measured states: Type 3 is eq. (11) with the curvatures of the arcs at the "
          "contact", "[dem][oval][measures]") {
  Run<2> r = dem_test::cloud_2d("oval", 2, 80, 0.72, 300, "oval_measured", true);
  for (int k = 0; k < 300; ++k) r.sys.step();
  r.phase = Run<2>::Loading;
  r.H0v = r.sys.H(1, 1);
  const StateIncrement<2> s = r.measure("m", r.sys, r.step, r.servo_int);
  REQUIRE(s.ovals.size() == s.x.size());
  REQUIRE(s.contacts.size() > 40);
  double worst = 0, worst_r = 0;
  int end_arcs = 0, side_arcs = 0;
  std::size_t as_force_loop = 0;
  for (const auto& c : s.contacts) {
    const ContactInput<2> in = contact_input(s, c);
    const ContactMeasures<2> m = measure_contact(in);
    REQUIRE(m.ok());
    const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    // the force loop's poses (System::angle), not ones rebuilt from the rotation: its contact
    const shapes::EllipsoidContact<2> f = shapes::oval_contact(
        r.sys.oval_body(i, r.sys.x[i]),
        r.sys.oval_body(j, r.sys.x[j] + r.sys.H * c.image.cast<double>()));
    as_force_loop += f.n == in.n && f.x_c == in.x_c && f.overlap == in.overlap;
    const Vec<2> xp = m.x_c + 0.5 * m.overlap * m.n, xq = m.x_c - 0.5 * m.overlap * m.n;
    const double kp = oval_driver::arc_curvature(s.ovals[i], s.orientation[i].transpose() * (xp - m.x_p));
    const double kq = oval_driver::arc_curvature(s.ovals[j], s.orientation[j].transpose() * (xq - m.x_q));
    (kp == 1 / s.ovals[i].r1 ? end_arcs : side_arcs) += 1;
    // eq. (11) in 2D with K = −κ t tᵀ: T3 = R_eff (dθ^rel × n) + ½ (κq − κp)/(κp + κq) dū
    const double r_eff = 1 / (kp + kq);
    const Vec<2> closed = r_eff * m.type1_x_n + 0.5 * (kq - kp) / (kp + kq) * m.def_t;
    const double scale = r_eff * m.type1_x_n.norm() + m.def_t.norm() + 1e-300;
    worst = std::max(worst, (m.type3 - closed).norm() / scale);
    worst_r = std::max(worst_r, std::abs(m.r_eff - r_eff) / r_eff);
  }
  WARN("oval measured state (aspect 2, " << s.contacts.size() << " contacts, " << end_arcs
       << " on end arcs, " << side_arcs << " on side arcs of p): Type 3 against eq. (11) with "
       "the arcs' curvatures to " << worst << ", R_eff to " << worst_r);
  CHECK(as_force_loop == s.contacts.size());  // bitwise
  CHECK(worst < 1e-12);
  CHECK(worst_r < 1e-13);
  CHECK(end_arcs > 5);
  CHECK(side_arcs > 5);
  // the state's files: every contact ok, the ovals' half-lengths and angles in the CSV
  const std::string dir = oval_driver::out_dir("measured");
  const StateSummary sum = analyse_state<2>(s, dir);
  CHECK(sum.not_ok == 0);
  const analysis_test::Csv pc = analysis_test::read_csv(dir + "/particles_m.csv");
  std::size_t np = 0, nc = 0;
  const auto pv = analysis_test::read_vtp(dir + "/particles_m.vtp", np, nc);
  REQUIRE(pv.count("r1") == 1);
  REQUIRE(pv.count("r2") == 1);
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    CHECK(pc.num(k, "semi_axis_x") == Catch::Approx(s.ovals[k].a()).epsilon(1e-9));
    CHECK(pc.num(k, "semi_axis_y") == Catch::Approx(s.ovals[k].b()).epsilon(1e-9));
    const double angle = std::atan2(s.orientation[k](1, 0), s.orientation[k](0, 0));
    CHECK(std::remainder(pc.num(k, "angle") - angle, 2 * M_PI) == Catch::Approx(0).margin(1e-8));
    // the arc radii, read back: the driver's r1 = b²/a, r2 = a (1 + A)/2 (A = a/b), and the
    // outline they give with a and b is tangent-continuous: |(a − r1, r2 − b)| = r2 − r1 (the
    // end and side arcs' centres (a − r1, 0), (0, b − r2) and their junction on one line)
    const double a = pc.num(k, "semi_axis_x"), b = pc.num(k, "semi_axis_y");
    const double r1 = pc.num(k, "r1"), r2 = pc.num(k, "r2");
    CHECK(r1 == Catch::Approx(b * b / a).epsilon(1e-9));
    CHECK(r2 == Catch::Approx(a * (1 + a / b) / 2).epsilon(1e-9));
    CHECK(std::hypot(a - r1, r2 - b) == Catch::Approx(r2 - r1).epsilon(1e-8));
    CHECK(r1 < b);
    CHECK(r2 > a);
    CHECK(pv.at("r1").at(k) == Catch::Approx(r1).epsilon(1e-9));
    CHECK(pv.at("r2").at(k) == Catch::Approx(r2).epsilon(1e-9));
  }
}

TEST_CASE("ovals in the driver: a contact failure stops the run naming the pair", "[dem][oval]") {
  System<2> s;
  s.ellipses = s.ovals = true;
  s.aspect = 1.5;
  s.H = Mat<2>::Identity() * 20;
  s.add(Vec<2>(10, 10), 0.9, 1.0);
  s.add(Vec<2>(10.05, 10.02), 0.9, 1.0);  // nearly concentric: too deep
  s.angle = {0.3, 1.2};
  try {
    s.prepare();
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CAPTURE(e.what());
    CHECK(std::string(e.what()).find("oval contact solver: too_deep at the pair (0, 1)") !=
          std::string::npos);
  }
}

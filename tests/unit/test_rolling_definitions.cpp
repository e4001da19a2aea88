// Rolling definitions side by side (docs/rolling-definitions.md): finite rigid-body motions of
// two touching bodies, the true contact point tracked on each body, against Type 1 (as the
// rolling rate R* dθ^rel × n), Type 2, Type 3, the Luding / Wang / LAMMPS rolling velocity
// Reff (ω_rel × n) and its commented-out LAMMPS variant, and Iwashita–Oda. Each definition is
// evaluated on one step h with mid-step geometry (theory §10) and compared with the true travel
// of the contact point over the same step; where a definition measures that travel its
// relative error falls as h² (a factor 4 per halving), where it does not the error stays O(1).
#include <rollkin/rollkin.hpp>
#include <rollkin/transport.hpp>

#include <cmath>
#include <functional>

#include "support/catch.hpp"

namespace {
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

M3 rot(const V3& axis, double a) { return rollkin::rotation_matrix<double, 3>((a * axis.normalized()).eval()); }

/// The exact state of two touching bodies at time t: placements, contact point, normal (out of
/// p), curvatures; radii (signed: a cup has a negative radius for LAMMPS-style formulas).
struct State {
  V3 xp, xq, xc, n;
  M3 Rp, Rq, Kp, Kq;
};
using Motion = std::function<State(double)>;

/// Everything measured over one step [t0, t0 + h].
struct Step {
  V3 travel_p, travel_q, mean;             // the truth: over p, over q, their mean (tangential)
  V3 type3, type2, lammps, lammps_commented, iwashita_oda;
};

Step measure(const Motion& motion, double t0, double h, double rho_p, double rho_q) {
  const State a = motion(t0), b = motion(t0 + h), m = motion(t0 + h / 2);
  const M3 P = M3::Identity() - m.n * m.n.transpose();
  // the contact point in each body's own frame, before and after; its travel over the body in
  // the mid-step axes
  const V3 Xp0 = a.Rp.transpose() * (a.xc - a.xp), Xp1 = b.Rp.transpose() * (b.xc - b.xp);
  const V3 Xq0 = a.Rq.transpose() * (a.xc - a.xq), Xq1 = b.Rq.transpose() * (b.xc - b.xq);
  Step s;
  s.travel_p = P * (m.Rp * (Xp1 - Xp0));
  s.travel_q = P * (m.Rq * (Xq1 - Xq0));
  s.mean = (s.travel_p + s.travel_q) / 2;
  const auto c = rollkin::make_contact(m.xp, m.xq, m.xc, m.n, m.Kp, m.Kq).value();
  const rollkin::PairMotion<double, 3> dm{(b.xp - a.xp).eval(), (b.xq - a.xq).eval(),
                                          rollkin::rotation_increment(a.Rp, b.Rp),
                                          rollkin::rotation_increment(a.Rq, b.Rq)};
  s.type3 = rollkin::rolling_type3(c, dm).value();
  s.type2 = rollkin::rolling_type2_vector(c, dm).value_or_fallback();
  const double reff = rho_p * rho_q / (rho_p + rho_q);  // LAMMPS's Reff from the radii
  s.lammps = rollkin::rolling_velocity_luding(c, dm, reff);
  // LAMMPS labels: i = q, j = p (docs/api.md); the commented term −½((radj − radi)/radsum) vtr
  s.lammps_commented = s.lammps - 0.5 * (rho_p - rho_q) / (rho_p + rho_q) * rollkin::tangential_deformation(c, dm);
  s.iwashita_oda = rollkin::iwashita_oda_rolling(c, dm);
  return s;
}

double rel(const V3& a, const V3& b) { return (a - b).norm() / b.norm(); }

/// Relative error of a definition against the true mean travel at h and h/2 (one step each).
struct Conv {
  double e1, e2;
  double ratio() const { return e1 / e2; }
};
template <class F>
Conv converge(const Motion& mo, double rp, double rq, F pick, double h = 0.02) {
  const Step a = measure(mo, 0.3, h, rp, rq), b = measure(mo, 0.3, h / 2, rp, rq);
  return {rel(pick(a), a.mean), rel(pick(b), b.mean)};
}

/// q (radius rq) on p (radius rp, fixed at the origin), touching (no overlap), the normal turning
/// about the fixed axis g by phi(t) = t + 0.4 t² (a non-uniform rate, so that the mid-step rule
/// has an error to show); q rolls without slip (roll = true) or slides without rotating.
Motion on_sphere(double rp, double rq, bool roll) {
  return [=](double t) {
    const V3 g(0, 1, 0), n0(0, 0, 1);
    const double phi = t + 0.4 * t * t;
    State s;
    s.xp = V3::Zero();
    s.Rp = M3::Identity();
    s.n = rot(g, phi) * n0;
    s.xq = (rp + rq) * s.n;
    s.xc = rp * s.n;
    s.Rq = roll ? rot(g, (rp + rq) / rq * phi) : M3::Identity();
    s.Kp = rollkin::sphere_curvature(rp, s.n);
    s.Kq = rollkin::sphere_curvature(rq, s.n);
    return s;
  };
}
}  // namespace

TEST_CASE("rolling definitions: equal spheres rolling without slip, all agree with the travel", "[rolling-definitions]") {
  const Motion mo = on_sphere(1.0, 1.0, true);
  const Step s = measure(mo, 0.3, 1e-3, 1.0, 1.0);
  // no slip: the contact point runs the same arc over both bodies
  CHECK(rel(s.travel_p, s.travel_q) <= 1e-5);
  for (auto pick : {+[](const Step& x) { return x.type3; }, +[](const Step& x) { return x.lammps; },
                    +[](const Step& x) { return x.lammps_commented; }, +[](const Step& x) { V3 v = -x.type2; return v; }}) {
    const Conv c = converge(mo, 1.0, 1.0, pick);
    CAPTURE(c.e1, c.e2);
    CHECK(c.e1 <= 1e-3);
    CHECK(c.ratio() == Catch::Approx(4.0).epsilon(0.1));
  }
  // Iwashita–Oda, p at rest: the material points' mean motion, opposite to the travel
  CHECK(rel(V3(-s.iwashita_oda), s.mean) <= 1e-5);
}

TEST_CASE("rolling definitions: unequal spheres rolling without slip, Type 3 and the LAMMPS rate agree", "[rolling-definitions]") {
  const double rp = 1.0, rq = 0.4;
  const Motion mo = on_sphere(rp, rq, true);
  for (auto pick : {+[](const Step& x) { return x.type3; }, +[](const Step& x) { return x.lammps; },
                    +[](const Step& x) { V3 v = -x.type2; return v; }}) {
    const Conv c = converge(mo, rp, rq, pick);
    CAPTURE(c.e1, c.e2);
    CHECK(c.e1 <= 1e-3);
    CHECK(c.ratio() == Catch::Approx(4.0).epsilon(0.1));
  }
  // Iwashita–Oda (p at rest) is −ρq/(2R*) = −(ρp + ρq)/(2ρp) times the travel: −0.7 here
  const Step s = measure(mo, 0.3, 1e-3, rp, rq);
  CHECK(s.iwashita_oda.dot(s.mean) / s.mean.squaredNorm() == Catch::Approx(-(rp + rq) / (2 * rp)).epsilon(1e-4));
}

TEST_CASE("rolling definitions: unequal spheres sliding without rotating, Type 3 is the travel and the LAMMPS rate is 0", "[rolling-definitions]") {
  const double rp = 1.0, rq = 0.4;
  const Motion mo = on_sphere(rp, rq, false);
  const Step s = measure(mo, 0.3, 1e-3, rp, rq);
  // the contact point runs rp/(rp + rq) of q's slide du over p and rq/(rp + rq) of it over q,
  // backwards: Type 3 = ½(rp − rq)/(rp + rq) du
  const auto c = rollkin::make_contact(mo(0.3005).xp, mo(0.3005).xq, mo(0.3005).xc, mo(0.3005).n, mo(0.3005).Kp,
                                       mo(0.3005).Kq).value();
  const rollkin::PairMotion<double, 3> dm{V3::Zero(), (mo(0.301).xq - mo(0.3).xq).eval(), V3::Zero(), V3::Zero()};
  const V3 du = rollkin::tangential_deformation(c, dm);
  CHECK(rel(s.travel_p, (rp / (rp + rq) * du).eval()) <= 1e-5);
  CHECK(rel(s.travel_q, (-rq / (rp + rq) * du).eval()) <= 1e-5);
  CHECK(rel(s.mean, (0.5 * (rp - rq) / (rp + rq) * du).eval()) <= 1e-5);
  // here the mid-step rule is exact at any h (no rotation: both sides are (n1 − n0) times a
  // constant), the limiting case of the h² convergence
  const Conv t3 = converge(mo, rp, rq, [](const Step& x) { return x.type3; });
  CAPTURE(t3.e1, t3.e2);
  CHECK(t3.e1 <= 1e-12);
  CHECK(t3.e2 <= 1e-12);
  const Conv t2 = converge(mo, rp, rq, [](const Step& x) { V3 v = -x.type2; return v; });
  CHECK(t2.e1 <= 1e-12);
  // the LAMMPS / Luding / Wang rate is exactly zero: no relative rotation
  CHECK(s.lammps.norm() == 0.0);
  CHECK(s.iwashita_oda.norm() == 0.0);
  // the commented-out LAMMPS term has Type 3's coupling with the opposite sign
  CHECK(rel(V3(-s.lammps_commented), s.mean) <= 1e-5);
}

TEST_CASE("rolling definitions: meshing gears, Type 3 and the LAMMPS rate are the travel against the material", "[rolling-definitions]") {
  // p (a = 1) and q (b = 2) on fixed axles along e3, meshing at x_c = (1, 0, 0), n = e1;
  // p turns by w(t) = t + 0.4 t², q by -(a/b) w(t): no slip.
  const double a = 1.0, b = 2.0;
  const Motion mo = [=](double t) {
    State s;
    const double w = t + 0.4 * t * t;
    s.xp = V3::Zero();
    s.xq = V3(a + b, 0, 0);
    s.xc = V3(a, 0, 0);
    s.n = V3(1, 0, 0);
    s.Rp = rot(V3(0, 0, 1), w);
    s.Rq = rot(V3(0, 0, 1), -a / b * w);
    s.Kp = rollkin::sphere_curvature(a, s.n);
    s.Kq = rollkin::sphere_curvature(b, s.n);
    return s;
  };
  const Step s = measure(mo, 0.3, 1e-3, a, b);
  // over each gear the contact point runs against that gear's material: the same vector
  CHECK(rel(s.travel_p, s.travel_q) <= 1e-5);
  CHECK(s.travel_p.dot(V3(0, 1, 0)) < 0);  // p's material at x_c moves along +e2
  for (auto pick : {+[](const Step& x) { return x.type3; }, +[](const Step& x) { return x.lammps; }}) {
    const Conv c = converge(mo, a, b, pick);
    CAPTURE(c.e1, c.e2);
    CHECK(c.ratio() == Catch::Approx(4.0).epsilon(0.1));
  }
  // Type 2 and Iwashita–Oda follow the teeth: minus the travel
  CHECK(rel(V3(-s.type2), s.mean) <= 1e-5);
  CHECK(rel(V3(-s.iwashita_oda), s.mean) <= 1e-5);
}

TEST_CASE("rolling definitions: a sphere rolling in a cup, Type 3 is the travel, Reff from the radii is not", "[rolling-definitions]") {
  // cup p (radius a = 3, centre at the origin), ball q (b = 1) inside, rolling without slip
  const double a = 3.0, b = 1.0;
  const Motion mo = [=](double t) {
    const V3 g(0, 1, 0), m0(0, 0, -1);
    const double phi = t + 0.4 * t * t;
    State s;
    const V3 m = rot(g, phi) * m0;  // from the cup's centre to the contact
    s.xp = V3::Zero();
    s.Rp = M3::Identity();
    s.xq = (a - b) * m;
    s.xc = a * m;
    s.n = -m;  // out of the cup's material, into the ball
    s.Rq = rot(g, -(a - b) / b * phi);
    s.Kp = rollkin::cup_curvature(a, s.n);
    s.Kq = rollkin::sphere_curvature(b, s.n);
    return s;
  };
  const Step s = measure(mo, 0.3, 1e-3, a, b);
  CHECK(rel(s.travel_p, s.travel_q) <= 1e-5);
  const Conv t3 = converge(mo, a, b, [](const Step& x) { return x.type3; });
  CAPTURE(t3.e1, t3.e2);
  CHECK(t3.ratio() == Catch::Approx(4.0).epsilon(0.1));
  CHECK(rel(V3(-s.type2), s.mean) <= 1e-5);
  // Reff = ab/(a + b) from the two radii gives (a − b)/(a + b) = 1/2 of the travel; the signed
  // radius of the cup (−a) would give ab/(a − b), the travel
  CHECK(s.lammps.dot(s.mean) / s.mean.squaredNorm() == Catch::Approx((a - b) / (a + b)).epsilon(1e-4));
}

// docs/unit-checking.md: unit-checking a contact measure with the framework-neutral toolkit.
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include <cstdio>

namespace rc = rollkin::check;
using C3 = rollkin::Contact<double, 3>;
using M3 = rollkin::PairMotion<double, 3>;
using Eigen::Vector3d;

// Step 1: your measure, as a callable (contact, motion) -> value. This one is a home-made
// "rolling velocity": the mean rotational velocity of the two surfaces at the contact,
// ½ P (dθ^p × r^p + dθ^q × r^q) -- the Iwashita-Oda-type measure. Is it objective?
Vector3d my_rolling(const C3& c, const M3& m) {
  return c.projector() * (m.dth_p.cross(c.r_p()) + m.dth_q.cross(c.r_q())) / 2;
}

int main() {
  int failures = 0;
  auto expect = [&](bool ok, const char* what) {
    std::printf("%-58s %s\n", what, ok ? "as expected" : "UNEXPECTED");
    failures += !ok;
  };

  // Step 2: a contact and a motion of realistic size, in your units (here: mm and rad).
  const Vector3d n = Vector3d(0.2, -0.4, 0.9).normalized();
  const double rho_p = 1.0, rho_q = 2.0;  // unequal radii
  const Vector3d x_c(0.3, -0.1, 0.2), x_p = x_c - rho_p * n, x_q = x_c + rho_q * n;
  const C3 c = rollkin::make_contact(x_p, x_q, x_c, n, rollkin::sphere_curvature(rho_p, n),
                                     rollkin::sphere_curvature(rho_q, n)).value();
  const M3 m{Vector3d(1e-3, -2e-3, 5e-4), Vector3d(-5e-4, 1e-3, 2e-3), Vector3d(2e-3, 1e-3, -1e-3),
             Vector3d(-1e-3, 3e-3, 1e-3)};

  // The README's "Check your own contact measure" block (tests/docs/check_readme_snippet.py
  // keeps the two the same; this file is built and run by CI):
  // [readme]
  // your measure as a callable (contact, motion) -> value: `auto&` or `const auto&`
  const auto mine = [](auto& contact, auto& motion) { return my_rolling(contact, motion); };
  const auto report = rollkin::check::objectivity_defect(mine, c, m);  // seeded rigid motions
  if (!report.ok) std::printf("%s\n", report.message().c_str());  // defect, seed, worst motion
  const auto relabelled = rollkin::check::relabel_check(mine, c, m, +1.0);  // p <-> q: +1 or -1

  // a SphereContact (the hot-loop type) works too, with a measure written with its radii
  const auto sc = rollkin::make_sphere_contact(x_p, x_q, rho_p, rho_q).value();
  const auto luding = [](auto& s, auto& motion) {  // R* (dθ^rel × n), Luding-type rolling
    return Vector3d(s.effective_radius() * rollkin::relative_rotation(s, motion).cross(s.n()));
  };
  const auto sphere_report = rollkin::check::objectivity_defect(luding, sc, m);
  // [readme]
  expect(!report.ok, "my_rolling is NOT objective (unequal radii)");
  expect(relabelled.ok, "my_rolling is unchanged by p <-> q");
  expect(sphere_report.ok, "R* (dtheta^rel x n) on a SphereContact is objective");
  expect(rollkin::check::relabel_check(luding, sc, m, +1.0).ok, "... and unchanged by p <-> q");

  // Step 3: objectivity. Objective measures show a rounding-size relative defect.
  const auto type3 = [](const C3& c, const M3& m) { return rollkin::rolling_type3(c, m); };
  const auto r3 = rc::objectivity_defect(type3, c, m);
  std::printf("Type 3: %s\n", r3.message().c_str());
  expect(r3.ok, "Type 3 rolling is objective");

  const auto mine_report = rc::objectivity_defect(my_rolling, c, m);
  std::printf("my_rolling: %s\n", mine_report.message().c_str());

  // The eq. (7) tangential average is not objective either.
  const auto avr = [](const C3& c, const M3& m) {
    return rollkin::tangential_average(c, m, rollkin::tangent_basis(c.n()).t1());
  };
  const auto avr_report = rc::objectivity_defect(avr, c, m);
  std::printf("eq. (7): %s\n", avr_report.message().c_str());
  expect(!avr_report.ok, "eq. (7) tangential average is NOT objective");

  // With equal radii my_rolling happens to be objective: test more than one geometry!
  const C3 equal = rollkin::make_contact(x_c - n, x_c + n, x_c, n, rollkin::sphere_curvature(1.0, n),
                                         rollkin::sphere_curvature(1.0, n)).value();
  expect(rc::objectivity_defect(my_rolling, equal, m).ok, "my_rolling IS objective for equal radii");

  // Step 4: dependence on the reference points (Types 1 and 3 independent, Type 2 not).
  expect(rc::reference_point_defect(type3, c, m).ok, "Type 3 is reference-point independent");
  const auto type2 = [](const C3& c, const M3& m) { return rollkin::rolling_type2_vector(c, m); };
  expect(rc::objectivity_defect(type2, c, m).ok, "Type 2 is objective");
  expect(!rc::reference_point_defect(type2, c, m).ok, "Type 2 depends on the reference points");

  // Step 5: behaviour under relabelling p <-> q (+1: order-free, -1: changes sign).
  expect(rc::relabel_check(type3, c, m, +1.0).ok, "Type 3 is unchanged under p <-> q");
  const auto def = [](const C3& c, const M3& m) { return rollkin::deformation(c, m); };
  expect(rc::relabel_check(def, c, m, -1.0).ok, "du^def changes sign under p <-> q");

  // Step 6: compare with a value computed by hand: near(actual, expected, rel, abs).
  const Vector3d slide = rollkin::tangential_deformation(c, m);
  const Vector3d by_hand = rho_p * rho_q / (rho_p + rho_q) *
                               rollkin::relative_rotation(c, m).cross(n) +
                           0.5 * (rho_p - rho_q) / (rho_p + rho_q) * slide;
  const auto close = rc::near(rollkin::rolling_type3(c, m).value(), by_hand, 1e-12, 1e-18);
  std::printf("%s\n", close.message.c_str());
  expect(close.ok, "Type 3 equals the sphere formula");

  // Options: more trials, another seed, an explicit scale and tolerance.
  rc::CheckOptions opt;
  opt.trials = 256;
  opt.seed = 42;
  opt.translation_scale = 1e-2;  // mm: size of the superposed translations
  opt.rotation_scale = 1e-2;     // rad: size of the superposed rotations
  opt.tolerance = 1e-10;
  expect(rc::objectivity_defect(type3, c, m, opt).ok, "Type 3 objective with custom options");

  // Beyond the toolkit: frame indifference under a finite change of observer Q. Rotate every
  // input; a vector measure must come out rotated, Q f.
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.8, Vector3d(1, -2, 2).normalized()).toRotationMatrix();
  const C3 cQ = rollkin::make_contact(Vector3d(Q * c.x_p()), Vector3d(Q * c.x_q()), Vector3d(Q * c.x_c()),
                                      Vector3d(Q * c.n()), Eigen::Matrix3d(Q * c.K_p() * Q.transpose()),
                                      Eigen::Matrix3d(Q * c.K_q() * Q.transpose())).value();
  const M3 mQ{Q * m.du_p, Q * m.du_q, Q * m.dth_p, Q * m.dth_q};
  expect(rc::near(rollkin::rolling_type3(cQ, mQ).value(), Vector3d(Q * rollkin::rolling_type3(c, m).value()),
                  1e-12, 1e-18).ok,
         "Type 3 turns with the frame (frame indifference)");
  return failures;
}

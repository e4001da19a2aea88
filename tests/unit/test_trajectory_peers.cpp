// The verdicts of docs/objectivity-audit.md's table, as tests: every peer model's history update
// (tests/audit/peer_models.hpp) through the trajectory checker with its default options (100
// steps over T = 1 at the coarsest dt, three halvings, observer rotating 3x the contact's rate).
// The table itself is printed by tests/audit/objectivity_audit.cpp; the rows of rollkin's own
// contact law are tested with the law (tests/unit/test_trajectory_springs.cpp).
#include <rollkin/testing/trajectory.hpp>

#include "audit/any_model.hpp"
#include "audit/peer_models.hpp"
#include "support/catch.hpp"

namespace {
namespace rt = rollkin::check;
using audit::Frame;
using audit::Inc;
using V = rt::ObjectivityVerdict;

// every model through one instantiation of the checker (audit/any_model.hpp)
template <class M>
rt::TrajectoryReport check(const M& m, const rt::TrajectoryOptions& o = {}) {
  return rt::trajectory_check(audit::erase(m), o);
}
}  // namespace

TEST_CASE("audit: the never-rotated control, LAMMPS, LIGGGHTS and MercuryDPM's rolling spring are not objective", "[trajectory][audit]") {
  // O(1) defects that do not fall with dt, as coded and with exact increments alike
  const rt::TrajectoryReport reps[] = {
      check(audit::NeverRotated<Inc::coded>{}),      check(audit::NeverRotated<Inc::exact>{}),
      check(audit::LammpsHookeHistory<Inc::coded>{}), check(audit::LammpsHookeHistory<Inc::exact>{}),
      check(audit::LammpsGranular<Inc::coded>{}),     check(audit::LammpsGranular<Inc::exact>{}),
      check(audit::LiggghtsEpsd2<Inc::coded>{}),      check(audit::LiggghtsEpsd2<Inc::exact>{}),
      check(audit::MercuryRolling<Inc::coded>{}),  check(audit::MercuryRolling<Inc::exact>{})};
  for (const auto& r : reps) {
    INFO(r.message());
    CHECK(r.verdict == V::not_objective);
    CHECK_FALSE(r.ok);
    CHECK(r.worst_defect >= 0.2);
    const auto& w = r.worst();
    CHECK(w.defect.back() >= 0.9 * w.defect.front());  // no convergence
  }
}

TEST_CASE("audit: LAMMPS pair granular's twisting history alone is objective", "[trajectory][audit]") {
  // The scalar twist spring alone, on the pure twisting trajectories: exact with exact
  // increments, second order with the codes' rate increments (relrot·n with the end-of-step n). (The whole pair granular model is
  // not objective there: its tangential spring, fed vtr with the radii, loads under the
  // observer's spin.)
  rt::TrajectoryOptions o;
  o.motions = {rt::TrajectoryMotion::twisting};
  const auto exact = check(audit::LammpsTwist<Inc::exact>{}, o);
  INFO(exact.message());
  CHECK(exact.verdict == V::exact);
  const auto whole = check(audit::LammpsGranular<Inc::coded>{}, o);
  INFO(whole.message());
  CHECK(whole.verdict == V::not_objective);
  const auto rate = check(audit::LammpsTwist<Inc::coded>{}, o);
  INFO(rate.message());
  CHECK(rate.verdict == V::in_the_limit);
  CHECK(rate.order == Catch::Approx(2.0).margin(0.15));
}

TEST_CASE("audit: YADE's small-angle rotate and the example driver are objective in the limit, at first order", "[trajectory][audit]") {
  for (const auto& r : {check(audit::YadeIncremental<Inc::coded>{}), check(audit::DriverCayley<Inc::coded>{})}) {
    INFO(r.message());
    CHECK(r.verdict == V::in_the_limit);
    CHECK(r.ok);
    CHECK(r.order == Catch::Approx(1.0).margin(0.1));
  }
  // with exact increments (the update alone) still first order on the worst trajectory; the
  // driver's spin about the end-of-step normal converges slowly on the mixed trajectory
  for (const auto& r : {check(audit::YadeIncremental<Inc::exact>{}), check(audit::DriverCayley<Inc::exact>{})}) {
    INFO(r.message());
    CHECK(r.verdict == V::in_the_limit);
    CHECK(r.worst().order == Catch::Approx(1.0).margin(0.15));
    CHECK(r.order >= 0.5);
  }
}

TEST_CASE("audit: YADE's total bending and twist and rollkin's step-rotation transport are exactly objective", "[trajectory][audit]") {
  for (const auto& r : {check(audit::YadeTotal{}), check(audit::Rollkin<Inc::exact, Frame::step>{})}) {
    INFO(r.message());
    CHECK(r.verdict == V::exact);
    CHECK(r.worst_defect <= 1e-12);
  }
}

TEST_CASE("audit: rollkin's mean-spin frame is second order alone, first order with rate increments", "[trajectory][audit]") {
  const auto alone = check(audit::Rollkin<Inc::exact, Frame::spin>{});
  INFO(alone.message());
  CHECK(alone.verdict == V::in_the_limit);
  CHECK(alone.order == Catch::Approx(2.0).margin(0.25));
  const auto coded = check(audit::Rollkin<Inc::coded, Frame::spin>{});
  INFO(coded.message());
  CHECK(coded.verdict == V::in_the_limit);
  CHECK(coded.order == Catch::Approx(1.0).margin(0.1));
}

TEST_CASE("audit: LAMMPS's sliding rate takes the radii, so a superposed spin adds -delta Omega x n", "[trajectory][audit]") {
  // Two spheres in LAMMPS's labels: j = p (radius 1), i = q (radius 0.45), overlap 0.02, contact
  // point at mid-overlap; n = (x_i − x_j)/r.
  using V3 = Eigen::Vector3d;
  const double radj = 1.0, radi = 0.45, delta = 0.02;
  const V3 n = V3(0.3, -0.5, 0.8).normalized();
  const V3 xj(0.2, 0.1, -0.3), xi = xj + (radi + radj - delta) * n;
  const auto c = rollkin::make_contact(xj, xi, V3(xj + (radj - delta / 2) * n), n,
                                       rollkin::sphere_curvature(radj, n), rollkin::sphere_curvature(radi, n))
                     .value();
  CHECK(audit::lammps_overlap(c) == Catch::Approx(delta).epsilon(1e-12));
  // a rigid motion of the pair, as rates: spin Omega about the origin plus a translation
  const V3 Om(0.7, -1.1, 0.4), v0(0.3, 0.2, -0.6);
  audit::PM3 rigid{V3(Om.cross(xj) + v0), V3(Om.cross(xi) + v0), Om, Om};
  CHECK(rollkin::tangential_deformation(c, rigid).norm() <= 1e-14);  // lever arms: objective rate
  const V3 expected = -delta * Om.cross(n);
  CHECK((audit::lammps_sliding(c, rigid) - expected).norm() <= 1e-14);
  CHECK(expected.norm() > 0.01);
  // and on any motion it is LAMMPS's formula, written out in LAMMPS's own terms:
  // vtr = vt − (radi ωi + radj ωj) × n, vt the tangential part of v_i − v_j
  const V3 vi(0.4, -0.2, 0.9), vj(-0.1, 0.5, 0.3), wi(1.3, 0.2, -0.7), wj(-0.4, 0.8, 0.6);
  const V3 vr = vi - vj, vt = vr - vr.dot(n) * n;
  const V3 vtr = vt - (radi * wi + radj * wj).cross(n);
  CHECK((audit::lammps_sliding(c, audit::PM3{vj, vi, wj, wi}) - vtr).norm() <= 1e-14);
}

TEST_CASE("audit: with an exact transport, LAMMPS's radii still leave a defect that does not fall with dt", "[trajectory][audit]") {
  // The rate alone: rollkin's step-rotation transport fed with LAMMPS's vtr stays at O(δ Ω)
  // on a rolling pair, while the same transport fed with the lever-arm rate converges at first
  // order (one trajectory each, to keep the cost small).
  rt::TrajectoryOptions o;
  o.shapes = {rt::TrajectoryShape::spheres};
  o.motions = {rt::TrajectoryMotion::rolling};
  const auto radii = check(audit::ExactTransportLammpsRate<true>{}, o);
  INFO(radii.message());
  CHECK(radii.verdict == V::not_objective);
  CHECK(radii.worst().defect.back() >= 0.02);
  const auto lever = check(audit::ExactTransportLammpsRate<false>{}, o);
  INFO(lever.message());
  CHECK(lever.verdict == V::in_the_limit);
  CHECK(lever.order == Catch::Approx(1.0).margin(0.1));
}

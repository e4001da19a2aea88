// The verdicts of docs/objectivity-audit.md's table, as tests: every peer model's history update
// (tests/audit/peer_models.hpp) through the trajectory checker with its default options (100
// steps over T = 1 at the coarsest dt, three halvings, observer rotating 3x the contact's rate).
// The table itself is printed by tests/audit/objectivity_audit.cpp.
#include <rollkin/testing/trajectory.hpp>

#include "audit/peer_models.hpp"
#include "support/catch.hpp"

namespace {
namespace rt = rollkin::check;
using audit::Frame;
using audit::Inc;
using V = rt::ObjectivityVerdict;

template <class M>
rt::TrajectoryReport check(const M& m) {
  return rt::trajectory_check(m);
}
}  // namespace

TEST_CASE("audit: the never-rotated control, LAMMPS, LIGGGHTS and Luding's unprojected spring are not objective", "[trajectory][audit]") {
  // O(1) defects that do not fall with dt, as coded and with exact increments alike
  const rt::TrajectoryReport reps[] = {
      check(audit::NeverRotated<Inc::rate>{}),      check(audit::NeverRotated<Inc::exact>{}),
      check(audit::LammpsHookeHistory<Inc::rate>{}), check(audit::LammpsHookeHistory<Inc::exact>{}),
      check(audit::LammpsGranular<Inc::rate>{}),     check(audit::LammpsGranular<Inc::exact>{}),
      check(audit::LiggghtsEpsd2<Inc::rate>{}),      check(audit::LiggghtsEpsd2<Inc::exact>{}),
      check(audit::LudingUnprojected<Inc::rate>{}),  check(audit::LudingUnprojected<Inc::exact>{})};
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
  // On the pure twisting trajectories the only response is the scalar twist spring: exact with
  // exact increments, first order with the codes' rate increments.
  rt::TrajectoryOptions o;
  o.motions = {rt::TrajectoryMotion::twisting};
  const auto exact = rt::trajectory_check(audit::LammpsGranular<Inc::exact>{}, o);
  INFO(exact.message());
  CHECK(exact.verdict == V::exact);
  const auto rate = rt::trajectory_check(audit::LammpsGranular<Inc::rate>{}, o);
  INFO(rate.message());
  CHECK(rate.verdict == V::in_the_limit);
  CHECK(rate.order == Catch::Approx(1.0).margin(0.1));
}

TEST_CASE("audit: YADE's small-angle rotate and the example driver are objective in the limit, at first order", "[trajectory][audit]") {
  for (const auto& r : {check(audit::YadeIncremental<Inc::rate>{}), check(audit::DriverCayley<Inc::rate>{})}) {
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
  const auto coded = check(audit::Rollkin<Inc::rate, Frame::spin>{});
  INFO(coded.message());
  CHECK(coded.verdict == V::in_the_limit);
  CHECK(coded.order == Catch::Approx(1.0).margin(0.1));
}

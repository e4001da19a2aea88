// The trajectory checker (include/rollkin/testing/trajectory.hpp): its trajectories, its
// known-good controls (exact and in-the-limit transports) and its known-bad controls, whose
// defects are predicted in closed form (docs/objectivity-audit.md, "Predicted defects").
#include <rollkin/rollkin.hpp>
#include <rollkin/testing/catch2_trajectory.hpp>
#include <rollkin/testing/trajectory.hpp>
#include <rollkin/transport.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <string>

#include "audit/peer_models.hpp"
#include "support/catch.hpp"

namespace {
namespace rt = rollkin::check;
using audit::Frame;
using audit::Inc;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

M3 rot3(const V3& axis, double a) { return rt::detail::rotation<3>(axis, a); }

/// p (radius 1, at the origin) spins about e1 at rate w; q (radius 0.5) rests on it along e3:
/// the normal stays e3 and q's contact material slides over p's along e2 at a_p w.
struct SpinningPair {
  double w = 1.0, rp = 1.0, rq = 0.5, delta = 0.015;
  rt::ContactSample<3> operator()(double t) const {
    rt::ContactSample<3> s;
    s.n = V3(0, 0, 1);
    s.p.R = rot3(V3(1, 0, 0), w * t);
    s.q.x = (rp + rq - delta) * s.n;
    s.x_c = (rp - delta / 2) * s.n;
    s.K_p = rollkin::sphere_curvature(rp, s.n);
    s.K_q = rollkin::sphere_curvature(rq, s.n);
    return s;
  }
};
/// An observer rotating uniformly about a fixed axis through the origin.
struct Uniform {
  V3 axis;
  double rate;
  rt::Placement<3> operator()(double t) const {
    rt::Placement<3> o;
    o.R = rot3(axis, rate * t);
    return o;
  }
};

rt::TrajectoryOptions one_level(int steps) {
  rt::TrajectoryOptions o;
  o.steps = steps;
  o.halvings = 0;
  return o;
}

/// Predicted defect of a history that is never rotated, with a steady increment u e2 (or e1)
/// per step and an observer spinning about n at Ω: after k of N steps the turned-back history
/// differs by u Σ_{j<k} (R(−jΩdt) − I) e2 = u Σ_{j<k} (sin jΩdt, cos jΩdt − 1); relative to the
/// largest force N u (∞-norms), the largest over k.
double predicted_never_rotated(int N, double Omega, double dt) {
  double s = 0, c = 0, worst = 0;
  for (int k = 1; k <= N; ++k) {
    const double a = (k - 1) * Omega * dt;
    s += std::sin(a);
    c += std::cos(a) - 1;
    worst = std::max({worst, std::abs(s), std::abs(c)});
  }
  return worst / N;
}
}  // namespace

TEST_CASE("built-in trajectories stay in contact and roll without slip when rolling", "[trajectory]") {
  for (auto sh : {rt::TrajectoryShape::spheres, rt::TrajectoryShape::sphere_on_plane, rt::TrajectoryShape::ellipsoids})
    for (auto mo : {rt::TrajectoryMotion::sliding, rt::TrajectoryMotion::rolling, rt::TrajectoryMotion::twisting,
                    rt::TrajectoryMotion::mixed}) {
      const rt::ContactTrajectory<3> traj(sh, mo, 99);
      CAPTURE(traj.name());
      for (double t : {0.0, 0.37, 1.0}) {
        const auto s = traj(t);
        REQUIRE_NOTHROW(rt::sample_contact<double, 3>(s));
        CHECK(std::abs(s.n.norm() - 1) <= 1e-14);
        // the contact point sits mid-way in the overlap: q's surface point is x_c - δ/2 n,
        // p's is x_c + δ/2 n; for spheres check the distances to the centres
        if (sh == rt::TrajectoryShape::spheres)
          CHECK(std::abs((s.x_c - s.p.x).dot(s.n) + (s.q.x - s.x_c).dot(s.n) - (s.q.x - s.p.x).norm()) <= 1e-14);
      }
      if (mo == rt::TrajectoryMotion::rolling && sh != rt::TrajectoryShape::ellipsoids) {
        // no slip: the sliding per step is O(h^2) against a rolling of O(h)
        const double h = 1e-4;
        const auto a = traj(0.5), b = traj(0.5 + h);
        const auto c = rt::sample_contact<double, 3>(b);
        const auto m = rt::sample_motion<double, 3>(a, b);
        CHECK(rollkin::tangential_deformation(c, m).norm() <= 1e-6 * h);
        CHECK(rollkin::rolling_type3(c, m).value().norm() >= 0.3 * h);
      }
      if (mo == rt::TrajectoryMotion::sliding && sh != rt::TrajectoryShape::sphere_on_plane) {
        const auto a = traj(0.5), b = traj(0.51);
        const auto m = rt::sample_motion<double, 3>(a, b);
        CHECK(rollkin::relative_rotation(rt::sample_contact<double, 3>(b), m).norm() <= 1e-14);
        CHECK(rollkin::tangential_deformation(rt::sample_contact<double, 3>(b), m).norm() >= 1e-3);
      }
    }
  CHECK_THROWS_AS(rt::ContactTrajectory<2>(rt::TrajectoryShape::spheres, rt::TrajectoryMotion::twisting, 1),
                  std::invalid_argument);
}

TEST_CASE("known good: rollkin's step-rotation transport is exactly objective on every trajectory", "[trajectory]") {
  const auto rep = rt::trajectory_check(audit::Rollkin<Inc::exact, Frame::step>{});
  INFO(rep.message());
  CHECK(rep.ok);
  CHECK(rep.verdict == rt::ObjectivityVerdict::exact);
  CHECK(rep.worst_defect <= 1e-12);
  CHECK(rep.results.size() == 12);
  // an exact law's report shows no orders (its defects are rounding) and says so
  const std::string msg = rep.message();
  CHECK(msg.find("at rounding on every trajectory and time step") != std::string::npos);
  CHECK(msg.find("; order ") == std::string::npos);
  CHECK(msg.find("lowest order") == std::string::npos);
  CHECK(msg.find("growth") == std::string::npos);
  CHECK(msg.find("spheres, sliding: exactly objective, defect ") != std::string::npos);
  CHECK(msg.find("; at rounding (no order)") != std::string::npos);
  // the Catch2 adapter, asking for exactness
  rt::TrajectoryOptions o;
  o.require_exact = true;
  ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(audit::Rollkin<Inc::exact, Frame::step>{}, o);
}

TEST_CASE("known good in the limit: the mean-spin frame converges at second order, rate increments at first", "[trajectory]") {
  const auto spin = rt::trajectory_check(audit::Rollkin<Inc::exact, Frame::spin>{});
  INFO(spin.message());
  CHECK(spin.ok);
  CHECK(spin.verdict == rt::ObjectivityVerdict::in_the_limit);
  for (const auto& r : spin.results)
    if (r.verdict != rt::ObjectivityVerdict::exact) {
      CAPTURE(r.trajectory);
      CHECK(r.order == Catch::Approx(2.0).margin(0.25));
    }
  const auto rate = rt::trajectory_check(audit::Rollkin<Inc::rate, Frame::step>{});
  INFO(rate.message());
  CHECK(rate.ok);
  CHECK(rate.order == Catch::Approx(1.0).margin(0.15));
  ROLLKIN_CHECK_OBJECTIVE_OVER_TIME(audit::Rollkin<Inc::rate, Frame::step>{});
}

TEST_CASE("known bad: a never-rotated spring has the predicted O(1) defect under a spin about n", "[trajectory]") {
  // Ω T = 3: the observer spins three times as fast as p (w = 1), about the normal e3.
  const SpinningPair pair;
  const Uniform obs{V3(0, 0, 1), 3.0};
  for (int N : {50, 100, 400}) {
    const auto r = rt::trajectory_defect(audit::NeverRotated<Inc::exact>{}, pair, obs, 1.0, one_level(N));
    const double pred = predicted_never_rotated(N, 3.0, 1.0 / N);
    CAPTURE(N, pred);
    CHECK(r.defect[0] == Catch::Approx(pred).epsilon(1e-9));
    CHECK(r.verdict == rt::ObjectivityVerdict::not_objective);
    // LIGGGHTS epsd2 stores its rolling torque the same way: the same defect (increments along e1)
    const auto l = rt::trajectory_defect(audit::LiggghtsEpsd2<Inc::exact>{}, pair, obs, 1.0, one_level(N));
    CHECK(l.defect[0] == Catch::Approx(pred).epsilon(1e-9));
  }
  // the continuum limit: max(|sin ΩT|/ΩT... ) -> |sin 3/3 - 1| = 0.95296
  CHECK(predicted_never_rotated(100000, 3.0, 1e-5) == Catch::Approx(1 - std::sin(3.0) / 3).epsilon(1e-4));
  // and the checker calls it O(1): no convergence over three halvings
  rt::TrajectoryOptions o;
  o.steps = 50;
  const auto c = rt::trajectory_defect(audit::NeverRotated<Inc::exact>{}, pair, obs, 1.0, o);
  CHECK(c.verdict == rt::ObjectivityVerdict::not_objective);
  CHECK(std::abs(c.order) <= 0.05);
  CHECK(c.growth_exponent >= 1.0);  // the defect grows with the number of steps
}

TEST_CASE("known bad in the limit: projection (gran/hooke/history) loses cos(Omega dt) per step", "[trajectory]") {
  // Observer rotation about the tangent e1, perpendicular to the spring (along e2): each step
  // the stored spring, tilted out of the new tangent plane, is projected back and shortened by
  // c = cos(Ω dt). Pulled back, ξ_k = c ξ_{k-1} + u: relative defect 1 - (1 - c^N)/(N (1 - c))
  // ≈ Ω² T dt / 4: first order.
  const SpinningPair pair;
  const double Omega = 3.0;
  const Uniform obs{V3(1, 0, 0), Omega};
  rt::TrajectoryOptions o;
  o.steps = 50;
  const auto r = rt::trajectory_defect(audit::LammpsHookeHistory<Inc::exact>{}, pair, obs, 1.0, o);
  for (std::size_t i = 0; i < r.dt.size(); ++i) {
    const int N = static_cast<int>(std::lround(1.0 / r.dt[i]));
    const double c = std::cos(Omega * r.dt[i]);
    // (the checker measures every time step against the coarsest one's force N0 sin(dt0),
    // the spring's final length a_p N sin(w dt), w = 1)
    const int N0 = o.steps;
    const double ratio = N * std::sin(1.0 / N) / (N0 * std::sin(1.0 / N0));
    const double pred = ratio * (1 - (1 - std::pow(c, N)) / (N * (1 - c)));
    CAPTURE(N, pred);
    CHECK(r.defect[i] == Catch::Approx(pred).epsilon(1e-8));
    CHECK(r.defect[i] == Catch::Approx(Omega * Omega * r.dt[i] / 4).epsilon(0.08));
  }
  CHECK(r.order == Catch::Approx(1.0).margin(0.05));
  CHECK(r.verdict == rt::ObjectivityVerdict::in_the_limit);
  // pair granular's rescaling repairs this one case exactly (a single direction keeps its length)
  const auto g = rt::trajectory_defect(audit::LammpsGranular<Inc::exact>{}, pair, obs, 1.0, o);
  CHECK(g.verdict == rt::ObjectivityVerdict::exact);
  // but a spin about n defeats both: the projection does nothing then
  const Uniform spin{V3(0, 0, 1), Omega};
  const auto s = rt::trajectory_defect(audit::LammpsHookeHistory<Inc::exact>{}, pair, spin, 1.0, one_level(100));
  CHECK(s.defect[0] == Catch::Approx(predicted_never_rotated(100, Omega, 0.01)).epsilon(1e-9));
}

TEST_CASE("known bad in the limit: YADE's small-angle rotate grows the spring by sqrt(1 + phi^2) per step", "[trajectory]") {
  // Spin about n at Ω: x -= x × (φ n), φ ≈ Ω dt, is (1 + iφ) in the tangent plane; pulled back,
  // f_k = (1 + iφ) e^{-iφ} f_{k-1} - i u (f along e2 as the complex i): relative defect
  // ≈ Ω² T dt / 4, first order (φ is the normal part of the log-map spin: exact to O(dt³)).
  const SpinningPair pair;
  const double Omega = 3.0;
  const Uniform obs{V3(0, 0, 1), Omega};
  rt::TrajectoryOptions o;
  o.steps = 50;
  const auto r = rt::trajectory_defect(audit::YadeIncremental<Inc::exact>{}, pair, obs, 1.0, o);
  for (std::size_t i = 0; i < r.dt.size(); ++i) {
    const int N = static_cast<int>(std::lround(1.0 / r.dt[i]));
    const double phi = Omega * r.dt[i];
    const std::complex<double> g = std::complex<double>(1, phi) * std::exp(std::complex<double>(0, -phi));
    std::complex<double> f = 0;
    double worst = 0;
    for (int k = 1; k <= N; ++k) {
      f = g * f - std::complex<double>(0, 1);
      const std::complex<double> d = f - std::complex<double>(0, -k);
      worst = std::max({worst, std::abs(d.real()), std::abs(d.imag())});
    }
    CAPTURE(N);
    CHECK(r.defect[i] == Catch::Approx(worst / N).epsilon(0.01));
  }
  CHECK(r.order == Catch::Approx(1.0).margin(0.05));
}

TEST_CASE("the checker reports where the worst defect occurred and how it grows", "[trajectory]") {
  rt::TrajectoryOptions o;
  o.shapes = {rt::TrajectoryShape::spheres};
  o.motions = {rt::TrajectoryMotion::mixed};
  const auto rep = rt::trajectory_check(audit::LammpsHookeHistory<Inc::rate>{}, o);
  INFO(rep.message());
  REQUIRE(rep.results.size() == 1);
  const auto& r = rep.worst();
  CHECK_FALSE(rep.ok);
  CHECK(r.trajectory == "spheres, mixed");
  CHECK(r.worst_step >= 1);
  CHECK(r.worst_step <= o.steps);
  CHECK(r.worst_time == Catch::Approx(r.worst_step * r.dt[0]));
  CHECK(r.worst_output == "force");
  CHECK(r.growth_steps == std::vector<int>{6, 12, 25, 50, 100});
  CHECK(r.per_step.size() == 100);
  CHECK(*std::max_element(r.per_step.begin(), r.per_step.end()) == r.defect[0]);
  CHECK(std::is_sorted(r.growth.begin(), r.growth.end()));
  CHECK(r.dt.size() == 4);
  CHECK(r.dt[3] == Catch::Approx(r.dt[0] / 8));
  // the message gives the order, and the growth as values: the running maximum after N/16 and
  // after N steps and their ratio
  std::ostringstream growth;
  growth.precision(3);
  growth << "; growth " << r.growth.front() << " after 6 steps to " << r.growth.back() << " after 100 (x"
         << r.growth.back() / r.growth.front() << ", exponent " << r.growth_exponent << ")";
  CHECK(rep.message().find(growth.str()) != std::string::npos);
  CHECK(r.growth.back() / r.growth.front() > 2);  // this law's defect accumulates
  CHECK(rep.message().find("lowest order in dt ") != std::string::npos);
  CHECK(rep.message().find("; order ") != std::string::npos);
}

namespace {
/// 2D: a scalar tangential spring along perp(n) (needs no transport: exact) and a vector spring
/// never rotated (not objective).
template <bool ScalarHistory>
struct Spring2D {
  using Scalar = double;
  static constexpr int Dim = 2;
  struct State { rollkin::Contact<double, 2> old; double s = 0; Eigen::Vector2d v = Eigen::Vector2d::Zero(); };
  State start(const rollkin::Contact<double, 2>& c) const { return {c, 0.0, Eigen::Vector2d::Zero()}; }
  rt::ContactResponse<double, 2> step(State& st, const rollkin::Contact<double, 2>& c,
                                      const rollkin::PairMotion<double, 2>& m, double) const {
    const Eigen::Vector2d t(-c.n()(1), c.n()(0));
    const Eigen::Vector2d d = c.projector() * rollkin::finite_deformation(st.old, m);
    st.s += t.dot(d);
    st.v += d;
    st.old = c;
    rt::ContactResponse<double, 2> r;
    r.force = ScalarHistory ? Eigen::Vector2d(-st.s * t) : Eigen::Vector2d(-st.v);
    r.torque_q(0) = c.r_q()(0) * r.force(1) - c.r_q()(1) * r.force(0);
    r.torque_p(0) = -(c.r_p()(0) * r.force(1) - c.r_p()(1) * r.force(0));
    return r;
  }
};
}  // namespace

TEST_CASE("2D: a scalar tangential history is exactly objective, a stored vector is not", "[trajectory]") {
  const auto good = rt::trajectory_check(Spring2D<true>{});
  INFO(good.message());
  CHECK(good.results.size() == 9);  // three shapes x sliding, rolling, mixed
  CHECK(good.verdict == rt::ObjectivityVerdict::exact);
  const auto bad = rt::trajectory_check(Spring2D<false>{});
  INFO(bad.message());
  CHECK(bad.verdict == rt::ObjectivityVerdict::not_objective);
  CHECK(bad.worst_defect >= 0.1);
}

// The contact law of springs.hpp (theory §13): closed forms of a sphere on a plane integrated by a
// tiny test-side integrator (the slip-to-roll 5/7 law, rolling resistance, twisting arrest, the
// rolling spring-slider loop), p <-> q relabelling, 2D = 3D embedding, the spheres path against the
// general path, bad input, float against double. Its objectivity over whole trajectories:
// test_trajectory_springs.cpp.
//
// The plane is the general Contact with K^p = 0 (plane_curvature), fixed (no motion of p), its
// reference point at the origin; the sphere q (radius R, mass m, I = 2/5 m R²) is held at the
// equilibrium overlap δ0 = m g / kn (its height is not integrated: nothing in these tests moves
// it, the normal force stays m g), with the contact point mid-way in the overlap, lever arm
// r^q = −(R − δ0/2) n. Integrator: symplectic Euler — positions with the current velocities, the
// law on the end-of-step contact with the step's motion (v dt, ω dt), then the velocities.
#include <rollkin/rollkin.hpp>
#include <rollkin/springs.hpp>
#include <rollkin/testing.hpp>

#include <cmath>
#include <limits>

#include "support/catch.hpp"

namespace {
namespace springs_test {
namespace rk = rollkin;
using V3 = Eigen::Vector3d;
using V2 = Eigen::Vector2d;
using rk::HistoryTransport;
using rk::RollingSpringMeasure;

constexpr double R = 1, mass = 1, g = 1, inertia = 0.4 * mass * R * R, kn = 1e4, delta0 = mass * g / kn;
constexpr double arm = R - delta0 / 2;  // the lever arm |r^q|

struct Sphere {
  V3 x = V3(0, 0, R - delta0), v = V3::Zero(), w = V3::Zero();
};

rk::Contact<double, 3> on_plane(const V3& x) {
  const V3 n = V3::UnitZ();
  const V3 xc(x(0), x(1), -delta0 / 2);
  return rk::make_contact(V3::Zero().eval(), x, xc, n, rk::plane_curvature<double, 3>(), rk::sphere_curvature(R, n))
      .value();
}

/// One symplectic Euler step of the sphere on the fixed plane; returns the law's response.
rk::SpringResponse<double, 3> advance(const rk::SpringLaw<double>& law, Sphere& s, rk::SpringHistory<double, 3>& h,
                                      double dt) {
  rk::PairMotion<double, 3> m;
  m.du_q = s.v * dt;
  m.dth_q = s.w * dt;
  s.x += m.du_q;
  const auto r = rk::spring_update(law, on_plane(s.x), delta0, R, m, dt, mass, h).value();
  s.v += r.force * (dt / mass);
  s.v(2) = 0;  // held at the equilibrium overlap (F_n = m g, balanced by gravity)
  s.w += r.torque_q * (dt / inertia);
  return r;
}

rk::SpringLaw<double> plane_law() {
  rk::SpringLaw<double> l;
  l.kn = kn;
  l.kt = 1e4;
  l.gamma_t = 20;  // damping ratio 0.19 of the tangential contact mode
  l.mu = 0.2;
  return l;
}

}  // namespace springs_test
}  // namespace

TEST_CASE("springs: a sphere launched sliding without spin stops slipping at 5 v0/7", "[springs]") {
  using namespace springs_test;
  // While it slides, friction μ m g decelerates the slip s = v − a ω at μ g (1 + m a²/I); it stops
  // at t* = v0 / (μ g (1 + m a²/I)) (= 2 v0/(7 μ g) for a = R). The update conserves the angular
  // momentum about the contact point, m a v + I ω_y, exactly, so the rolling speed is
  // v0 m a²/(I + m a²) (5 v0/7 to O(δ0/R) = 1e-4).
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project}) {
    const auto law = [&] { auto l = plane_law(); l.transport = t; return l; }();
    Sphere s;
    s.v(0) = 1;
    rk::SpringHistory<double, 3> h;
    const double dt = 1e-4;
    double t_stick = -1;
    for (int k = 1; k <= 30000; ++k) {
      const auto r = advance(law, s, h, dt);
      CHECK(r.fn == Catch::Approx(mass * g).epsilon(1e-12));
      if (k > 10 && t_stick < 0 && !r.sliding) t_stick = k * dt;
    }
    const double t_star = 1.0 / (law.mu * g * (1 + mass * arm * arm / inertia));
    // t* is the rigid-plastic prediction: the spring-dashpot leaves the limit when the dashpot's
    // share of the force is no longer needed, within its relaxation time γ_t m/kt of t*
    CAPTURE(t_stick, t_star);
    CHECK(std::abs(t_stick - t_star) <= law.gamma_t * mass / law.kt + 5 * dt);
    CHECK(t_star == Catch::Approx(2.0 / (7 * law.mu * g)).epsilon(2e-4));
    const double v_roll = mass * arm * arm / (inertia + mass * arm * arm);
    CHECK(s.v(0) == Catch::Approx(v_roll).epsilon(1e-9));  // at rest relative to the plane: rolling
    CHECK(s.v(0) == Catch::Approx(5.0 / 7.0).epsilon(1e-4));
    CHECK(s.w(1) * arm == Catch::Approx(s.v(0)).epsilon(1e-9));
    CHECK(std::abs(s.v(1)) <= 1e-12);
  }
}

TEST_CASE("springs: with rolling resistance a rolling sphere decelerates at 5 μ_r g/7 and stops in the predicted distance",
          "[springs]") {
  using namespace springs_test;
  // The rolling couple is limited to M = μ_r F_n R (R_eff = R on a plane); rolling without slip
  // (m v' = F, I ω' = −a F − M, v = a ω) decelerates at M a/(I + m a²) = 5 μ_r g/7 (a = R).
  auto law = plane_law();
  law.mu = 0.5;  // > 5 μ_r/7: the contact does not slip
  law.kr = 1e3;
  law.gamma_r = 10;
  law.mu_r = 0.2;
  for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
    law.rolling = measure;
    Sphere s;
    s.v(0) = 1;
    s.w(1) = 1 / arm;
    rk::SpringHistory<double, 3> h;
    const double dt = 2e-4, decel = law.mu_r * mass * g * R * arm / (inertia + mass * arm * arm);
    const double t_stop = 1 / decel, dist = 1 / (2 * decel);
    CHECK(decel == Catch::Approx(5 * law.mu_r * g / 7).epsilon(2e-4));
    double x_stop = -1, t_seen = -1;
    int limited = 0;
    const int n = static_cast<int>(1.2 * t_stop / dt);
    for (int k = 1; k <= n; ++k) {
      const auto r = advance(law, s, h, dt);
      limited += r.rolling_limited;
      CHECK_FALSE(r.sliding);
      const double t = k * dt;
      if (k == static_cast<int>(0.5 * t_stop / dt)) {
        // mid-way: v = v0 − decel t, to the spring's transient (its elastic travel μ_r F_n / kr)
        CHECK(s.v(0) == Catch::Approx(1 - decel * t).margin(1e-3));
      }
      if (x_stop < 0 && s.v(0) <= 0) {
        x_stop = s.x(0);
        t_seen = t;
      }
    }
    CHECK(limited > n / 2);
    CHECK(t_seen == Catch::Approx(t_stop).epsilon(2e-3));
    CHECK(x_stop == Catch::Approx(dist).epsilon(2e-3));
    // afterwards it rocks on the rolling spring and comes to rest near x_stop
    CHECK(std::abs(s.v(0)) <= 1e-2);
  }
}

TEST_CASE("springs: a spinning sphere pressed on a plane stops twisting at the predicted time", "[springs]") {
  using namespace springs_test;
  // The twisting moment is limited to μ_tw F_n a: I ω' = −μ_tw m g a stops a spin ω0 at
  // t = I ω0 / (μ_tw m g a), a = √(R δ0) (contact radius) or R (effective radius).
  for (const auto which : {rk::TwistArm::contact_radius, rk::TwistArm::effective_radius}) {
    auto law = plane_law();
    law.ktw = 1e3;  // the spring reaches the limit within the first step (θ = M/ktw = 5e-5 rad)
    law.gamma_tw = 0.05;
    law.twist_arm = which;
    const double a = which == rk::TwistArm::contact_radius ? std::sqrt(R * delta0) : R;
    law.mu_tw = 0.05 * R / a;  // the same limiting moment, 0.05 m g R, for both arms
    Sphere s;
    s.w(2) = 0.25;
    rk::SpringHistory<double, 3> h;
    const double dt = 1e-3, t_stop = inertia * 0.25 / (law.mu_tw * mass * g * a);
    double t_seen = -1;
    for (int k = 1; k <= static_cast<int>(1.5 * t_stop / dt); ++k) {
      const auto r = advance(law, s, h, dt);
      if (k > 1 && k < static_cast<int>(0.9 * t_stop / dt)) {
        CHECK(r.twisting_limited);
        CHECK(r.torque_q(2) == Catch::Approx(-law.mu_tw * mass * g * a).epsilon(1e-12));
      }
      CHECK(r.force.head<2>().norm() <= 1e-12);  // a pure spin slides nothing
      if (t_seen < 0 && s.w(2) <= 0) t_seen = k * dt;
    }
    // to the step and the dashpot's relaxation time γ_tw m/ktw (the moment leaves the limit when
    // the spin falls below γ_tw m M/(I ktw); see the sliding case)
    CHECK(t_seen == Catch::Approx(t_stop).margin(2 * dt + law.gamma_tw * mass / law.ktw));
  }
}

TEST_CASE("springs: the rolling spring under a reversal of rolling traces the elastic-then-plastic loop", "[springs]") {
  using namespace springs_test;
  // Prescribed rolling without slip (du^q = a dφ e_x, dθ^q = dφ e_y): the rolling displacement is
  // s = R φ (Type 3 and Type 1 alike on a plane) and the spring-slider gives F = kr ρ with
  // loading F = min(kr s, Fmax), after a reversal at s = S (F = Fmax) F = max(Fmax − kr (S − s),
  // −Fmax), after the next one at −S F = min(−Fmax + kr (s + S), Fmax); the couple on q is −R F e_y.
  for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1})
    for (const auto t : {HistoryTransport::exact, HistoryTransport::project}) {
      rk::SpringLaw<double> law;
      law.kn = kn;
      law.kr = 2e3;
      law.mu_r = 0.1;
      law.rolling = measure;
      law.transport = t;
      const double fmax = law.mu_r * mass * g, S = 3 * fmax / law.kr, ds = S / 300;
      Sphere sp;
      rk::SpringHistory<double, 3> h;
      double s = 0, smax = 0;
      int phase = 0, elastic = 0, plastic = 0;
      const auto expected = [&](double x) {
        if (phase == 0) return std::min(law.kr * x, fmax);
        if (phase == 1) return std::max(fmax - law.kr * (S - x), -fmax);
        return std::min(-fmax + law.kr * (x + S), fmax);
      };
      for (int k = 0; k < 1500; ++k) {
        const double dir = phase == 1 ? -1 : 1;
        rk::PairMotion<double, 3> m;
        const double dphi = dir * ds / R;
        m.dth_q = V3(0, dphi, 0);
        m.du_q = V3(arm * dphi, 0, 0);
        sp.x += m.du_q;
        s += dir * ds;
        const auto r = rk::spring_update(law, on_plane(sp.x), delta0, R, m, 1e-3, mass, h).value();
        const double F = -r.torque_q(1) / R;
        CAPTURE(k, phase, s);
        CHECK(F == Catch::Approx(expected(s)).margin(1e-9 * fmax));
        (r.rolling_limited ? plastic : elastic) += 1;
        CHECK(std::abs(r.torque_q(0)) + std::abs(r.torque_q(2)) <= 1e-12);
        smax = std::max(smax, std::abs(s));
        if (phase == 0 && s >= S - ds / 2) phase = 1;
        else if (phase == 1 && s <= -S + ds / 2) phase = 2;
      }
      CHECK(phase == 2);
      CHECK(elastic > 100);
      CHECK(plastic > 100);
    }
}

namespace {
namespace springs_test {

/// A law with every mode on and limits that the random steps below reach now and then.
rk::SpringLaw<double> random_law(HistoryTransport t, RollingSpringMeasure measure) {
  rk::SpringLaw<double> l;
  l.kn = 50;
  l.gamma_n = 0.3;
  l.kt = 20;
  l.gamma_t = 0.2;
  l.mu = 0.4;
  l.kr = 10;
  l.gamma_r = 0.1;
  l.mu_r = 0.3;
  l.ktw = 2;
  l.gamma_tw = 0.05;
  l.mu_tw = 0.5;
  l.transport = t;
  l.rolling = measure;
  return l;
}

/// A random step motion of size about `h`.
template <int D>
rk::PairMotion<double, D> random_step(rk::testing::Random& r, double h) {
  rk::PairMotion<double, D> m;
  m.du_p = h * r.vector<rk::Vec<double, D>>();
  m.du_q = h * r.vector<rk::Vec<double, D>>();
  m.dth_p = h * r.vector<rk::Rot<double, D>>();
  m.dth_q = h * r.vector<rk::Rot<double, D>>();
  return m;
}

template <int D>
double max_abs(const rk::SpringResponse<double, D>& a) {
  return std::max({a.force.cwiseAbs().maxCoeff(), a.torque_p.cwiseAbs().maxCoeff(), a.torque_q.cwiseAbs().maxCoeff()});
}

/// Runs `steps` random steps of two overlapping spheres along a random walk of their centres,
/// calling f(contact at the end of the step, step motion).
template <int D, class F>
void random_walk(std::uint64_t seed, int steps, F&& f) {
  rk::testing::Random r(seed);
  using V = rk::Vec<double, D>;
  V xp = r.vector<V>(), dir = r.vector<V>();
  dir /= dir.norm();
  const double rp = 1.0 + 0.2 * r.uniform(), rq = 0.5 + 0.1 * r.uniform();
  V xq = xp + (rp + rq - 0.02) * dir;
  for (int k = 0; k < steps; ++k) {
    auto m = random_step<D>(r, 0.01);
    xp += m.du_p;
    xq += m.du_q;
    // keep the overlap about 0.02: move q back onto the sphere of radius rp + rq − 0.02 around p
    const V l = xq - xp;
    const V xq_new = xp + (rp + rq - 0.02 - 0.005 * std::sin(0.3 * k)) * l / l.norm();
    m.du_q += xq_new - xq;
    xq = xq_new;
    f(rk::SphereContact<double, D>::unchecked(xp, xq, rp, rq), m, rp, rq);
  }
}

}  // namespace springs_test
}  // namespace

TEMPLATE_TEST_CASE_SIG("springs: p <-> q relabelling negates the force, swaps the torques and keeps the history",
                       "[springs]", ((int D), D), 2, 3) {
  using namespace springs_test;
  // Under p <-> q: n -> −n, the sliding spring (q's displacement relative to p's) changes sign,
  // the rolling spring (Type 3 and R_eff dθ^rel × n are order-free) and the twist (dθ^rel·n) do not.
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
    for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
      const auto law = random_law(t, measure);
      rk::SpringHistory<double, D> h1, h2;
      int sliding = 0;
      random_walk<D>(7, 60, [&](const rk::SphereContact<double, D>& c, const rk::PairMotion<double, D>& m, double rp,
                                double rq) {
        const auto c2 = rk::SphereContact<double, D>::unchecked(c.x_q(), c.x_p(), rq, rp);
        const auto a = rk::spring_update(law, c, m, 0.01, 0.7, h1).value();
        const auto b = rk::spring_update(law, c2, rk::swapped(m), 0.01, 0.7, h2).value();
        const double tol = 1e-12 * std::max(1.0, max_abs<D>(a));
        CHECK((a.force + b.force).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_p - b.torque_q).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_q - b.torque_p).cwiseAbs().maxCoeff() <= tol);
        CHECK(a.sliding == b.sliding);
        CHECK(a.rolling_limited == b.rolling_limited);
        CHECK(a.twisting_limited == b.twisting_limited);
        CHECK((h1.tangential + h2.tangential).norm() <= 1e-12);
        CHECK((h1.rolling - h2.rolling).norm() <= 1e-12);
        CHECK(std::abs(h1.twist - h2.twist) <= 1e-12);
        CHECK((h1.n + h2.n).norm() <= 1e-15);
        sliding += a.sliding;
      });
      CHECK(sliding > 0);
    }
}

TEST_CASE("springs: the 2D law is the 3D law of an in-plane motion", "[springs]") {
  using namespace springs_test;
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
    for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
      const auto law = random_law(t, measure);
      rk::SpringHistory<double, 2> h2;
      rk::SpringHistory<double, 3> h3;
      random_walk<2>(11, 60, [&](const rk::SphereContact<double, 2>& c, const rk::PairMotion<double, 2>& m, double rp,
                                 double rq) {
        const auto c3 = rk::SphereContact<double, 3>::unchecked(rk::detail::embed_vec<double>(c.x_p()), rk::detail::embed_vec<double>(c.x_q()), rp, rq);
        const auto m3 = rk::embed(m);
        const auto a = rk::spring_update(law, c, m, 0.01, 0.7, h2).value();
        const auto b = rk::spring_update(law, c3, m3, 0.01, 0.7, h3).value();
        const double tol = 1e-12 * std::max(1.0, max_abs<2>(a));
        CHECK((a.force - b.force.head<2>()).cwiseAbs().maxCoeff() <= tol);
        CHECK(std::abs(b.force(2)) <= tol);
        CHECK(std::abs(a.torque_p(0) - b.torque_p(2)) <= tol);
        CHECK(std::abs(a.torque_q(0) - b.torque_q(2)) <= tol);
        CHECK(b.torque_p.head<2>().cwiseAbs().maxCoeff() <= tol);
        CHECK(a.sliding == b.sliding);
        CHECK(a.rolling_limited == b.rolling_limited);
        CHECK((h2.tangential - h3.tangential.head<2>()).norm() <= 1e-12);
        CHECK((h2.rolling - h3.rolling.head<2>()).norm() <= 1e-12);
        CHECK(h3.twist == 0);
      });
    }
}

TEMPLATE_TEST_CASE_SIG("springs: the spheres path is the general path with sphere_curvature", "[springs]", ((int D), D), 2,
                       3) {
  using namespace springs_test;
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
    for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
      const auto law = random_law(t, measure);
      rk::SpringHistory<double, D> h1, h2;
      random_walk<D>(13, 60, [&](const rk::SphereContact<double, D>& c, const rk::PairMotion<double, D>& m, double,
                                 double) {
        const auto a = rk::spring_update(law, c, m, 0.01, 0.7, h1).value();
        const auto b = rk::spring_update(law, c.contact(), c.overlap(), c.effective_radius(), m, 0.01, 0.7, h2).value();
        const double tol = 1e-12 * std::max(1.0, max_abs<D>(a));
        CHECK((a.force - b.force).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_p - b.torque_p).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_q - b.torque_q).cwiseAbs().maxCoeff() <= tol);
        CHECK(a.fn == Catch::Approx(b.fn).epsilon(1e-13));
        CHECK(a.sliding == b.sliding);
        CHECK((h1.rolling - h2.rolling).norm() <= 1e-12);
      });
    }
}

TEST_CASE("springs: bad input gives its status and leaves the history unchanged", "[springs]") {
  using namespace springs_test;
  const auto law = random_law(HistoryTransport::exact, RollingSpringMeasure::type3);
  const auto c = rk::SphereContact<double, 3>::unchecked(V3::Zero(), V3(1.45, 0, 0), 1.0, 0.5);
  rk::SpringHistory<double, 3> h0;
  h0.tangential = V3(0, 1e-3, 2e-3);
  h0.rolling = V3(0, -1e-3, 0);
  h0.twist = 0.01;
  h0.n = V3::UnitX();
  rk::PairMotion<double, 3> m;
  m.du_q = V3(0, 1e-3, 0);
  m.dth_q = V3(1e-3, 0, 2e-3);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto expect = [&](rk::Status want, const rk::SpringLaw<double>& l, const rk::PairMotion<double, 3>& mm,
                          double dt, double me, rk::SpringHistory<double, 3> h) {
    const auto before = h;
    const auto r = rk::spring_update(l, c, mm, dt, me, h);
    CAPTURE(rk::status_name(want));
    CHECK(r.status() == want);
    CHECK_FALSE(r.ok());
    CHECK(r.value_or_fallback().force == V3::Zero());
    CHECK(h.tangential == before.tangential);
    CHECK(h.rolling == before.rolling);
    CHECK((h.twist == before.twist || (std::isnan(h.twist) && std::isnan(before.twist))));
    CHECK(h.n == before.n);
  };
  {
    auto h = h0;
    REQUIRE(rk::spring_update(law, c, m, 0.01, 1.0, h).ok());
  }
  auto bad_m = m;
  bad_m.dth_p(1) = nan;
  expect(rk::Status::non_finite_input, law, bad_m, 0.01, 1.0, h0);
  auto bad_h = h0;
  bad_h.rolling(2) = inf;
  expect(rk::Status::non_finite_input, law, m, 0.01, 1.0, bad_h);
  bad_h = h0;
  bad_h.twist = nan;
  expect(rk::Status::non_finite_input, law, m, 0.01, 1.0, bad_h);
  for (const double dt : {0.0, -0.01, nan, inf}) expect(rk::Status::invalid_time_step, law, m, dt, 1.0, h0);
  for (const double me : {0.0, -1.0, nan, inf}) expect(rk::Status::invalid_mass, law, m, 0.01, me, h0);
  double rk::SpringLaw<double>::*coefficients[] = {
      &rk::SpringLaw<double>::kn,      &rk::SpringLaw<double>::gamma_n, &rk::SpringLaw<double>::kt,
      &rk::SpringLaw<double>::gamma_t, &rk::SpringLaw<double>::mu,      &rk::SpringLaw<double>::kr,
      &rk::SpringLaw<double>::gamma_r, &rk::SpringLaw<double>::mu_r,    &rk::SpringLaw<double>::ktw,
      &rk::SpringLaw<double>::gamma_tw, &rk::SpringLaw<double>::mu_tw};
  for (auto k : coefficients)
    for (const double v : {-1.0, nan, inf}) {
      auto l = law;
      l.*k = v;
      CHECK(rk::check(l) == rk::Status::invalid_law_parameter);
      expect(rk::Status::invalid_law_parameter, l, m, 0.01, 1.0, h0);
    }
  CHECK(rk::check(law) == rk::Status::ok);
  CHECK(rk::check(rk::SpringLaw<double>{}) == rk::Status::ok);  // all zero: valid (no force)
  // a stored normal that is not unit, or opposite to the new one (exact and classical transports)
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical}) {
    auto l = law;
    l.transport = t;
    bad_h = h0;
    bad_h.n = V3(0.5, 0, 0);
    expect(rk::Status::non_unit_normal, l, m, 0.01, 1.0, bad_h);
    bad_h.n = -V3::UnitX();
    bad_h.tangential = h0.tangential;
    expect(rk::Status::opposite_normals, l, m, 0.01, 1.0, bad_h);
  }
  // finite input whose result overflows
  auto huge = law;
  huge.kt = 1e300;
  huge.mu = 1e300;
  huge.kn = 1e300;
  bad_m = m;
  bad_m.du_q = V3(0, 1e300, 0);
  expect(rk::Status::non_finite_result, huge, bad_m, 0.01, 1.0, h0);
  // the general path: R_eff, the overlap, a singular curvature sum with Type 3 rolling on
  const auto cc = c.contact();
  rk::SpringHistory<double, 3> h = h0;
  for (const double re : {0.0, -1.0, nan}) {
    CHECK(rk::spring_update(law, cc, 0.05, re, m, 0.01, 1.0, h).status() == rk::Status::invalid_size);
    CHECK(h.tangential == h0.tangential);
  }
  CHECK(rk::spring_update(law, cc, nan, 0.3, m, 0.01, 1.0, h).status() == rk::Status::invalid_size);
  const auto flat = rk::make_contact(V3::Zero().eval(), V3(1, 0, 0).eval(), V3(0.5, 0, 0).eval(), V3::UnitX().eval(),
                                     rk::plane_curvature<double, 3>(), rk::plane_curvature<double, 3>())
                        .value();
  CHECK(rk::spring_update(law, flat, 0.05, 1.0, m, 0.01, 1.0, h).status() == rk::Status::singular_curvature_sum);
  CHECK(h.rolling == h0.rolling);
  auto type1 = law;
  type1.rolling = RollingSpringMeasure::type1;  // Type 1 needs no curvature sum
  CHECK(rk::spring_update(type1, flat, 0.05, 1.0, m, 0.01, 1.0, h).ok());
}

TEMPLATE_TEST_CASE_SIG("springs: float follows double", "[springs]", ((int D), D), 2, 3) {
  using namespace springs_test;
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project}) {
    const auto law = random_law(t, RollingSpringMeasure::type3);
    rk::SpringLaw<float> lawf;
    lawf.kn = float(law.kn), lawf.gamma_n = float(law.gamma_n), lawf.kt = float(law.kt);
    lawf.gamma_t = float(law.gamma_t), lawf.mu = float(law.mu), lawf.kr = float(law.kr);
    lawf.gamma_r = float(law.gamma_r), lawf.mu_r = float(law.mu_r), lawf.ktw = float(law.ktw);
    lawf.gamma_tw = float(law.gamma_tw), lawf.mu_tw = float(law.mu_tw), lawf.transport = t;
    rk::SpringHistory<double, D> hd;
    rk::SpringHistory<float, D> hf;
    random_walk<D>(17, 30, [&](const rk::SphereContact<double, D>& c, const rk::PairMotion<double, D>& m, double rp,
                               double rq) {
      const auto cf = rk::SphereContact<float, D>::unchecked(c.x_p().template cast<float>().eval(),
                                                             c.x_q().template cast<float>().eval(), float(rp), float(rq));
      const rk::PairMotion<float, D> mf{m.du_p.template cast<float>(), m.du_q.template cast<float>(),
                                        m.dth_p.template cast<float>(), m.dth_q.template cast<float>()};
      const auto a = rk::spring_update(law, c, m, 0.01, 0.7, hd).value();
      const auto b = rk::spring_update(lawf, cf, mf, 0.01f, 0.7f, hf).value();
      const double scale = std::max(1.0, max_abs<D>(a));
      CHECK((a.force - b.force.template cast<double>()).cwiseAbs().maxCoeff() <= 2e-3 * scale);
      CHECK((a.torque_q - b.torque_q.template cast<double>()).cwiseAbs().maxCoeff() <= 2e-3 * scale);
    });
  }
}

// The contact law of springs.hpp (theory §13) against closed forms of a sphere on a plane, integrated
// by a tiny test-side integrator: the slip-to-roll 5/7 law, rolling resistance, twisting arrest,
// the rolling spring-slider loop. Its properties (relabelling, 2D = 3D, paths, bad input, float):
// test_springs_properties.cpp; its objectivity over whole trajectories: test_trajectory_springs.cpp.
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
#include <initializer_list>
#include <vector>

#include "support/catch.hpp"
#include "support/configs.hpp"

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
  return rk::Contact<double, 3>::unchecked(V3::Zero(), x, xc, n, rk::plane_curvature<double, 3>(),
                                           rk::sphere_curvature(R, n));  // valid by construction
}

/// The variants a test loops over; the sanitized build (asan preset) runs the first only (the same
/// code paths, a quarter of the steps).
template <class T>
std::vector<T> variants(std::initializer_list<T> all) {
  std::vector<T> v(all);
  if (ROLLKIN_TEST_SANITIZED) v.resize(1);
  return v;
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
  // (the plane does not turn: the transports differ only in their increments)
  for (const auto t : variants({HistoryTransport::exact, HistoryTransport::project})) {
    const auto law = [&] { auto l = plane_law(); l.transport = t; return l; }();
    Sphere s;
    s.v(0) = 1;
    rk::SpringHistory<double, 3> h;
    const double dt = 4e-4;  // 0.075 of the tangential contact mode's period / 2π
    double t_stick = -1, fn_err = 0;
    for (int k = 1; k <= 6250; ++k) {  // to t = 2.5, 1.75 t*
      const auto r = advance(law, s, h, dt);
      fn_err = std::max(fn_err, std::abs(r.fn - mass * g));
      if (k > 10 && t_stick < 0 && !r.sliding) t_stick = k * dt;
    }
    CHECK(fn_err <= 1e-12);
    const double t_star = 1.0 / (law.mu * g * (1 + mass * arm * arm / inertia));
    // t* is the rigid-plastic prediction: the spring-dashpot leaves the limit when the dashpot's
    // share of the force is no longer needed, within its relaxation time γ_t m/kt of t*
    CAPTURE(t_stick, t_star);
    CHECK(std::abs(t_stick - t_star) <= law.gamma_t * mass / law.kt + 5 * dt);
    CHECK(t_star == Catch::Approx(2.0 / (7 * law.mu * g)).epsilon(2e-4));
    const double v_roll = mass * arm * arm / (inertia + mass * arm * arm);
    // rolling: at rest relative to the plane. To (ω dt)²/6 = 1.4e-8: the exact finite increments
    // see a step (translation v dt, rotation ω dt) as rolling without slip when v dt = a sin(ω dt)
    // (the rate increments of `project` when v = a ω)
    CHECK(s.v(0) == Catch::Approx(v_roll).epsilon(1e-7));
    CHECK(s.v(0) == Catch::Approx(5.0 / 7.0).epsilon(1e-4));
    CHECK(s.w(1) * arm == Catch::Approx(s.v(0)).epsilon(1e-7));
    CHECK(std::abs(s.v(1)) <= 1e-12);
  }
}

TEST_CASE("springs: with rolling resistance a rolling sphere decelerates at 5 μ_r g/7 and stops in the predicted distance",
          "[springs]") {
  using namespace springs_test;
  // The rolling couple is limited to M = μ_r F_n R (R_eff = R on a plane); rolling without slip
  // (m v' = F, I ω' = −a F − M, v = a ω) decelerates at M a/(I + m a²) = 5 μ_r g/7 (a = R).
  auto law = plane_law();
  law.mu = 0.7;  // > 5 μ_r/7: the contact does not slip
  law.kr = 1e3;
  law.gamma_r = 20;
  law.mu_r = 0.6;
  for (const auto measure : variants({RollingSpringMeasure::type3, RollingSpringMeasure::type1})) {
    law.rolling = measure;
    Sphere s;
    s.v(0) = 1;
    s.w(1) = 1 / arm;
    rk::SpringHistory<double, 3> h;
    const double dt = 5e-4, decel = law.mu_r * mass * g * R * arm / (inertia + mass * arm * arm);
    const double t_stop = 1 / decel, dist = 1 / (2 * decel);
    CHECK(decel == Catch::Approx(5 * law.mu_r * g / 7).epsilon(2e-4));
    double x_stop = -1, t_seen = -1;
    int limited = 0, sliding = 0;
    const int n = static_cast<int>(1.1 * t_stop / dt);
    for (int k = 1; k <= n; ++k) {
      const auto r = advance(law, s, h, dt);
      limited += r.rolling_limited;
      sliding += r.sliding;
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
    CHECK(sliding == 0);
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
  for (const auto which : variants({rk::TwistArm::contact_radius, rk::TwistArm::effective_radius})) {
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
    double t_seen = -1, moment_err = 0, slide = 0;
    int unlimited = 0;
    for (int k = 1; k <= static_cast<int>(1.5 * t_stop / dt); ++k) {
      const auto r = advance(law, s, h, dt);
      if (k > 1 && k < static_cast<int>(0.9 * t_stop / dt)) {
        unlimited += !r.twisting_limited;
        moment_err = std::max(moment_err, std::abs(r.torque_q(2) + law.mu_tw * mass * g * a));
      }
      slide = std::max(slide, r.force.head<2>().norm());  // a pure spin slides nothing
      if (t_seen < 0 && s.w(2) <= 0) t_seen = k * dt;
    }
    CHECK(unlimited == 0);
    CHECK(moment_err <= 1e-12 * law.mu_tw * mass * g * a);
    CHECK(slide <= 1e-12);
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
  for (const auto measure : variants({RollingSpringMeasure::type3, RollingSpringMeasure::type1}))
    for (const auto t : variants({HistoryTransport::exact, HistoryTransport::project})) {
      rk::SpringLaw<double> law;
      law.kn = kn;
      law.kr = 2e3;
      law.mu_r = 0.1;
      law.rolling = measure;
      law.transport = t;
      const double fmax = law.mu_r * mass * g, S = 3 * fmax / law.kr, ds = S / 300;
      Sphere sp;
      rk::SpringHistory<double, 3> h;
      double s = 0;
      int phase = 0, elastic = 0, plastic = 0;
      double err = 0, off_axis = 0;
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
        err = std::max(err, std::abs(F - expected(s)));
        (r.rolling_limited ? plastic : elastic) += 1;
        off_axis = std::max(off_axis, std::abs(r.torque_q(0)) + std::abs(r.torque_q(2)));
        if (phase == 0 && s >= S - ds / 2) phase = 1;
        else if (phase == 1 && s <= -S + ds / 2) phase = 2;
      }
      CHECK(err <= 1e-9 * fmax);
      CHECK(off_axis <= 1e-12);
      CHECK(phase == 2);
      CHECK(elastic > 100);
      CHECK(plastic > 100);
    }
}

TEST_CASE("springs: project's sliding rate takes the radii on the spheres path, the lever arms on the general one",
          "[springs]") {
  namespace rk = rollkin;
  using Vec3 = Eigen::Vector3d;
  // p (ρp = 1) at the origin, q (ρq = 0.5) on +z with overlap δ = 0.1; q spins by dθ about y
  // and translates so that its material at the contact point (lever arm a_q = ρq − δ/2) does not
  // move: du_q = a_q dθ × n. With the radii (LAMMPS's vtr) the sliding is −(δ/2) dθ × n.
  const double rho_p = 1, rho_q = 0.5, delta = 0.1, aq = rho_q - delta / 2, kt = 100, dt = 1e-3;
  const Vec3 n = Vec3::UnitZ(), dth(0, 1e-4, 0);
  const auto sc = rk::SphereContact<double, 3>::unchecked(Vec3::Zero(), Vec3(0, 0, rho_p + rho_q - delta), rho_p, rho_q);
  const rk::PairMotion<double, 3> m{Vec3::Zero(), aq * dth.cross(n), Vec3::Zero(), dth};
  rk::SpringLaw<double> law;
  law.kn = 1e4;
  law.kt = kt;
  law.mu = 1e9;
  law.transport = rk::HistoryTransport::project;
  rk::SpringHistory<double, 3> h;
  const auto r = rk::spring_update(law, sc, m, dt, 1.0, h).value();
  const Vec3 expected = kt * (delta / 2) * dth.cross(n);  // −kt × the spring −(δ/2) dθ × n
  const Vec3 ft = r.force - r.fn * n;
  CHECK((ft - expected).norm() <= 1e-12 * expected.norm());
  CHECK((h.tangential + (delta / 2) * dth.cross(n)).norm() <= 1e-15);
  // the general path (the same spheres as a Contact) takes the lever arms: no sliding
  const auto c = sc.contact();
  rk::SpringHistory<double, 3> hc;
  const auto rc = rk::spring_update(law, c, sc.overlap(), sc.effective_radius(), m, dt, 1.0, hc).value();
  CHECK((rc.force - rc.fn * n).norm() <= 1e-12 * expected.norm());
  // the default transport (exact finite forms, lever arms): second order in dθ, 1e-4 of it here
  law.transport = rk::HistoryTransport::exact;
  rk::SpringHistory<double, 3> he;
  const auto re = rk::spring_update(law, sc, m, dt, 1.0, he).value();
  CHECK((re.force - re.fn * n).norm() <= 1e-3 * expected.norm());
}

TEST_CASE("springs: TwistCap::rate_sign caps the twist at −sign(twist rate), as LAMMPS pair granular", "[springs]") {
  namespace rk = rollkin;
  using Vec3 = Eigen::Vector3d;
  // a twist spring loaded past its limit (+0.5 rad) and a step that untwists (−1e-3 rad): the
  // moment −ktw θ − γ θ̇ is negative; its default cap keeps that sign, rate_sign takes +M_max
  const double ktw = 2, gtw = 0.5, dt = 1e-3, dtw = -1e-3;
  const auto sc = rk::SphereContact<double, 3>::unchecked(Vec3::Zero(), Vec3(0, 0, 1.9), 1.0, 1.0);
  const Vec3 n = Vec3::UnitZ();
  rk::SpringLaw<double> law;
  law.kn = 100;
  law.ktw = ktw;
  law.gamma_tw = gtw;
  law.mu_tw = 0.1;
  const double fn = law.kn * 0.1, a = std::sqrt(0.5 * 0.1), mmax = law.mu_tw * fn * a, damp = gtw * dtw / dt;
  const rk::PairMotion<double, 3> m{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), dtw * n};
  for (const auto cap : {rk::TwistCap::moment, rk::TwistCap::rate_sign}) {
    law.twist_cap = cap;
    rk::SpringHistory<double, 3> h;
    h.twist = 0.5;
    h.n = n;
    const auto r = rk::spring_update(law, sc, m, dt, 1.0, h).value();
    CHECK(r.twisting_limited);
    const double mt = r.torque_q.dot(n);  // the couple: the force is normal (no arm)
    const double expected = cap == rk::TwistCap::moment ? -mmax : mmax;
    CHECK(mt == Catch::Approx(expected).epsilon(1e-12));
    CHECK(h.twist == Catch::Approx(-(expected + damp) / ktw).epsilon(1e-12));  // −ktw θ − damp = M
  }
}

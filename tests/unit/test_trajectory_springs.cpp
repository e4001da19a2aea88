// The contact law of springs.hpp (theory §13) through the trajectory checker, as the audit runs the
// peer codes (docs/objectivity-audit.md; default options: 100 steps over T = 1 at the coarsest dt,
// three halvings, an observer turning 3x the contact's rate, spin about n included): exactly
// objective with the exact transport at every dt, second order with the classical one, and the
// LAMMPS `pair granular` row with the project-and-rescale one.
#include <rollkin/springs.hpp>
#include <rollkin/testing/trajectory.hpp>

#include "audit/peer_models.hpp"
#include "support/catch.hpp"

namespace {
namespace springs_traj {
namespace rk = rollkin;
namespace rt = rollkin::testing;
using V = rt::ObjectivityVerdict;
using rk::HistoryTransport;

/// R_eff = (D − 1)/tr(−(K^p + K^q)): ρpρq/(ρp + ρq) for spheres, ρ on a plane.
template <int D>
double r_eff(const rk::Contact<double, D>& c) {
  return -(D - 1) / (c.K_p() + c.K_q()).trace();
}

/// The law as a trajectory-checker model: the general path (any shape), or the spheres path
/// (`sphere_path`, spheres only: the SphereContact at the sample's contact point). The overlap is
/// a constant (an objective scalar; the trajectories do not give it).
template <int D>
struct LawModel {
  using Scalar = double;
  static constexpr int Dim = D;
  rk::SpringLaw<double> law;
  bool sphere_path = false;
  double overlap = 0.02;
  struct State {
    rk::SpringHistory<double, D> h;
  };
  State start(const rk::Contact<double, D>& c) const {
    State s;
    s.h.n = c.n();  // in contact from t = 0
    return s;
  }
  rt::ContactResponse<double, D> step(State& s, const rk::Contact<double, D>& c,
                                      const rk::PairMotion<double, D>& m, double dt) const {
    const double re = r_eff<D>(c);
    rk::SpringResponse<double, D> r;
    if (sphere_path) {
      const double rho_p = -(D - 1) / c.K_p().trace(), rho_q = -(D - 1) / c.K_q().trace();
      const auto sc = rk::SphereContact<double, D>::unchecked_at(c.x_p(), c.x_q(), rho_p, rho_q, c.x_c());
      r = rk::spring_update(law, sc, m, dt, 1.0, s.h).value();
    } else {
      r = rk::spring_update(law, c, overlap, re, m, dt, 1.0, s.h).value();
    }
    rt::ContactResponse<double, D> out;
    out.force = r.force;
    out.torque_p = r.torque_p;
    out.torque_q = r.torque_q;
    return out;
  }
};

/// Every mode on, with dashpots; `capped`: friction limits that the trajectories reach.
rk::SpringLaw<double> full_law(HistoryTransport t, bool capped) {
  rk::SpringLaw<double> l;
  l.kn = 100;
  l.gamma_n = 0.5;
  l.kt = 1;
  l.gamma_t = 0.05;
  l.mu = capped ? 0.15 : 1e9;
  l.kr = 1;
  l.gamma_r = 0.05;
  l.mu_r = capped ? 0.2 : 1e9;
  l.ktw = 1;
  l.gamma_tw = 0.05;
  l.mu_tw = capped ? 2.0 : 1e9;
  l.transport = t;
  return l;
}
template <int D>
LawModel<D> model(HistoryTransport t, bool capped, rk::RollingSpringMeasure rolling = rk::RollingSpringMeasure::type3) {
  LawModel<D> m;
  m.law = full_law(t, capped);
  m.law.rolling = rolling;
  return m;
}
}  // namespace springs_traj
}  // namespace

TEST_CASE("springs: the exact transport is exactly objective at every dt (3D, 2D, both rolling measures, caps on and off)",
          "[springs][trajectory]") {
  using namespace springs_traj;
  for (const bool capped : {false, true})
    for (const auto rolling : {rk::RollingSpringMeasure::type3, rk::RollingSpringMeasure::type1}) {
      const auto r3 = rt::trajectory_check(model<3>(HistoryTransport::exact, capped, rolling));
      INFO(r3.message());
      CHECK(r3.verdict == V::exact);
      CHECK(r3.worst_defect <= 1e-12);
      const auto r2 = rt::trajectory_check(model<2>(HistoryTransport::exact, capped, rolling));
      INFO(r2.message());
      CHECK(r2.verdict == V::exact);
      CHECK(r2.worst_defect <= 1e-12);
    }
  // the spheres path, on the spheres trajectories
  rt::TrajectoryOptions o;
  o.shapes = {rt::TrajectoryShape::spheres};
  auto m = model<3>(HistoryTransport::exact, true);
  m.sphere_path = true;
  const auto rs = rt::trajectory_check(m, o);
  INFO(rs.message());
  CHECK(rs.verdict == V::exact);
  CHECK(rs.worst_defect <= 1e-12);
}

TEST_CASE("springs: the caps are reached on the capped trajectories (so the exactness above covers them)",
          "[springs][trajectory]") {
  using namespace springs_traj;
  // the mixed spheres trajectory, run directly: some steps slide, roll-limit and twist-limit
  const rt::ContactTrajectory<3> traj(rt::TrajectoryShape::spheres, rt::TrajectoryMotion::mixed, 20261212);
  const auto law = full_law(HistoryTransport::exact, true);
  rk::SpringHistory<double, 3> h;
  auto a = traj(0.0);
  h.n = a.n;
  int sliding = 0, rolling = 0, sticking = 0;
  for (int k = 1; k <= 100; ++k) {
    const auto b = traj(k * 0.01);
    const auto c = rt::sample_contact<double, 3>(b);
    const auto r = rk::spring_update(law, c, 0.02, r_eff<3>(c), rt::sample_motion<double, 3>(a, b), 0.01, 1.0, h);
    REQUIRE(r.ok());
    sliding += r.value().sliding;
    rolling += r.value().rolling_limited;
    sticking += !r.value().sliding;
    a = b;
  }
  CHECK(sliding > 10);
  CHECK(rolling > 10);
  CHECK(sticking > 0);
}

TEST_CASE("springs: the classical transport is objective at second order", "[springs][trajectory]") {
  using namespace springs_traj;
  for (const bool capped : {false, true}) {
    const auto r = rt::trajectory_check(model<3>(HistoryTransport::classical, capped));
    INFO(r.message());
    CHECK(r.verdict == V::in_the_limit);
    CHECK(r.ok);
    CHECK(r.order == Catch::Approx(2.0).margin(0.25));
  }
  // in 2D every frame rotation n_old -> n is the same one: exact
  const auto r2 = rt::trajectory_check(model<2>(HistoryTransport::classical, false));
  INFO(r2.message());
  CHECK(r2.verdict == V::exact);
}

TEST_CASE("springs: the project transport reproduces the audit's LAMMPS pair granular row", "[springs][trajectory]") {
  using namespace springs_traj;
  // The audit's model (tests/audit/peer_models.hpp): unit springs, no damping, no caps, Type 1
  // rolling; the law with the same choices (a tiny constant normal force, limits out of reach).
  auto m = model<3>(HistoryTransport::project, false, rk::RollingSpringMeasure::type1);
  m.law.kn = 1e-3;
  m.law.gamma_n = m.law.gamma_t = m.law.gamma_r = m.law.gamma_tw = 0;
  const auto law = rt::trajectory_check(m);
  const auto lammps = rt::trajectory_check(audit::LammpsGranular<audit::Inc::rate>{});
  INFO(law.message());
  INFO(lammps.message());
  CHECK(law.verdict == V::not_objective);
  CHECK(law.worst_defect >= 0.2);
  const auto& w = law.worst();
  CHECK(w.defect.back() >= 0.9 * w.defect.front());  // does not fall with dt
  CHECK(w.trajectory == lammps.worst().trajectory);
  REQUIRE(law.results.size() == lammps.results.size());
  for (std::size_t i = 0; i < law.results.size(); ++i)
    for (std::size_t k = 0; k < law.results[i].defect.size(); ++k) {
      CAPTURE(law.results[i].trajectory, k);
      CHECK(law.results[i].defect[k] == Catch::Approx(lammps.results[i].defect[k]).epsilon(1e-3).margin(1e-9));
    }
  // with every mode, dashpots and caps on, it still does not converge (the caps bound the springs
  // at μ F_n, so the defect relative to the larger normal force is smaller: 0.08 measured)
  const auto full = rt::trajectory_check(model<3>(HistoryTransport::project, true));
  INFO(full.message());
  CHECK(full.verdict == V::not_objective);
  CHECK(full.worst_defect >= 0.05);
  CHECK(full.worst().defect.back() >= 0.9 * full.worst().defect.front());
}

#pragma once
// rollkin's own contact law (include/rollkin/springs.hpp) as a model of the trajectory checker,
// for the audit of docs/objectivity-audit.md: `spring_update` on the audit's trajectories, with
// its three history transports. Same conventions as the peer models (peer_models.hpp): unit
// stiffnesses for the tangential, rolling and twisting springs, no damping, limits out of reach
// (μ, μ_r, μ_tw = 1e12), and the normal force taken out of the response (objective in every
// code). The law computes its own increments from the end-of-step contact and the step's motion,
// so the audit's two feeds are the same model here.
#include <rollkin/springs.hpp>

#include "audit/peer_models.hpp"

namespace audit {

struct RollkinLawUpdate : Base {
  using History = rk::SpringHistory<double, 3>;
  struct State { History h; };
  rk::HistoryTransport transport = rk::HistoryTransport::exact;
  rk::RollingSpringMeasure rolling = rk::RollingSpringMeasure::type3;
  rk::SpringLaw<double> law() const {
    rk::SpringLaw<double> l;
    l.kn = 1;
    l.kt = l.kr = l.ktw = 1;
    l.mu = l.mu_r = l.mu_tw = 1e12;
    l.transport = transport;
    l.rolling = rolling;
    return l;
  }
  State start(const C3& c) const {
    State s;
    s.h.n = c.n();  // the contact exists at the start of the first step: its normal is known
    return s;
  }
  Response step(State& s, const C3& c, const PM3& m, double dt) const {
    // The overlap sets only F_n (taken out below) and the limits (out of reach): any δ > 0.
    const double overlap = 0.01;
    const auto r = rk::spring_update(law(), c, overlap, r_eff(c), m, dt, 1.0, s.h).value();
    const V3 fn = r.fn * c.n();
    Response out;
    out.force = r.force - fn;
    out.torque_q = r.torque_q - c.r_q().cross(fn);
    out.torque_p = r.torque_p - c.r_p().cross(V3(-fn));
    return out;
  }
};

/// The law with its transport and rolling measure as template parameters (the code is compiled
/// once, in RollkinLawUpdate).
template <rk::HistoryTransport T, rk::RollingSpringMeasure M = rk::RollingSpringMeasure::type3>
struct RollkinLaw : RollkinLawUpdate {
  RollkinLaw() {
    transport = T;
    rolling = M;
  }
};

}  // namespace audit

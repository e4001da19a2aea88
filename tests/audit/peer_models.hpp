#pragma once
// The history updates of peer DEM codes, reimplemented in our own words from their published
// equations and source documentation (docs/objectivity-audit.md cites each one), as models of
// rollkin's trajectory checker (rollkin/testing/trajectory.hpp). Only the *update* of the stored
// history and the force or torque it produces are modelled: no normal force (objective in every
// code), no damping, no Coulomb or rolling-friction cap (a cap scales the stored vector and does
// not change its objectivity), unit stiffnesses. Conventions: rollkin's (theory §1): n out of p,
// the force is the force on q, torques about the reference points. LAMMPS and LIGGGHTS label
// the pair (i, j) with a normal from j to i: p = j, q = i (docs/api.md, "Mapping to DEM codes").
//
// Every model takes its rates in one of three ways (the template parameter `Inc`, which sets the
// run-time member `inc` of the model's code, so that the code is compiled once):
// - Inc::coded: as each code does, from the step's increments at the end-of-step contact: the
//   relative rotation `dθ^q − dθ^p` (eq. (2); `relrot dt`) and the sliding `P du^def`
//   (tangential_deformation; eq. (1) with the current lever arms; LIGGGHTS's `vtr dt` with
//   `cri = radi − δ/2`, YADE's `shearInc`), except LAMMPS's, whose `vtr` takes the radii for
//   lever arms (`lammps_sliding`). The audit's "as coded" feed;
// - Inc::rate: the same rates with the lever arms for every code, LAMMPS's included (the LAMMPS
//   updates as rollkin's law feeds its `HistoryTransport::project` option);
// - Inc::exact: with rollkin's exactly objective finite-step forms (`finite_deformation` with the
//   start-of-step contact, `relative_rotation_increment`), so that the checker sees the update
//   of the history alone (the audit's "update alone" feed).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing/trajectory.hpp>
#include <rollkin/transport.hpp>

#include <cmath>

namespace audit {

namespace rk = rollkin;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
using C3 = rk::Contact<double, 3>;
using PM3 = rk::PairMotion<double, 3>;
using Response = rk::check::ContactResponse<double, 3>;

enum class Inc { coded, rate, exact };

/// The two increments a history law integrates, in the axes of the end of the step.
struct Increments {
  V3 slide;  ///< tangential relative displacement of q's contact material w.r.t. p's
  V3 rot;    ///< relative rotation dθ^q − dθ^p (or its exact finite form)
};
inline Increments increments(Inc inc, const C3& old, const C3& c, const PM3& m) {
  if (inc != Inc::exact) return {rk::tangential_deformation(c, m), rk::relative_rotation(c, m)};
  return {c.projector() * rk::finite_deformation(old, m),
          rk::relative_rotation_increment<double, 3>(m.dth_p, m.dth_q)};
}

/// Effective rolling radius of the rolling-velocity models: 2/tr(−(K^p + K^q)): ρpρq/(ρp + ρq)
/// for spheres, ρ for a sphere on a plane (LAMMPS: Reff, a wall's Reff = radius).
inline double r_eff(const C3& c) { return -2.0 / (c.K_p() + c.K_q()).trace(); }

/// The force on q applied at the contact point, with its torques; plus a couple on q (−on p).
/// `reach` moves the points of application along n by +reach on p's side and −reach on q's
/// (LAMMPS `gran/hooke/history`'s torques `radi n × fs`: reach = δ/2, see `lammps_overlap`).
inline Response apply(const C3& c, const V3& f, const V3& couple_q, double reach = 0) {
  Response r;
  r.force = f;
  r.torque_q = (c.r_q() - reach * c.n()).cross(f) + couple_q;
  r.torque_p = (c.r_p() + reach * c.n()).cross(V3(-f)) - couple_q;
  return r;
}

/// The radius of a sphere from its curvature `K = −P/ρ` (0 if K is not that of a sphere: a
/// plane, an ellipsoid).
inline double sphere_radius(const M3& K, const V3& n) {
  const double rho = -2.0 / K.trace();
  if (!(rho > 0) || !std::isfinite(rho)) return 0.0;
  const M3 P = M3::Identity() - n * n.transpose();
  return (K + P / rho).norm() <= 1e-9 / rho ? rho : 0.0;
}

/// The overlap δ = radp + radq − ℓ of LAMMPS's spheres, from q's radius and lever arm (q is a
/// sphere in the spheres and sphere-on-plane trajectories; the contact point is mid-overlap,
/// |r^q| = radq − δ/2). 0 when q is not a sphere: LAMMPS's granular styles have no ellipsoids,
/// and the LAMMPS models then fall back to the lever arms.
inline double lammps_overlap(const C3& c) {
  const double rq = sphere_radius(c.K_q(), c.n());
  return rq > 0 ? 2.0 * (rq - c.r_q().norm()) : 0.0;
}

/// LAMMPS's sliding rate, `vtr = vt − (radi ωi + radj ωj) × n` times dt (pair_gran_hooke_history.cpp,
/// pair_granular.cpp, granular_model.cpp): eq. (1) with each body's radius along n for its lever
/// arm, i.e. the material points on the undeformed surfaces, δ/2 beyond the contact point on each
/// side: `P du^def − (δ/2)(dθ^p + dθ^q) × n`. A superposed rotation Ω dt adds `−δ (Ω dt) × n`: not
/// objective by O(δ) even as a rate (the lever-arm rate is objective to first order).
inline V3 lammps_sliding(const C3& c, const PM3& m) {
  return rk::tangential_deformation(c, m) - (0.5 * lammps_overlap(c)) * (m.dth_p + m.dth_q).cross(c.n());
}
/// The increments of the LAMMPS models: `lammps_sliding` as coded, the lever-arm rate, or rollkin's
/// exact ones.
inline Increments lammps_increments(Inc inc, const C3& old, const C3& c, const PM3& m) {
  Increments d = increments(inc, old, c, m);
  if (inc == Inc::coded) d.slide = lammps_sliding(c, m);
  return d;
}

struct Base {
  using Scalar = double;
  static constexpr int Dim = 3;
  Inc inc = Inc::coded;  ///< the feed: as coded, the lever-arm rates, or rollkin's exact increments
};


/// Control: a tangential spring that adds objective increments and is never rotated nor
/// projected.
struct NeverRotatedUpdate : Base {
  struct State { C3 old; V3 xi = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    s.xi += increments(inc, s.old, c, m).slide;
    s.old = c;
    return apply(c, -s.xi, V3::Zero());
  }
};

/// LAMMPS `pair gran/hooke/history` (src/GRANULAR/pair_gran_hooke_history.cpp): the shear
/// history is incremented by `vtr dt` (`lammps_sliding`), then its component along the current
/// branch direction is removed (projection onto the new tangent plane, no rescaling); force
/// `−kt shear`, torques `−radi n × fs` and `−radj n × fs` (the radii, not the lever arms).
struct LammpsHookeHistoryUpdate : Base {
  struct State { C3 old; V3 xi = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    s.xi += lammps_increments(inc, s.old, c, m).slide;
    s.xi -= s.xi.dot(c.n()) * c.n();
    s.old = c;
    return apply(c, -s.xi, V3::Zero(), 0.5 * lammps_overlap(c));
  }
};

/// Project onto the plane ⟂ n and rescale to the old length (LAMMPS `pair granular`).
inline void project_rescale(V3& h, const V3& n) {
  const double mag = h.norm();
  h -= h.dot(n) * n;
  const double pm = h.norm();
  h *= pm > 0 ? mag / pm : 0.0;
}

/// LAMMPS `pair granular` with `tangential linear_history`, `rolling sds`, `twisting marshall`
/// (src/GRANULAR/pair_granular.cpp of 2022, the file of Debian's 29 Sep 2021 Update 2 snapshot
/// era; granular_model.cpp and the gran_sub_mod_* files since 2023; doc page pair_granular):
/// tangential and rolling histories are projected onto the current tangent plane and rescaled to
/// keep their length, then incremented by `vtr dt` (`lammps_sliding`) and `vrl dt`,
/// `vrl = Reff (relrot × n)`; the twisting history is a scalar incremented by `(relrot·n) dt`.
/// Forces: `fs = −kt h_t` (torques with the lever arms `radi − δ/2`, as the file has them),
/// `fr = −kr h_r` with the torque `Reff n × fr` on i (q), and the twisting torque `−ktw h_tw n`
/// on i.
struct LammpsGranularUpdate : Base {
  struct State { C3 old; V3 ht = V3::Zero(), hr = V3::Zero(); double htw = 0; };
  State start(const C3& c) const { return {c, V3::Zero(), V3::Zero(), 0.0}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const Increments d = lammps_increments(inc, s.old, c, m);
    const V3& n = c.n();
    project_rescale(s.ht, n);
    project_rescale(s.hr, n);
    s.ht += d.slide;
    s.hr += r_eff(c) * d.rot.cross(n);
    s.htw += d.rot.dot(n);
    s.old = c;
    const V3 fr = -s.hr;
    return apply(c, -s.ht, r_eff(c) * n.cross(fr) - s.htw * n);
  }
};

/// LAMMPS `pair granular`'s twisting history on its own (`twisting marshall`): the scalar
/// `∫ (relrot·n) dt`, torque `−ktw h_tw n` on i (q).
struct LammpsTwistUpdate : Base {
  struct State { C3 old; double htw = 0; };
  State start(const C3& c) const { return {c, 0.0}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    s.htw += increments(inc, s.old, c, m).rot.dot(c.n());
    s.old = c;
    return apply(c, V3::Zero(), -s.htw * c.n());
  }
};

/// LIGGGHTS `rolling_friction epsd2` (src/rolling_model_epsd2.h; doc page gran_model): the
/// stored rolling torque is incremented by `kr dt` times the relative spin with its normal
/// (torsion) part removed, `kr = kt Reff²`, capped, and never rotated; torque `−M` on i (q).
struct LiggghtsEpsd2Update : Base {
  struct State { C3 old; V3 M = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const V3 w = increments(inc, s.old, c, m).rot;
    s.M += c.projector() * w;
    s.old = c;
    return apply(c, V3::Zero(), -s.M);
  }
};

/// YADE `ScGeom::rotate` (pkg/dem/ScGeom.cpp): the stored shear force (and, in
/// `Law2_ScGeom6D_CohFrictPhys_CohesionMoment` with `useIncrementalForm`, the bending and
/// twisting moments) is turned by the small-angle update `x −= x × (n_old × n)`, then
/// `x −= x × (½ dt (ω1 + ω2)·n_old n_old)`, and incremented: shear force by `−ks shearInc`,
/// bending by `−kr (relative spin, tangential part) dt`, twist by `−ktw (relative spin·n) n dt`.
/// Moments restoring on q (the sign does not affect objectivity).
struct YadeIncrementalUpdate : Base {
  struct State { C3 old; V3 fs = V3::Zero(), mb = V3::Zero(), mt = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero(), V3::Zero(), V3::Zero()}; }
  static void rotate(V3& x, const V3& a1, const V3& a2) {
    x -= x.cross(a1);
    x -= x.cross(a2);
  }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const Increments d = increments(inc, s.old, c, m);
    const V3& n0 = s.old.n();
    const V3 a1 = n0.cross(c.n());
    const V3 a2 = (0.5 * (m.dth_p + m.dth_q).dot(n0)) * n0;
    for (V3* x : {&s.fs, &s.mb, &s.mt}) rotate(*x, a1, a2);
    const V3& n = c.n();
    s.fs -= d.slide;
    s.mb -= c.projector() * d.rot;
    s.mt -= d.rot.dot(n) * n;
    s.old = c;
    return apply(c, s.fs, s.mb + s.mt);
  }
};

/// YADE `ScGeom6D::precomputeRotations` (pkg/dem/ScGeom.cpp) with the total form of
/// `Law2_ScGeom6D_CohFrictPhys_CohesionMoment`: the relative orientation accumulated since first
/// contact, `δ = (q1 q1₀*) (q2₀ q2*)`, its rotation vector split into `twist = φ·n` and
/// `bending = φ − twist n`; moments `ktw twist n + kr bending`. The orientations since first
/// contact are rebuilt from the step rotations (the model sees increments only).
struct YadeTotal : Base {
  struct State { M3 A1 = M3::Identity(), A2 = M3::Identity(); };
  State start(const C3&) const { return {}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    s.A1 = rk::rotation_matrix<double, 3>(m.dth_p) * s.A1;
    s.A2 = rk::rotation_matrix<double, 3>(m.dth_q) * s.A2;
    const V3 phi = rk::rotation_increment(M3::Identity().eval(), (s.A1 * s.A2.transpose()).eval());
    const double tw = phi.dot(c.n());
    const V3 bend = phi - tw * c.n();
    return apply(c, V3::Zero(), tw * c.n() + bend);  // on q; YADE's δ is about −Σ dθ^rel
  }
};

/// Luding's rolling spring as MercuryDPM codes it (Kernel/Interactions/FrictionForceInteractions/
/// FrictionInteraction.cc, `FrictionInteraction::computeFrictionForce`; Luding, Granular Matter
/// 10:235, 2008): the spring is incremented by the objective rolling velocity
/// `2 Reff (ω_P − ω_I) × n` (MercuryDPM's n points from I to P: p = I, q = P) and, between two
/// particles, by `−(spring·(v_P − v_I)/d) n`, d the distance of the centres, which makes it follow
/// the tilt of n to first order; never projected, no correction for spin about n. With a wall
/// (here: the plane, K^p = 0) the second term is left out, as MercuryDPM's wall branch does.
/// Torque `2 Reff n × F_roll` on P, `F_roll = −spring`.
struct MercuryRollingUpdate : Base {
  struct State { C3 old; V3 hr = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const V3& n = c.n();
    V3 d = 2 * r_eff(c) * increments(inc, s.old, c, m).rot.cross(n);
    if (c.K_p().norm() > 0) d -= (s.hr.dot(m.du_q - m.du_p) / c.l().norm()) * n;
    s.hr += d;
    s.old = c;
    return apply(c, V3::Zero(), 2 * r_eff(c) * n.cross(V3(-s.hr)));
  }
};

/// The example driver's earlier contact law (examples/dem/contact_law.hpp at b3aecdb, before it
/// took rollkin's springs.hpp): the tangential spring turned
/// by the Cayley rotation of `a = ½(n_old × n + ½ dt (ωi + ωj)·n n)`, its normal remainder
/// dropped, then incremented.
struct DriverCayleyUpdate : Base {
  struct State { C3 old; V3 xi = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const V3& n = c.n();
    const V3 a = 0.5 * (s.old.n().cross(n) + (0.5 * (m.dth_p + m.dth_q).dot(n)) * n);
    const V3 ax = a.cross(s.xi);
    const V3 x = s.xi + (2.0 / (1.0 + a.squaredNorm())) * (ax + a.cross(ax));
    s.xi = x - x.dot(n) * n + increments(inc, s.old, c, m).slide;
    s.old = c;
    return apply(c, -s.xi, V3::Zero());
  }
};

/// rollkin's transport: tangential, rolling (Type 1 bending, a tangent rotation vector) and
/// twisting springs, carried by `frame_rotation` — the step-rotation frame (exactly objective,
/// `Frame::step`) or the least rotation plus the mean spin (`Frame::spin`).
enum class Frame { step, spin };
struct RollkinUpdate : Base {
  Frame frame = Frame::step;
  struct State { C3 old; V3 xi = V3::Zero(), hr = V3::Zero(); double tw = 0; };
  State start(const C3& c) const { return {c, V3::Zero(), V3::Zero(), 0.0}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const auto f = frame == Frame::step ? rk::frame_rotation(s.old.n(), c.n(), m.dth_p, m.dth_q)
                                    : rk::frame_rotation(s.old.n(), c.n(), rk::frame_spin(s.old.n(), c.n(), m));
    const rk::FrameRotation<double, 3>& fr = f.value();
    const Increments d = increments(inc, s.old, c, m);
    s.xi = rk::transport_tangential(fr, s.xi).value_or_fallback() + d.slide;
    s.hr = rk::transport_rolling(fr, s.hr).value_or_fallback() + c.projector() * d.rot;
    s.tw += d.rot.dot(c.n());
    s.old = c;
    return apply(c, -s.xi, -s.hr - s.tw * c.n());
  }
};

/// LAMMPS's sliding rate with a perfect update: a tangential spring carried by rollkin's exactly
/// objective step-rotation frame and incremented by `lammps_sliding` (`radii`) or by the
/// lever-arm rate `P du^def`. Isolates the rate: with the radii the defect
/// stays O(δ Ω) at every dt, with the lever arms it falls at first order.
struct ExactTransportLammpsRateUpdate : Base {
  bool radii = true;
  struct State { C3 old; V3 xi = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const auto f = rk::frame_rotation(s.old.n(), c.n(), m.dth_p, m.dth_q);
    const V3 d = radii ? lammps_sliding(c, m) : V3(rk::tangential_deformation(c, m));
    s.xi = rk::transport_tangential(f.value(), s.xi).value_or_fallback() + d;
    s.old = c;
    return apply(c, -s.xi, V3::Zero());
  }
};

/// The models under the names the tests use, with their feed (and options) as template
/// parameters. Each one only sets the members of its `...Update`, which holds the code: compiled
/// once whatever the feed (`Fed` sets it).
template <class Update, Inc I>
struct Fed : Update {
  Fed() { this->inc = I; }
};
template <Inc I>
using NeverRotated = Fed<NeverRotatedUpdate, I>;
template <Inc I>
using LammpsHookeHistory = Fed<LammpsHookeHistoryUpdate, I>;
template <Inc I>
using LammpsGranular = Fed<LammpsGranularUpdate, I>;
template <Inc I>
using LammpsTwist = Fed<LammpsTwistUpdate, I>;
template <Inc I>
using LiggghtsEpsd2 = Fed<LiggghtsEpsd2Update, I>;
template <Inc I>
using YadeIncremental = Fed<YadeIncrementalUpdate, I>;
template <Inc I>
using MercuryRolling = Fed<MercuryRollingUpdate, I>;
template <Inc I>
using DriverCayley = Fed<DriverCayleyUpdate, I>;
template <Inc I, Frame F>
struct Rollkin : RollkinUpdate {
  Rollkin() {
    inc = I;
    frame = F;
  }
};
template <bool Radii>
struct ExactTransportLammpsRate : ExactTransportLammpsRateUpdate {
  ExactTransportLammpsRate() { radii = Radii; }
};

}  // namespace audit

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
// Every model takes its rates in one of two ways (the template parameter `Inc`):
// - Inc::rate: as the codes do, from the step's increments at the end-of-step contact:
//   sliding `P du^def` (tangential_deformation; eq. (1) with the current lever arms; LAMMPS's
//   `vtr dt`, YADE's `shearInc`) and relative rotation `dθ^q − dθ^p` (eq. (2); `relrot dt`);
// - Inc::exact: with rollkin's exactly objective finite-step forms (`finite_deformation` with the
//   start-of-step contact, `relative_rotation_increment`), so that the checker sees the update
//   of the history alone.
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

enum class Inc { rate, exact };

/// The two increments a history law integrates, in the axes of the end of the step.
struct Increments {
  V3 slide;  ///< tangential relative displacement of q's contact material w.r.t. p's
  V3 rot;    ///< relative rotation dθ^q − dθ^p (or its exact finite form)
};
template <Inc I>
Increments increments(const C3& old, const C3& c, const PM3& m) {
  if constexpr (I == Inc::rate) {
    return {rk::tangential_deformation(c, m), rk::relative_rotation(c, m)};
  } else {
    return {c.projector() * rk::finite_deformation(old, m),
            rk::relative_rotation_increment<double, 3>(m.dth_p, m.dth_q)};
  }
}

/// Effective rolling radius of the rolling-velocity models: 2/tr(−(K^p + K^q)): ρpρq/(ρp + ρq)
/// for spheres, ρ for a sphere on a plane (LAMMPS: Reff, a wall's Reff = radius).
inline double r_eff(const C3& c) { return -2.0 / (c.K_p() + c.K_q()).trace(); }

/// The force on q applied at the contact point, with its torques; plus a couple on q (−on p).
inline Response apply(const C3& c, const V3& f, const V3& couple_q) {
  Response r;
  r.force = f;
  r.torque_q = c.r_q().cross(f) + couple_q;
  r.torque_p = c.r_p().cross(V3(-f)) - couple_q;
  return r;
}

struct Base {
  using Scalar = double;
  static constexpr int Dim = 3;
};

/// Control: a tangential spring that adds objective increments and is never rotated nor
/// projected.
template <Inc I>
struct NeverRotated : Base {
  struct State { C3 old; V3 xi = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    s.xi += increments<I>(s.old, c, m).slide;
    s.old = c;
    return apply(c, -s.xi, V3::Zero());
  }
};

/// LAMMPS `pair gran/hooke/history` (src/GRANULAR/pair_gran_hooke_history.cpp): the shear
/// history is incremented by `vtr dt`, then its component along the current branch direction is
/// removed (projection onto the new tangent plane, no rescaling); force `−kt shear`.
template <Inc I>
struct LammpsHookeHistory : Base {
  struct State { C3 old; V3 xi = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    s.xi += increments<I>(s.old, c, m).slide;
    s.xi -= s.xi.dot(c.n()) * c.n();
    s.old = c;
    return apply(c, -s.xi, V3::Zero());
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
/// (src/GRANULAR/pair_granular.cpp of the 2022 releases; granular_model.cpp and the
/// gran_sub_mod_* files since 2023; doc page pair_granular): tangential and rolling histories are
/// projected onto the current tangent plane and rescaled to keep their length, then incremented
/// by `vtr dt` and `vrl dt`, `vrl = Reff (relrot × n)`; the twisting history is a scalar
/// incremented by `(relrot·n) dt`. Forces: `fs = −kt h_t`, `fr = −kr h_r` with the torque
/// `Reff n × fr` on i (q), and the twisting torque `−ktw h_tw n` on i.
template <Inc I>
struct LammpsGranular : Base {
  struct State { C3 old; V3 ht = V3::Zero(), hr = V3::Zero(); double htw = 0; };
  State start(const C3& c) const { return {c, V3::Zero(), V3::Zero(), 0.0}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const Increments d = increments<I>(s.old, c, m);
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

/// LIGGGHTS `rolling_friction epsd2` (src/rolling_model_epsd2.h; doc page gran_model): the
/// stored rolling torque is incremented by `kr dt` times the relative spin with its normal
/// (torsion) part removed, `kr = kt Reff²`, capped, and never rotated; torque `−M` on i (q).
template <Inc I>
struct LiggghtsEpsd2 : Base {
  struct State { C3 old; V3 M = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const V3 w = increments<I>(s.old, c, m).rot;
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
template <Inc I>
struct YadeIncremental : Base {
  struct State { C3 old; V3 fs = V3::Zero(), mb = V3::Zero(), mt = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero(), V3::Zero(), V3::Zero()}; }
  static void rotate(V3& x, const V3& a1, const V3& a2) {
    x -= x.cross(a1);
    x -= x.cross(a2);
  }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const Increments d = increments<I>(s.old, c, m);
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

/// Luding's objective rolling velocity `Reff (relrot × n)` (Luding, Granular Matter 10:235,
/// 2008) integrated by a rolling spring that is never projected or rotated; torque as LAMMPS.
template <Inc I>
struct LudingUnprojected : Base {
  struct State { C3 old; V3 hr = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    s.hr += r_eff(c) * increments<I>(s.old, c, m).rot.cross(c.n());
    s.old = c;
    return apply(c, V3::Zero(), r_eff(c) * c.n().cross(V3(-s.hr)));
  }
};

/// The example driver's contact law (examples/dem/contact_law.hpp): the tangential spring turned
/// by the Cayley rotation of `a = ½(n_old × n + ½ dt (ωi + ωj)·n n)`, its normal remainder
/// dropped, then incremented.
template <Inc I>
struct DriverCayley : Base {
  struct State { C3 old; V3 xi = V3::Zero(); };
  State start(const C3& c) const { return {c, V3::Zero()}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const V3& n = c.n();
    const V3 a = 0.5 * (s.old.n().cross(n) + (0.5 * (m.dth_p + m.dth_q).dot(n)) * n);
    const V3 ax = a.cross(s.xi);
    const V3 x = s.xi + (2.0 / (1.0 + a.squaredNorm())) * (ax + a.cross(ax));
    s.xi = x - x.dot(n) * n + increments<I>(s.old, c, m).slide;
    s.old = c;
    return apply(c, -s.xi, V3::Zero());
  }
};

/// rollkin's transport: tangential, rolling (Type 1 bending, a tangent rotation vector) and
/// twisting springs, carried by `frame_rotation` — the step-rotation frame (exactly objective,
/// `Frame::step`) or the least rotation plus the mean spin (`Frame::spin`).
enum class Frame { step, spin };
template <Inc I, Frame F>
struct Rollkin : Base {
  struct State { C3 old; V3 xi = V3::Zero(), hr = V3::Zero(); double tw = 0; };
  State start(const C3& c) const { return {c, V3::Zero(), V3::Zero(), 0.0}; }
  Response step(State& s, const C3& c, const PM3& m, double) const {
    const auto f = F == Frame::step ? rk::frame_rotation(s.old.n(), c.n(), m.dth_p, m.dth_q)
                                    : rk::frame_rotation(s.old.n(), c.n(), rk::frame_spin(s.old.n(), c.n(), m));
    const rk::FrameRotation<double, 3>& fr = f.value();
    const Increments d = increments<I>(s.old, c, m);
    s.xi = rk::transport_tangential(fr, s.xi).value_or_fallback() + d.slide;
    s.hr = rk::transport_rolling(fr, s.hr).value_or_fallback() + c.projector() * d.rot;
    s.tw += d.rot.dot(c.n());
    s.old = c;
    return apply(c, -s.xi, -s.hr - s.tw * c.n());
  }
};

}  // namespace audit

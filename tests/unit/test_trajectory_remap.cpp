// History under an imposed affine remap (docs/objectivity-audit.md, "Affine remapping"): two
// spheres in contact in a homogeneous compression. When the affine motion is carried by the
// velocities (the example driver; LAMMPS `fix deform ... remap v` once the flow is established),
// a velocity-integrated tangential spring (gran/hooke/history) loads with the affine sliding;
// when it is imposed on the positions (`remap x`) with the velocities left alone, the same
// sliding happens and the spring never sees it. Position increments (theory §10) see it in both.
#include <rollkin/rollkin.hpp>

#include <cmath>

#include "support/catch.hpp"

namespace {
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

struct Pair {
  V3 xi, xj;
  double ri, rj;
};

/// The rollkin contact of (i, j) with p = j, q = i (the LAMMPS labels, docs/api.md), contact
/// point mid-way in the overlap.
rollkin::Contact<double, 3> contact(const Pair& s) {
  const V3 l = s.xi - s.xj;  // from j to i
  const double r = l.norm(), delta = s.ri + s.rj - r;
  const V3 n = l / r;
  return rollkin::make_contact(s.xj, s.xi, (s.xj + (s.rj - delta / 2) * n).eval(), n,
                               rollkin::sphere_curvature(s.rj, n), rollkin::sphere_curvature(s.ri, n))
      .value();
}

/// gran/hooke/history's shear update for one step: += vtr dt, projected onto the plane ⟂ n.
void shear_update(V3& shear, const V3& n, const V3& vtr, double dt) {
  shear += vtr * dt;
  shear -= shear.dot(n) * n;
}

struct Outcome {
  V3 shear = V3::Zero();      ///< the velocity-integrated spring
  V3 slide = V3::Zero();      ///< the sliding measured from the position increments
  V3 type3_x = V3::Zero();    ///< Type 3 from the position increments
  V3 type3_v = V3::Zero();    ///< Type 3 from the velocities the code carries
  Pair end;
};

/// N steps of a homogeneous deformation x -> (I + dt L) x, carried by the velocities
/// (v = L x, as the driver does) or imposed on the positions with zero velocities (remap x).
Outcome run(bool affine_in_velocities, int N, double dt, const M3& L) {
  Pair s{V3(0.31, 0.0, 0.52), V3(-0.2, 0.05, -0.31), 0.6, 0.4};  // unequal, oblique branch
  const M3 A = M3::Identity() + dt * L;
  Outcome o;
  for (int k = 0; k < N; ++k) {
    const Pair old = s;
    s.xi = A * s.xi;
    s.xj = A * s.xj;
    const auto c = contact(s);
    // the velocities the code integrates: the affine flow, or nothing (remap x)
    const V3 vi = affine_in_velocities ? V3(L * old.xi) : V3::Zero();
    const V3 vj = affine_in_velocities ? V3(L * old.xj) : V3::Zero();
    const V3 vtr = c.projector() * (vi - vj);  // no spins: vtr = P (v_i − v_j)
    shear_update(o.shear, c.n(), vtr, dt);
    const rollkin::PairMotion<double, 3> dx{(s.xj - old.xj).eval(), (s.xi - old.xi).eval(), V3::Zero(), V3::Zero()};
    const rollkin::PairMotion<double, 3> dv{(vj * dt).eval(), (vi * dt).eval(), V3::Zero(), V3::Zero()};
    o.slide += rollkin::tangential_deformation(c, dx);
    o.type3_x += rollkin::rolling_type3(c, dx).value();
    o.type3_v += rollkin::rolling_type3(c, dv).value();
  }
  o.end = s;
  return o;
}
}  // namespace

TEST_CASE("affine remap: the spring loads with velocity-driven deformation and not with a position remap", "[remap]") {
  // triaxial-like compression: -2e-3 vertically, +1e-3 laterally, 2000 steps of dt 1e-2
  M3 L = M3::Zero();
  L.diagonal() << 1e-3, 1e-3, -2e-3;
  const int N = 2000;
  const double dt = 1e-2;
  const Outcome v = run(true, N, dt, L), x = run(false, N, dt, L);
  // the same positions, hence the same contact and the same sliding of the material points
  CHECK((v.end.xi - x.end.xi).norm() == 0.0);
  CHECK((v.slide - x.slide).norm() <= 1e-15);
  // that sliding is the affine one, ∫ P L l dt: about 1e-3 per unit length here
  const auto c0 = contact(run(true, 0, dt, L).end);
  const V3 affine = c0.projector() * (L * (c0.x_q() - c0.x_p())) * (N * dt);
  CHECK((v.slide - affine).norm() <= 2e-2 * affine.norm());
  CHECK(affine.norm() >= 1e-2);
  // the velocity-integrated spring sees it when the velocities carry the flow (to the few per
  // cent by which the projected spring and the plain sum differ as the normal turns by 0.02) ...
  CHECK((v.shear - v.slide).norm() <= 3e-2 * v.slide.norm());
  // ... and not at all under remap x
  CHECK(x.shear.norm() == 0.0);
  // Rolling statistics: for unequal spheres Type 3 contains the sliding coupling
  // ½(ρp − ρq)/(ρp + ρq) dū^def (theory §3.6), so a Type 3 computed from the velocities of a
  // remap-x run misses ½(ρp − ρq)/(ρp + ρq) times the affine sliding; from positions it is right.
  const double rho_p = 0.4, rho_q = 0.6;  // p = j, q = i
  const double coupling = 0.5 * (rho_p - rho_q) / (rho_p + rho_q);
  CHECK((v.type3_v - v.type3_x).norm() <= 1e-3 * v.type3_x.norm());
  CHECK(x.type3_v.norm() == 0.0);
  CHECK((x.type3_x - coupling * x.slide).norm() <= 2e-2 * std::abs(coupling) * x.slide.norm());
}

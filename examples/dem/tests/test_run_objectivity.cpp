// Whole-run objectivity of the driver (system.hpp's step, the contact laws, the list and the
// periodic cell): a rigid rotation Q of a whole assembly in mid-run (cell, positions,
// velocities, orientations, angular momenta, spins, forces and the histories the list stores)
// gives Q times the unrotated run over hundreds of steps: in 3D for triaxial ellipsoids,
// spheroids and spheres with friction and rolling and twisting springs, in 2D for disks,
// ellipses and four-arc ovals with friction and the rolling spring (twisting is 3D only).
#include "analysis_test_support.hpp"
#include "cloud_check.hpp"
#include "ellipsoid_runs.hpp"
#include "params_derived.hpp"
#include "protocol.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace dem;

namespace {

/// A rotation vector (3D) turned by Q; a 2D rotation is a scalar about the normal: unchanged.
template <int Dim>
Rot<Dim> turned(const Mat<Dim>& Q, const Rot<Dim>& r) {
  if constexpr (Dim == 3) return Q * r;
  static_cast<void>(Q);
  return r;
}

/// s turned by the rotation Q as a whole: the cell (H -> Q H, so the fractional coordinates stay),
/// every vector of the state and of the list's histories (unless !springs: the control) and j
/// sides, the rotation vectors (3D), the orientations (3D: R -> Q R; 2D: the angles + θ) and the
/// stress. The candidates are derived (not part of the state): left to be recorded again.
template <int Dim>
System<Dim> rotated(const System<Dim>& s, const Mat<Dim>& Q, bool springs = true) {
  System<Dim> r = s;
  r.H = Q * s.H;
  r.Hdot = Q * s.Hdot;
  for (auto* vs : {&r.x, &r.v, &r.f, &r.list.x_build})
    for (Vec<Dim>& u : *vs) u = Q * u;
  for (auto* rs : {&r.w, &r.t})
    for (Rot<Dim>& u : *rs) u = turned<Dim>(Q, u);
  if constexpr (Dim == 3) {
    for (Vec<3>& u : r.Lmom) u = Q * u;
    const Eigen::Quaterniond q(Q);
    for (Eigen::Quaterniond& o : r.orient) o = q * o;
  } else {
    const double theta = std::atan2(Q(1, 0), Q(0, 0));
    for (double& a : r.angle) a += theta;
  }
  for (Entry<Dim>& e : r.list.entries) {  // the springs and their normal; the twist is a scalar
    if (!springs) continue;
    e.h.s.tangential = Q * e.h.s.tangential;
    e.h.s.rolling = Q * e.h.s.rolling;
    e.h.s.n = Q * e.h.s.n;
  }
  for (JSide<Dim>& j : r.list.jside) {
    j.f = Q * j.f;
    j.t = turned<Dim>(Q, j.t);
  }
  r.list.H_build = Q * s.list.H_build;
  r.stress = Q * s.stress * Q.transpose();
  r.cand = Candidates<Dim>{};
  return r;
}

/// The largest differences between Q (run a) and the rotated run b, each over its scale.
struct Gap {
  double x = 0, orient = 0, w = 0, f = 0, t = 0;
  double w_max = 0, f_max = 0, t_max = 0;
  double largest() const { return std::max({x, orient, w / w_max, f / f_max, t / t_max}); }
};
template <int Dim>
Gap gap(const System<Dim>& a, const System<Dim>& b, const Mat<Dim>& Q) {
  Gap g;
  const Mat<Dim> Hi = b.H.inverse();
  for (std::size_t i = 0; i < a.size(); ++i) {
    Vec<Dim> d = b.x[i] - Q * a.x[i];  // modulo the lattice (a particle wrapped on one side only)
    const Vec<Dim> s = Hi * d;
    d -= b.H * s.array().round().matrix();
    g.x = std::max(g.x, d.norm());
    if constexpr (Dim == 3) {
      if (!a.orient.empty())
        g.orient = std::max(g.orient, (Eigen::Quaterniond(Q) * a.orient[i]).angularDistance(b.orient[i]));
    } else if (!a.angle.empty()) {
      g.orient = std::max(g.orient, std::abs(b.angle[i] - a.angle[i] - std::atan2(Q(1, 0), Q(0, 0))));
    }
    g.w = std::max(g.w, (b.w[i] - turned<Dim>(Q, a.w[i])).norm());
    g.f = std::max(g.f, (b.f[i] - Q * a.f[i]).norm());
    g.t = std::max(g.t, (b.t[i] - turned<Dim>(Q, a.t[i])).norm());
    g.w_max = std::max(g.w_max, a.w[i].norm());
    g.f_max = std::max(g.f_max, a.f[i].norm());
    g.t_max = std::max(g.t_max, a.t[i].norm());
  }
  return g;
}

/// Runs a 150 steps, then its copy turned by Q (its springs too, unless !springs), then 250
/// steps of both; reports the gap (WARN) and returns the largest relative one.
template <int Dim>
double run_gap(System<Dim>& a, const Mat<Dim>& Q, const std::string& what, bool springs) {
  for (int k = 0; k < 150; ++k) a.step();
  System<Dim> b = rotated(a, Q, springs);
  std::size_t contacts = 0, sliding = 0, rolling = 0;
  for (int k = 0; k < 250; ++k) {
    a.step();
    b.step();
    contacts = std::max(contacts, a.n_contacts);
  }
  for (const Entry<Dim>& e : a.list.entries) {
    sliding += e.h.touching && e.h.sliding ? 1 : 0;
    rolling += e.h.touching && (e.h.sliding & 2) ? 1 : 0;
  }
  const Gap g1 = gap(a, b, Q);
  CAPTURE(what, contacts, sliding, rolling);
  WARN("whole-run rotation, " << what
       << (springs ? "" : ", the springs left unturned (control)") << ": after 250 steps (up to "
       << contacts
       << " contacts, " << sliding << " at a limit, " << rolling << " at the rolling one) |dx| " << g1.x << ", orientation " << g1.orient
       << " rad, |dw|/max|w| " << g1.w / g1.w_max << ", |df|/max|f| " << g1.f / g1.f_max
       << ", |dt|/max|t| " << g1.t / g1.t_max);
  CHECK(contacts > 30);
  CHECK(sliding > 0);  // the limits were reached, not only the springs
  CHECK(rolling > 0);  // the rolling one too
  return g1.largest();
}

/// 60 particles of the tiny preset (shape, aspect, axes) with friction and rolling and twisting
/// springs and limits, random velocities and spins, compressed over 400 steps, turned by a
/// seeded random rotation after 150 (run_gap).
double rotated_run_gap(const std::string& shape, double aspect, const std::string& axes,
                       bool springs = true) {
  Params p;
  apply_preset("tiny", p);
  p.dim = 3;
  p.n3 = 60;
  p.shape = shape;
  p.aspect = aspect;
  p.axes = axes;
  p.phi0_3 = 0.3;
  p.mu_roll = 0.1;
  p.k_roll = 5e4;
  p.mu_twist = 0.1;
  p.k_twist = 50;
  p.out = analysis_test::fresh_dir("objectivity");
  Run<3> r = dem_test::ellipsoid_cloud(p, 0.5, 400);
  std::mt19937_64 g(20261224);
  Eigen::Quaterniond q(uniform01(g) - 0.5, uniform01(g) - 0.5, uniform01(g) - 0.5, uniform01(g) - 0.5);
  const std::string what = !axes.empty() ? "ellipsoids " + axes
                           : shape == "disk" ? std::string("spheres")
                                             : "spheroids of aspect " + std::to_string(aspect).substr(0, 4);
  return run_gap<3>(r.sys, q.normalized().toRotationMatrix(), what, springs);
}

/// The same in 2D: 60 disks, ellipses or ovals (cloud_check.hpp's cloud) with friction and the
/// rolling spring and limit, random velocities and spins, compressed over 400 steps, turned by
/// a seeded random angle after 150.
double rotated_run_gap_2d(const std::string& shape, double aspect, bool springs = true) {
  Run<2> r = dem_test::cloud_2d(shape, aspect, 60, 0.8, 400, "objectivity_2d", true, 0.1, 5e4);
  std::mt19937_64 g(20261224);
  const double theta = 2 * M_PI * uniform01(g);
  const std::string what = shape == "disk" ? std::string("disks")
                                           : shape + "s of aspect " + std::to_string(aspect).substr(0, 4);
  return run_gap<2>(r.sys, Eigen::Rotation2Dd(theta).toRotationMatrix(), what, springs);
}

}  // namespace

TEST_CASE("whole-run objectivity: a rotated assembly gives the rotated run",
          "[dem][ellipsoid][triaxial][objectivity]") {
  CHECK(rotated_run_gap("ellipsoid", 1, "2:1.5:1") < 1e-9);
  CHECK(rotated_run_gap("ellipsoid", 1.5, "") < 1e-9);
  CHECK(rotated_run_gap("disk", 1, "") < 1e-9);
  CHECK(rotated_run_gap("disk", 1, "", false) > 1e-3);  // the control: the test sees a miss
}

TEST_CASE("whole-run objectivity in 2D: a rotated assembly gives the rotated run",
          "[dem][ellipse][oval][objectivity]") {
  CHECK(rotated_run_gap_2d("ellipse", 1.5) < 1e-9);
  CHECK(rotated_run_gap_2d("oval", 1.5) < 1e-9);
  CHECK(rotated_run_gap_2d("disk", 1) < 1e-9);
  CHECK(rotated_run_gap_2d("disk", 1, false) > 1e-3);  // the control: the test sees a miss
}

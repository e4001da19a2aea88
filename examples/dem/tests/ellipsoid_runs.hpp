#pragma once
/// The driver's ellipsoid test systems, shared by the spheroid and triaxial tests: the energy of
/// a frictionless undamped pair, a spinning off-centre collision of two ellipsoids, and a
/// random cloud compressed at a constant rate.

#include "collision_check.hpp"
#include "params_validate.hpp"
#include "protocol.hpp"
#include "system.hpp"

#include "support/catch.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace dem_test {

/// Kinetic energy (translation, ½ L·ω) plus the normal springs' ½ k_n δ², δ from the solver.
inline double ellipsoid_energy(const dem::System<3>& s) {
  double e = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    dem::shapes::RigidBody<3> b = s.rigid_body(i);
    b.v = s.v[i];
    e += b.kinetic_energy();
  }
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const auto c = dem::shapes::ellipsoid_contact<3>(s.body(i), s.body(j));
      if (c.touching()) e += 0.5 * s.law.kn * c.overlap * c.overlap;
    }
  return e;
}

/// Two spinning ellipsoids (bounding radii 0.5 and 0.6, semi-axes r / axis_div: System's
/// divisors) thrown at each other off-centre, frictionless and undamped, over the time
/// `duration` (from apart to apart) at time step dt.
inline Collision ellipsoid_collision(double dt, const dem::Vec<3>& axis_div, double duration = 0.3) {
  using dem::Vec;
  dem::System<3> s;
  s.ellipses = true;
  s.axis_div = axis_div;
  s.H = dem::Mat<3>::Identity() * 20;
  s.add(Vec<3>(9.45, 10.0, 10.0), 0.5, 1.0);
  s.add(Vec<3>(10.45, 10.25, 10.1), 0.6, 1.0);
  s.orient[0] = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec<3>(0, 0.6, 0.8)));
  s.orient[1] = Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Vec<3>(0.8, 0, 0.6)));
  s.v[0] = Vec<3>(1.0, 0.1, 0.0);
  s.v[1] = Vec<3>(-1.0, 0.0, 0.05);
  s.Lmom[0] = s.rigid_body(0).rotation() * s.inertia[0].cwiseProduct(Vec<3>(2, -1, 0.5));
  s.Lmom[1] = s.rigid_body(1).rotation() * s.inertia[1].cwiseProduct(Vec<3>(-1, 0.5, 1.5));
  for (std::size_t i = 0; i < 2; ++i) s.w[i] = s.rigid_body(i).omega();
  s.law = dem::ContactLaw{};
  s.law.mu = 0;
  s.law.gamma_n = 0;
  s.law.gamma_t = 0;
  s.dt = dt;
  const auto momenta = [&](Vec<3>& p, Vec<3>& L) {
    p.setZero();
    L.setZero();
    for (std::size_t i = 0; i < 2; ++i) {
      dem::shapes::RigidBody<3> b = s.rigid_body(i);
      b.x = s.x[i];
      b.v = s.v[i];
      p += s.mass[i] * s.v[i];
      L += b.angular_momentum();
    }
  };
  Vec<3> p0, L0;
  momenta(p0, L0);
  s.prepare();
  const double e0 = ellipsoid_energy(s);
  REQUIRE(s.n_contacts == 0);
  Collision r;
  const Eigen::Quaterniond q0 = s.orient[0];
  const auto steps = static_cast<int>(std::lround(duration / dt));
  bool touched = false;
  for (int k = 0; k < steps; ++k) {
    s.step();
    touched = touched || s.n_contacts > 0;
    r.energy_error = std::max(r.energy_error, std::abs(ellipsoid_energy(s) - e0));
    const auto c = dem::shapes::ellipsoid_contact<3>(s.body(0), s.body(1));
    r.max_overlap = std::max(r.max_overlap, c.overlap);
  }
  REQUIRE(touched);
  REQUIRE(s.n_contacts == 0);  // and end apart
  Vec<3> p1, L1;
  momenta(p1, L1);
  r.momentum_error = (p1 - p0).norm();
  r.angular_momentum_error = (L1 - L0).norm();
  r.turned = s.orient[0].angularDistance(q0);
  return r;
}

/// The run of parameters p (3D; validated here) placed as the driver does, the loading's law
/// (friction on), seeded random velocities and spins (ellipsoids: L = I ω, the same spins), and
/// the cell compressed at a constant rate to solid fraction phi in `steps` steps.
inline dem::Run<3> ellipsoid_cloud(dem::Params p, double phi, int steps) {
  using dem::Vec;
  dem::validate(p);
  dem::Run<3> r(p, p.out);
  r.quiet = true;
  r.setup();
  r.sys.law = dem::contact_law(p, true);
  std::mt19937_64 g(5);
  for (std::size_t i = 0; i < r.sys.size(); ++i) {
    r.sys.v[i] = Vec<3>(dem::uniform01(g) - 0.5, dem::uniform01(g) - 0.5, dem::uniform01(g) - 0.5);
    const Vec<3> w(dem::uniform01(g) - 0.5, dem::uniform01(g) - 0.5, dem::uniform01(g) - 0.5);
    if (r.sys.ellipses)  // the same spin: L = I w (the inertia of a sphere at aspect 1)
      r.sys.Lmom[i] = r.sys.rigid_body(i).rotation() *
                      r.sys.inertia[i].cwiseProduct(r.sys.rigid_body(i).rotation().transpose() * w);
    r.sys.w[i] = w;
  }
  const double shrink = 1 - std::cbrt(r.sys.solid_volume() / r.sys.volume() / phi);
  r.sys.Hdot = -shrink / (steps * r.sys.dt) * r.sys.H;
  return r;
}

/// Every pair of the list that the solver finds overlapping (or apart) by more than 1e-3 is
/// touching (or not) in the list's history: the force loop saw the solver's contacts.
inline void check_list_is_solver(const dem::System<3>& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    for (auto k = static_cast<std::size_t>(s.list.row[i]);
         k < static_cast<std::size_t>(s.list.row[i + 1]); ++k) {
      const dem::Entry<3>& en = s.list.entries[k];
      const auto j = static_cast<std::size_t>(en.j);
      const auto c =
          dem::shapes::ellipsoid_contact<3>(s.body(i), s.body(j, s.x[j] + s.H * en.image()));
      if (std::abs(c.overlap) > 1e-3) CHECK((en.h.touching != 0) == (c.overlap > 0));
    }
}

}  // namespace dem_test

// Tests of the DEM driver's engine: the contact law (contact_law.hpp), the periodic cell and
// the neighbour list (periodic_cell.hpp, neighbour_list.hpp) and the integrator (system.hpp).
// Fast: the whole file runs in seconds in Release.
#include "params_derived.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#include <Eigen/Geometry>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <random>
#include <string>

using namespace dem;

namespace {

template <int Dim>
System<Dim> two_body(const Vec<Dim>& xi, const Vec<Dim>& xj, double L, double r = 0.5) {
  System<Dim> s;
  s.H = Mat<Dim>::Identity() * L;
  s.add(xi, r, 1.0);
  s.add(xj, r, 1.0);
  s.law = {1e5, 1e5, 0.5, 0.0, 0.0};
  s.dt = 1e-4;
  s.skin = 0.2;
  return s;
}

template <int Dim>
double kinetic(const System<Dim>& s) {
  double e = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    e += 0.5 * s.mass[i] * s.v[i].squaredNorm() + 0.5 / s.inv_I[i] * s.w[i].squaredNorm();
  return e;
}

template <int Dim>
Vec<Dim> momentum(const System<Dim>& s) {
  Vec<Dim> p = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i];
  return p;
}

/// Head-on collision without damping; returns the relative energy error after separation.
template <int Dim>
double collide(double dt, double* momentum_err) {
  Vec<Dim> a = Vec<Dim>::Constant(5.0), b = a;
  a(0) = 4.0;
  b(0) = 5.05;
  System<Dim> s = two_body<Dim>(a, b, 10.0);
  s.rad[1] = 0.45;  // unequal sizes and masses
  s.mass[1] = particle_mass(Dim, 0.9, 1.0);
  s.inv_m[1] = 1.0 / s.mass[1];
  s.dt = dt;
  s.v[0](0) = 1.0;
  s.v[1](0) = -0.7;
  const Vec<Dim> p0 = momentum(s);
  const double e0 = kinetic(s);
  s.prepare();
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    s.step();
    if (s.n_contacts > 0) touched = true;
    if (touched && s.n_contacts == 0) break;
    *momentum_err = std::max(*momentum_err, (momentum(s) - p0).norm() / p0.norm());
  }
  REQUIRE(touched);
  REQUIRE(s.n_contacts == 0);
  // separating after the bounce
  REQUIRE(s.v[0](0) < 0);
  return std::abs(kinetic(s) - e0) / e0;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("head-on collision: momentum exact, energy conserved to O(dt^2)",
                       "[dem][collision]", ((int Dim), Dim), 2, 3) {
  double pm = 0;
  const double e1 = collide<Dim>(2e-4, &pm);
  const double e2 = collide<Dim>(1e-4, &pm);
  CAPTURE(e1, e2, pm);
  CHECK(pm < 1e-13);
  CHECK(e1 < 5e-3);
  CHECK(e2 < e1 / 3.0);  // second order: halving dt divides the error by ~4
}

TEST_CASE("damping dissipates energy in a collision", "[dem][collision]") {
  System<3> s = two_body<3>(Vec<3>(4, 5, 5), Vec<3>(5.05, 5, 5), 10.0);
  s.law.gamma_n = 200;
  s.v[0](0) = 1;
  const double e0 = kinetic(s);
  s.prepare();
  for (int k = 0; k < 20000; ++k) s.step();
  CHECK(kinetic(s) < 0.95 * e0);
}

TEMPLATE_TEST_CASE_SIG("Coulomb limit on a sliding contact", "[dem][friction]", ((int Dim), Dim),
                       2, 3) {
  ContactLaw law{1e5, 1e5, 0.5, 50, 20};
  Vec<Dim> l = Vec<Dim>::Zero();
  l(0) = 0.99;  // overlap 0.01 for radii 0.5
  Vec<Dim> dv = Vec<Dim>::Zero();
  dv(1) = 0.3;  // steady sliding
  const Rot<Dim> w0 = Rot<Dim>::Zero();
  History<Dim> h;
  ContactForce<Dim> c;
  const double fn = 1e5 * 0.01;
  double ft_first = 0;
  for (int k = 0; k < 2000; ++k) {
    contact_force<Dim>(l, 0.5, 0.5, dv, w0, w0, 0.5, law.spring(), 1e-4, h, c);
    const double ft = std::abs(c.f(1));
    if (k == 0) ft_first = ft;
    CHECK(ft <= 0.5 * fn * (1 + 1e-12));
    CHECK(c.f(0) == Catch::Approx(fn));
  }
  CHECK(ft_first < 0.5 * fn);  // elastic at first
  CHECK(std::abs(c.f(1)) == Catch::Approx(0.5 * fn).epsilon(1e-12));
  CHECK(c.f(1) < 0);  // opposes the sliding of j relative to i
  CHECK(h.sliding == 1);
  // torques: both equal -a (n x f_t), a = r - delta/2
  if constexpr (Dim == 2) {
    CHECK(c.ti(0) == Catch::Approx(-0.495 * c.f(1)));
    CHECK(c.tj(0) == Catch::Approx(-0.495 * c.f(1)));
  }
  // reversing the sliding releases the spring first (no jump in force)
  dv = -dv;
  contact_force<Dim>(l, 0.5, 0.5, dv, w0, w0, 0.5, law.spring(), 1e-4, h, c);
  CHECK(std::abs(c.f(1)) <= 0.5 * fn);
}

TEST_CASE("objective tangential history: rigid rotation of a loaded pair (3D)",
          "[dem][objectivity]") {
  ContactLaw law{1e5, 1e5, 10.0, 0, 0};  // no sliding, no damping: pure spring
  const double ri = 0.5, rj = 0.6, dt = 1e-4;
  Vec<3> l0(1.09, 0, 0);
  History<3> h;
  ContactForce<3> c;
  // load the spring tangentially (j moves along y and z relative to i)
  for (int k = 0; k < 50; ++k)
    contact_force<3>(l0, ri, rj, Vec<3>(0, 0.2, -0.1), Vec<3>::Zero(),
                     Vec<3>::Zero(), 0.5, law.spring(), dt, h, c);
  const Vec<3> ft0 = c.f - c.f.dot(l0.normalized()) * l0.normalized();
  REQUIRE(ft0.norm() > 0);
  // rigid rotation of the pair (positions, step displacements, spins) about a skew axis: the
  // law takes each step's finite motion (the displacement l_k - l_{k-1}, the rotation Omega dt,
  // as the driver's integrator gives them), and its exact transport turns the spring with the
  // pair, to rounding at every step
  const Vec<3> Omega = Vec<3>(0.3, -1.0, 2.0).normalized() * 3.0;
  const int nsteps = 5000;  // total angle 1.5 rad
  Vec<3> l_prev = l0;
  for (int k = 1; k <= nsteps; ++k) {
    const Eigen::AngleAxisd R(Omega.norm() * dt * k, Omega.normalized());
    const Vec<3> l = R * l0;
    contact_force<3>(l, ri, rj, (l - l_prev) / dt, Omega, Omega, 0.5, law.spring(), dt, h, c);
    l_prev = l;
    const Vec<3> n = l.normalized();
    const Vec<3> ft = c.f - c.f.dot(n) * n;
    // to rounding, which the step displacements (l - l_prev)/dt x dt add up over the steps
    REQUIRE(ft.norm() == Catch::Approx(ft0.norm()).epsilon(1e-10));
    if (k == nsteps) {
      const Vec<3> expect = R * ft0;
      CAPTURE(ft.transpose(), expect.transpose());
      CHECK((ft - expect).norm() < 1e-9 * ft0.norm());
    }
  }
}

TEST_CASE("objective tangential history: rigid rotation of a loaded pair (2D)",
          "[dem][objectivity]") {
  ContactLaw law{1e5, 1e5, 10.0, 0, 0};
  const double dt = 1e-4;
  Vec<2> l0(0.98, 0);
  History<2> h;
  ContactForce<2> c;
  const Rot<2> zero = Rot<2>::Zero();
  for (int k = 0; k < 50; ++k)
    contact_force<2>(l0, 0.5, 0.5, Vec<2>(0, 0.2), zero, zero, 0.5, law.spring(), dt, h, c);
  const double ft0 = c.f(1);
  const double Om = 2.0;
  Rot<2> w;
  w(0) = Om;
  Vec<2> l_prev = l0;
  for (int k = 1; k <= 5000; ++k) {  // finite step motions, as in 3D
    const Eigen::Rotation2Dd R(Om * dt * k);
    const Vec<2> l = R * l0;
    contact_force<2>(l, 0.5, 0.5, (l - l_prev) / dt, w, w, 0.5, law.spring(), dt, h, c);
    l_prev = l;
    const Vec<2> expect = R * Vec<2>(c.fn, ft0);
    REQUIRE((c.f - expect).norm() < 1e-9 * std::abs(ft0));
  }
}

namespace {
/// Two equal spheres (disks) in a cell 1.98 wide along x, each touching the other on both
/// sides (overlap 0.01, normal forces balanced, no drift), turning as meshing gears (i at +w,
/// j at -w: no slip at either contact, so only the rolling resistance can act) about e3, or
/// (3D, `twist`) both spinning about the normal e1 in opposite senses (pure twist). Returns
/// the system after `steps` steps and i's total rotation about the spin axis in *angle.
template <int Dim>
System<Dim> gear_pair(const ContactLaw& law, bool twist, int steps, double* angle) {
  System<Dim> s;
  s.H = Mat<Dim>::Identity() * 10.0;
  s.H(0, 0) = 1.98;
  Vec<Dim> c = Vec<Dim>::Constant(5.0);
  c(0) = 0.0;
  s.add(c, 0.5, 1.0);
  c(0) = 0.99;
  s.add(c, 0.5, 1.0);
  s.law = law;
  s.dt = 1e-4;
  const int axis = twist ? 0 : (Dim == 2 ? 0 : 2);
  s.w[0](axis) = 1.0;
  s.w[1](axis) = -1.0;
  s.prepare();
  REQUIRE(s.n_contacts == 2);
  *angle = 0;
  for (int k = 0; k < steps; ++k) {
    s.step();
    *angle += s.w[0](axis) * s.dt;
  }
  REQUIRE(s.n_contacts == 2);
  return s;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("rolling resistance stops meshing gears, which turn with it off or with mu_r = 0",
                       "[dem][rolling]", ((int Dim), Dim), 2, 3) {
  const ContactLaw off{1e5, 1e5, 0.5, 0, 0};
  ContactLaw zero = off;  // springs and dashpot, but no limit: no moment at all
  zero.kr = 1e5;
  zero.gamma_r = 50;
  ContactLaw on = zero;
  on.mu_r = 0.1;
  const int steps = 2000;  // 0.2 time units: 0.2 rad of free turning
  double a_off = 0, a_zero = 0, a_on = 0;
  const System<Dim> s_off = gear_pair<Dim>(off, false, steps, &a_off);
  const System<Dim> s_zero = gear_pair<Dim>(zero, false, steps, &a_zero);
  const System<Dim> s_on = gear_pair<Dim>(on, false, steps, &a_on);
  // off: no slip, nothing resists, the gears keep turning (to rounding)
  CHECK(a_off == Catch::Approx(0.2).epsilon(1e-9));
  CHECK(s_off.w[0].norm() == Catch::Approx(1.0).epsilon(1e-9));
  // mu_r = 0 is off, bitwise
  CHECK(s_zero.x == s_off.x);
  CHECK(s_zero.w == s_off.w);
  CHECK(s_zero.t == s_off.t);
  // on: the rolling springs (and the moment mu_r F_n R* per contact, 1e5 x 0.01 x 0.1 x 0.25
  // = 25) stop them within a few steps; what is left is an elastic wobble of ~1e-3 rad
  CHECK(std::abs(a_on) < 0.01);
  const double moment_cap = 0.1 * (1e5 * 0.01) * 0.25;
  for (std::size_t i = 0; i < 2; ++i)  // the centres stay put: the moments are couples
    CHECK((s_on.x[i] - s_off.x[i]).norm() < 1e-9);
  CHECK(s_on.t[0].norm() <= 2 * moment_cap * (1 + 1e-9));
}

TEST_CASE("twisting resistance stops a pair spinning about its normal", "[dem][rolling]") {
  const ContactLaw off{1e5, 1e5, 0.5, 0, 0};
  ContactLaw on = off;
  on.ktw = 1e3;
  on.gamma_tw = 1;
  on.mu_tw = 0.1;
  double a_off = 0, a_on = 0;
  gear_pair<3>(off, true, 2000, &a_off);
  gear_pair<3>(on, true, 2000, &a_on);
  CHECK(a_off == Catch::Approx(0.2).epsilon(1e-9));  // nothing resists a twist
  CHECK(std::abs(a_on) < 0.02);
}

TEMPLATE_TEST_CASE_SIG("a pair across the periodic boundary equals the same pair inside",
                       "[dem][periodic]", ((int Dim), Dim), 2, 3) {
  const double L = 10;
  Vec<Dim> d = Vec<Dim>::Zero();
  d(0) = 0.93;
  d(1) = 0.12;
  Vec<Dim> in_i = Vec<Dim>::Constant(4.0);
  Vec<Dim> across_i = Vec<Dim>::Constant(4.0);
  across_i(0) = 9.6;  // j's image is across the x face (and the corner in y for the shift)
  across_i(1) = 9.95;
  System<Dim> a = two_body<Dim>(in_i, in_i + d, L);
  Vec<Dim> xj = across_i + d;
  for (int k = 0; k < Dim; ++k) xj(k) -= L * std::floor(xj(k) / L);  // wrapped into the cell
  System<Dim> b = two_body<Dim>(across_i, xj, L);
  Mat<Dim> rate = Mat<Dim>::Zero();
  rate(0, 0) = -0.2;
  rate(1, 1) = 0.1;
  for (System<Dim>* s : {&a, &b}) {
    s->law.gamma_n = 100;
    s->law.gamma_t = 50;
    s->rad[1] = 0.47;
    s->v[0](1) = 0.3;
    s->v[1](0) = -0.2;
    s->w[0](0) = 1.0;
    s->w[1](0) = -2.0;
    s->Hdot = rate * s->H;  // deforming cell: the image velocity includes Hdot * image
    s->prepare();
  }
  REQUIRE(a.list.entries.size() == 1);
  REQUIRE(b.list.entries.size() == 1);
  REQUIRE(a.n_contacts == 1);
  CHECK(b.list.entries[0].image().cwiseAbs().sum() > 0);  // really across the boundary
  for (int k = 0; k < 300; ++k) {
    a.step();
    b.step();
    REQUIRE(a.n_contacts == b.n_contacts);
    for (std::size_t i = 0; i < 2; ++i) {
      const double tol = 1e-9 * (1 + a.f[i].norm());
      REQUIRE((a.f[i] - b.f[i]).norm() < tol);
      REQUIRE((a.t[i] - b.t[i]).norm() < tol);
    }
    REQUIRE((a.stress - b.stress).norm() < 1e-9 * (1 + a.stress.norm()));
  }
}

namespace {
/// Random overlapping particles in a cell (n, widths), frictionless and at rest.
template <int Dim>
System<Dim> random_cloud(int n, const Vec<Dim>& widths, std::uint64_t seed) {
  System<Dim> s;
  s.H = widths.asDiagonal();
  std::mt19937_64 g(seed);
  for (int k = 0; k < n; ++k) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x(d) = uniform01(g) * widths(d);
    s.add(x, 0.3 + 0.4 * uniform01(g), 1.0);
  }
  s.law = {1e5, 1e5, 0.0, 0.0, 0.0};
  s.dt = 1e-5;
  s.skin = 0.2;
  return s;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("the neighbour list finds every contact, in thick and thin cells",
                       "[dem][neighbours]", ((int Dim), Dim), 2, 3) {
  for (double thin : {8.0, 2.5, 1.7}) {  // 1.7: a single bin across (a pair can touch twice)
    Vec<Dim> wd = Vec<Dim>::Constant(8.0);
    wd(Dim - 1) = thin;
    System<Dim> s = random_cloud<Dim>(Dim == 2 ? 60 : 150, wd, 7);
    s.prepare();
    // brute force over all pairs and the 3^Dim nearest images
    std::size_t count = 0;
    Mat<Dim> sig = Mat<Dim>::Zero();
    const int nimg = Dim == 2 ? 9 : 27;
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t j = i + 1; j < s.size(); ++j)
        for (int c = 0; c < nimg; ++c) {
          Vec<Dim> img;
          int code = c;
          for (int d = 0; d < Dim; ++d) {
            img(d) = code % 3 - 1;
            code /= 3;
          }
          const Vec<Dim> l = s.x[j] + s.H * img - s.x[i];
          const double delta = s.rad[i] + s.rad[j] - l.norm();
          if (delta > 0) {
            ++count;
            sig += 1e5 * delta * l.normalized() * l.transpose();
          }
        }
    sig /= s.volume();
    CAPTURE(thin);
    CHECK(s.n_contacts == count);
    CHECK((s.stress - sig).norm() < 1e-9 * sig.norm());
  }
}

#ifdef _OPENMP
TEST_CASE("results do not depend on the number of threads (bitwise)", "[dem][threads]") {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    System<2> s = random_cloud<2>(1200, Vec<2>(40.0, 40.0), 11);
    s.law = {1e5, 1e5, 0.5, 200, 100};
    s.Hdot(0, 0) = -0.05 * s.H(0, 0);
    s.prepare();
    REQUIRE(s.parallel());
    for (int k = 0; k < 100; ++k) s.step();
    return s;
  };
  const System<2> a = run(1), b = run(2);
  omp_set_num_threads(1);
  CHECK(a.x == b.x);
  CHECK(a.v == b.v);
  CHECK(a.w == b.w);
  CHECK(a.stress == b.stress);
}
#endif

// Tests of the rigid-body integrator (shapes/rigid_body.hpp) and of a small simulation through
// the new parts: the torque-free symmetric top against its closed-form precession (second
// order), free triaxial rotation (energy O(dt²), angular momentum exact, unit quaternion), the
// inertia of spheres and disks, and a frictionless undamped collision of two ellipses/ellipsoids
// (shapes/ellipsoid_contact.hpp) conserving energy to O(dt²) and momenta to rounding.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <rollkin/contact.hpp>
#include <rollkin/rolling.hpp>

#include "shapes/ellipsoid.hpp"
#include "shapes/ellipsoid_contact.hpp"
#include "shapes/rigid_body.hpp"
#include "support/catch.hpp"

using namespace dem;
using namespace dem::shapes;

namespace {

/// Orientation error: the angle of R_a R_bᵀ.
double rotation_angle_between(const Mat<3>& Ra, const Mat<3>& Rb) {
  return Eigen::AngleAxisd(Mat<3>(Ra * Rb.transpose())).angle();
}

/// The symmetric top I = (Iperp, Iperp, I3), torque-free, integrated to time T in steps of dt;
/// returns the largest orientation error against the closed form
/// `R(t) = Rot(L̂, |L| t / Iperp) R0 Rot(e3, (1/I3 − 1/Iperp) L3 t)`, L3 = (R0ᵀ L)·e3.
double top_error(double dt, double T) {
  RigidBody<3> b;
  b.inertia = Rot<3>(1.0, 1.0, 0.4);
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec<3>(1, 2, 3).normalized()));
  b.L = Vec<3>(0.2, -0.5, 1.1);
  const Mat<3> R0 = b.rotation();
  const double Lnorm = b.L.norm(), L3 = (R0.transpose() * b.L)(2);
  const Vec<3> Lhat = b.L / Lnorm;
  const int steps = static_cast<int>(std::lround(T / dt));
  double worst = 0;
  for (int k = 1; k <= steps; ++k) {
    rotate_free(b, dt);
    const double t = k * dt;
    const Mat<3> exact =
        Eigen::AngleAxisd(Lnorm * t / b.inertia(0), Lhat).toRotationMatrix() * R0 *
        Eigen::AngleAxisd((1 / b.inertia(2) - 1 / b.inertia(0)) * L3 * t, Vec<3>::UnitZ())
            .toRotationMatrix();
    worst = std::max(worst, rotation_angle_between(b.rotation(), exact));
  }
  return worst;
}

}  // namespace

TEST_CASE("rigid body: the torque-free symmetric top precesses as the closed form, O(dt^2)",
          "[shapes][rigid]") {
  const double e1 = top_error(0.02, 10.0), e2 = top_error(0.01, 10.0);
  CAPTURE(e1, e2);
  WARN("symmetric top, worst angle error: " << e1 << " (dt 0.02), " << e2 << " (0.01)");
  CHECK(e1 < 5e-4);                                  // measured 2.0e-4 rad
  CHECK(e1 / e2 == Catch::Approx(4.0).margin(0.2));  // second order
}

TEST_CASE("rigid body: free triaxial rotation keeps L exactly, |q| = 1, energy within O(dt^2)",
          "[shapes][rigid]") {
  const auto run = [](double dt, RigidBody<3>* out) {
    RigidBody<3> b;
    b.inertia = Rot<3>(1.0, 2.0, 3.0);
    b.L = Vec<3>(0.3, 1.0, 0.2);  // near the intermediate axis: the tumbling case
    const double E0 = b.kinetic_energy();
    double worst = 0;
    for (int k = 0; k < static_cast<int>(std::lround(40.0 / dt)); ++k) {
      rotate_free(b, dt);
      worst = std::max(worst, std::abs(b.kinetic_energy() / E0 - 1));
    }
    *out = b;
    return worst;
  };
  RigidBody<3> b1, b2;
  const double e1 = run(0.02, &b1), e2 = run(0.01, &b2);
  CAPTURE(e1, e2);
  WARN("triaxial rotor, worst relative energy error: " << e1 << " (dt 0.02), " << e2 << " (0.01)");
  CHECK(e1 < 1e-5);  // measured 1.2e-6
  CHECK(e1 / e2 == Catch::Approx(4.0).margin(0.4));
  CHECK(b2.L == Vec<3>(0.3, 1.0, 0.2));  // the global angular momentum is not touched
  CHECK(std::abs(b2.orientation.norm() - 1) < 1e-14);
}

TEST_CASE("rigid body: 2D rotation is exact, inertia of spheres and disks", "[shapes][rigid]") {
  RigidBody<2> d;
  d.inertia << 0.5;
  d.L << 0.25;
  for (int k = 0; k < 1000; ++k) rotate_free(d, 1e-3);
  CHECK(d.orientation == Catch::Approx(0.5).epsilon(1e-12));
  CHECK(d.omega()(0) == 0.5);
  CHECK(principal_inertia<3>(2.0, Vec<3>::Constant(0.5)).isApprox(Rot<3>::Constant(0.2)));
  CHECK(principal_inertia<2>(2.0, Vec<2>::Constant(0.5))(0) == Catch::Approx(0.25));  // ½ m r²
  CHECK(measure<2>(Vec<2>(2, 0.5)) == Catch::Approx(3.14159265358979));
  CHECK(measure<3>(Vec<3>(1, 1, 1)) == Catch::Approx(4.18879020478639));
}

namespace {

/// Two bodies of density 1 with a frictionless linear normal spring k δ at the contact point:
/// the potential ½ k δ² (δ the overlap along the common normal) makes the force on q k δ n and
/// its torque (x^c − c^q) × k δ n (docs/shapes-details.md). Velocity Verlet with the rotor splitting.
template <int Dim>
struct Pair {
  RigidBody<Dim> body[2];
  Vec<Dim> A[2];
  double k = 1e4;
  Vec<Dim> warm = Vec<Dim>::Zero();
  double overlap = 0, max_overlap = 0;
  EllipsoidContact<Dim> last;  ///< the contact of the last force evaluation
  Vec<Dim> f[2];
  Rot<Dim> tau[2];

  Ellipsoid<Dim> shape(int i) const {
    Ellipsoid<Dim> e;
    e.centre = body[i].x;
    e.R = body[i].rotation();
    e.semi_axes = A[i];
    return e;
  }
  void forces() {
    for (int i = 0; i < 2; ++i) {
      f[i].setZero();
      tau[i].setZero();
    }
    overlap = 0;
    const auto c = ellipsoid_contact(shape(0), shape(1), warm);
    last = c;
    REQUIRE((c.touching() || c.status == ContactStatus::separated));
    if (!c.touching()) return;
    warm = c.n;
    overlap = c.overlap;
    max_overlap = std::max(max_overlap, overlap);
    f[1] = k * c.overlap * c.n;
    f[0] = -f[1];
    for (int i = 0; i < 2; ++i)
      tau[i] = rollkin::detail::vec_cross<double, Dim>(Vec<Dim>(c.x_c - body[i].x), f[i]);
  }
  void step(double dt) {
    for (int i = 0; i < 2; ++i) kick(body[i], f[i], tau[i], 0.5 * dt);
    for (auto& b : body) drift(b, dt);
    forces();
    for (int i = 0; i < 2; ++i) kick(body[i], f[i], tau[i], 0.5 * dt);
  }
  double energy() const {
    return body[0].kinetic_energy() + body[1].kinetic_energy() + 0.5 * k * overlap * overlap;
  }
  Vec<Dim> momentum() const { return body[0].mass * body[0].v + body[1].mass * body[1].v; }
  Rot<Dim> angular_momentum() const {
    return body[0].angular_momentum() + body[1].angular_momentum();
  }
};

template <int Dim>
Pair<Dim> colliding_pair() {
  Pair<Dim> s;
  s.A[0] = Vec<Dim>::Constant(0.5);
  s.A[1] = Vec<Dim>::Constant(0.4);
  s.A[0](0) = 1.0;  // aspect 2
  s.A[1](1) = 0.6;  // aspect 1.5
  for (int i = 0; i < 2; ++i) {
    s.body[i].mass = measure<Dim>(s.A[i]);
    s.body[i].inertia = principal_inertia<Dim>(s.body[i].mass, s.A[i]);
  }
  s.body[1].x(0) = 1.8;
  s.body[1].x(1) = 0.35;  // off-centre: the impact spins both
  s.body[0].v(0) = 0.5;
  s.body[1].v(0) = -0.5;
  if constexpr (Dim == 2) {
    s.body[0].orientation = 0.3;
    s.body[1].L << 0.05;
  } else {
    s.body[0].orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec<3>(1, 1, 2).normalized()));
    s.body[1].L = Vec<3>(0.02, -0.03, 0.05);
  }
  s.forces();
  return s;
}

/// Runs the collision to t = 1 (contact from t ≈ 0.15 to ≈ 0.25); the largest relative energy
/// error, and the momentum and angular-momentum drifts.
template <int Dim>
double collide(double dt, double* dp, double* dl, double* max_overlap, double* spin) {
  Pair<Dim> s = colliding_pair<Dim>();
  const double E0 = s.energy();
  const Vec<Dim> p0 = s.momentum();
  const Rot<Dim> l0 = s.angular_momentum();
  const double spin0 = s.body[0].L.norm();
  double worst = 0;
  for (int k = 0; k < static_cast<int>(std::lround(1.0 / dt)); ++k) {
    s.step(dt);
    worst = std::max(worst, std::abs(s.energy() / E0 - 1));
  }
  *dp = (s.momentum() - p0).norm();
  *dl = (s.angular_momentum() - l0).norm();
  *max_overlap = s.max_overlap;
  *spin = s.body[0].L.norm() - spin0;
  return worst;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG(
    "two ellipses / ellipsoids collide without friction or damping: energy O(dt^2), momenta exact",
    "[shapes][rigid][collision]", ((int Dim), Dim), 2, 3) {
  // The stiffness jumps from 0 to k where δ crosses 0, so the error's coefficient depends on
  // where in a step the contact starts: e/dt² scatters by up to ~2× between time steps, but
  // stays in one band over a 16-fold range of dt (an O(dt) term would grow it 16-fold).
  double dp, dl, overlap, spin, c_min = 1e300, c_max = 0, e_coarse = 0;
  for (const double dt : {4e-4, 1e-4, 2.5e-5}) {
    const double e = collide<Dim>(dt, &dp, &dl, &overlap, &spin);
    CAPTURE(dt, e, dp, dl, overlap, spin);
    if (dt == 4e-4) e_coarse = e;
    c_min = std::min(c_min, e / (dt * dt));
    c_max = std::max(c_max, e / (dt * dt));
    CHECK(overlap > 0.002);  // they did collide, with overlaps of a DEM's order (~0.5 % of a size)
    CHECK(spin > 0.01);      // and the off-centre impact spun p up
    CHECK(dp < 1e-13);       // momentum: equal and opposite forces
    CHECK(dl < 1e-12);       // angular momentum: both torques about the one contact point
  }
  CAPTURE(c_min, c_max);
  WARN("collision, energy error / dt^2 from " << c_min << " to " << c_max
                                              << "; at dt 4e-4: " << e_coarse);
  CHECK(e_coarse < 2e-3);
  CHECK(c_max / c_min < 2.5);
}

namespace {

/// Rotation vector of R1 R0ᵀ (the step's rotation, global axes).
template <int Dim>
Rot<Dim> step_rotation(const RigidBody<Dim>& b0, const RigidBody<Dim>& b1) {
  if constexpr (Dim == 2) {
    return Rot<2>::Constant(b1.orientation - b0.orientation);
  } else {
    const Eigen::AngleAxisd a(Mat<3>(b1.rotation() * b0.rotation().transpose()));
    return a.angle() * a.axis();
  }
}

/// The travel over each surface predicted at one end of a step, in that body's own frame.
template <int Dim>
void predicted_in_body(const RigidBody<Dim> (&b)[2], const EllipsoidContact<Dim>& c,
                       const rollkin::PairMotion<double, Dim>& m, bool overlap_form,
                       Vec<Dim> (&out)[2]) {
  const auto rc = rollkin::make_contact(b[0].x, b[1].x, c.x_c, c.n, c.K_p, c.K_q).value();
  Vec<Dim> dr[2];
  if (overlap_form) {
    const auto t = rollkin::overlap_travel(rc, m, c.overlap).value();
    dr[0] = t.dr_p;
    dr[1] = t.dr_q;
  } else {
    const auto t = rollkin::contact_travel(rc, m).value();
    const Mat<Dim> P = Mat<Dim>::Identity() - c.n * c.n.transpose();
    dr[0] = P * t.dr_p;
    dr[1] = P * t.dr_q;
  }
  for (int i = 0; i < 2; ++i) out[i] = b[i].rotation().transpose() * dr[i];
}

/// Over the collision: the solver's surface points' travel in each body's frame, step by step,
/// against the trapezoidal integral of the predicted travel (overlap form or touching form);
/// returns Σ|measured − predicted| / Σ|measured|.
template <int Dim>
double travel_mismatch(double dt, bool overlap_form) {
  Pair<Dim> s = colliding_pair<Dim>();
  double miss = 0, total = 0;
  for (int k = 0; k < static_cast<int>(std::lround(0.5 / dt)); ++k) {
    const EllipsoidContact<Dim> c0 = s.last;
    RigidBody<Dim> b0[2] = {s.body[0], s.body[1]};
    s.step(dt);
    const EllipsoidContact<Dim> c1 = s.last;
    if (!c0.touching() || !c1.touching()) continue;
    const rollkin::PairMotion<double, Dim> m{s.body[0].x - b0[0].x, s.body[1].x - b0[1].x,
                                             step_rotation(b0[0], s.body[0]),
                                             step_rotation(b0[1], s.body[1])};
    Vec<Dim> start[2], end[2];
    predicted_in_body(b0, c0, m, overlap_form, start);
    predicted_in_body(s.body, c1, m, overlap_form, end);
    const Vec<Dim>* x0[2] = {&c0.x_p, &c0.x_q};
    const Vec<Dim>* x1[2] = {&c1.x_p, &c1.x_q};
    for (int i = 0; i < 2; ++i) {
      const Vec<Dim> measured = s.body[i].rotation().transpose() * (*x1[i] - s.body[i].x) -
                                b0[i].rotation().transpose() * (*x0[i] - b0[i].x);
      miss += (measured - 0.5 * (start[i] + end[i])).norm();
      total += measured.norm();
    }
  }
  return miss / total;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG(
    "in a run: the contact point's travel over each body = the integral of the overlap travel",
    "[shapes][travel][collision]", ((int Dim), Dim), 2, 3) {
  const double o1 = travel_mismatch<Dim>(2e-4, true), o2 = travel_mismatch<Dim>(1e-4, true);
  const double t1 = travel_mismatch<Dim>(2e-4, false), t2 = travel_mismatch<Dim>(1e-4, false);
  CAPTURE(o1, o2, t1, t2);
  WARN("travel mismatch, overlap form: " << o1 << " (dt 2e-4), " << o2
                                         << " (1e-4); touching form: " << t1 << ", " << t2);
  CHECK(o2 < 1e-6);
  CHECK(o1 / o2 == Catch::Approx(4.0).margin(1.0));  // the trapezoidal integral: O(dt²)
  CHECK(t2 > 10 * o2);                               // the touching form keeps its O(δ/ρ) error
  CHECK(t1 / t2 == Catch::Approx(1.0).margin(0.1));
}

TEMPLATE_TEST_CASE_SIG("a rigidly rotated and shifted initial state gives the rotated run",
                       "[shapes][rigid][collision][objectivity]", ((int Dim), Dim), 2, 3) {
  const double angle = 0.7;
  Mat<Dim> Q = Mat<Dim>::Identity();
  if constexpr (Dim == 2) {
    Q << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  } else {
    Q = Eigen::AngleAxisd(angle, Vec<3>(2, -1, 3).normalized()).toRotationMatrix();
  }
  const Vec<Dim> shift = Vec<Dim>::Constant(3.25);
  Pair<Dim> a = colliding_pair<Dim>(), b = a;
  for (auto& body : b.body) {
    body.x = Q * body.x + shift;
    body.v = Q * body.v;
    if constexpr (Dim == 2) {
      body.orientation += angle;
    } else {
      body.orientation = Eigen::Quaterniond(Q) * body.orientation;
      body.L = Q * body.L;
    }
  }
  b.forces();
  const double dt = 1e-4;
  for (int k = 0; k < 5000; ++k) {
    a.step(dt);
    b.step(dt);
  }
  REQUIRE(a.max_overlap > 0.002);
  // to rounding: 5000 steps of O(1) positions, the worst seen is a few 1e-12
  double worst = 0;
  for (int i = 0; i < 2; ++i) {
    Rot<Dim> L_expected = a.body[i].L;  // 2D: a scalar about e3, unchanged
    if constexpr (Dim == 3) L_expected = Q * a.body[i].L;
    const double dev[4] = {(b.body[i].x - (Q * a.body[i].x + shift)).norm(),
                           (b.body[i].v - Q * a.body[i].v).norm(),
                           (b.body[i].rotation() - Q * a.body[i].rotation()).cwiseAbs().maxCoeff(),
                           (b.body[i].L - L_expected).norm()};
    for (const double d : dev) worst = std::max(worst, d);
  }
  WARN("rotated run, worst deviation of x, v, R, L after 5000 steps: " << worst);
  CHECK(worst < 1e-10);
}

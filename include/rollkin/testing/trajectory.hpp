#pragma once
/// @file testing/trajectory.hpp
/// @brief Objectivity over time: the trajectory checker for incremental contact laws
/// (docs/unit-checking.md, "Incremental laws"; docs/objectivity-audit.md). Framework neutral;
/// Catch2 and GoogleTest adapters in testing/catch2_trajectory.hpp and
/// testing/gtest_trajectory.hpp.
///
/// The instantaneous toolkit (testing.hpp) checks a measure f(contact, motion). A contact law
/// that stores a history (a tangential, rolling or twisting spring) is objective only if its
/// *update* is: the stored vector must turn with the contact. This checker drives a user's
/// model along seeded, exactly known contact trajectories (two spheres, a sphere on a plane,
/// two ellipsoids; sliding, rolling, twisting, mixed), once as seen by a first observer and
/// once as seen by a second one who superposes a time-varying rigid motion Q(t), c(t) (rotation
/// rates `observer_rate` times the contact's own, spin about n included). It compares the
/// second observer's forces and torques, turned back by Q(t)ᵀ, with the first's, at every step,
/// for a sequence of halved time steps over the same physical trajectory, and reports the worst
/// defect and where it occurred, how it grows with the number of steps and its order as dt → 0:
/// an exactly objective update shows rounding, an objective-in-the-limit one converges at its
/// order, a non-objective one stays O(1).
///
/// **The model** is any copyable type with
/// ```cpp
/// using Scalar = double;                 // the scalar of the contacts and motions it takes
/// static constexpr int Dim = 3;          // 2 or 3
/// struct State { ... };                  // its history
/// State start(const rollkin::Contact<Scalar, Dim>& c) const;         // at first contact
/// rollkin::check::ContactResponse<Scalar, Dim> step(State& s,     // one step: update s and
///     const rollkin::Contact<Scalar, Dim>& c,                        // return the force on q
///     const rollkin::PairMotion<Scalar, Dim>& dm, Scalar dt) const;  // and the torques
/// ```
/// `c` is the contact at the end of the step and `dm` the increment over it (translations
/// `x_{k+1} − x_k` of the reference points, rotations by the log map, theory §10), as a DEM code
/// has them after its position update. Keep whatever else the law needs (the previous normal,
/// lever arms, ...) in the State, as LAMMPS and the example driver do.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../contact.hpp"
#include "../curvature.hpp"
#include "../increments.hpp"
#include "../motion.hpp"
#include "../testing.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace check {

/// @brief What a contact model returns for one step: the force on q (from p) and the torques on
/// p and q about their reference points (2D: scalars about e3).
template <class Scalar, int Dim>
struct ContactResponse {
  Vec<Scalar, Dim> force = Vec<Scalar, Dim>::Zero();
  Rot<Scalar, Dim> torque_p = Rot<Scalar, Dim>::Zero();
  Rot<Scalar, Dim> torque_q = Rot<Scalar, Dim>::Zero();
};

/// @brief A rigid placement: a position and a rotation (for a body: its reference point and
/// orientation; for an observer: `x ↦ R x + x`).
template <int Dim>
struct Placement {
  Vec<double, Dim> x = Vec<double, Dim>::Zero();
  Mat<double, Dim> R = Mat<double, Dim>::Identity();
};

/// @brief The exact state of a touching pair at one instant (double precision, global axes):
/// the two bodies' placements, the contact point, the normal (out of p) and the curvatures.
template <int Dim>
struct ContactSample {
  Placement<Dim> p, q;
  Vec<double, Dim> x_c = Vec<double, Dim>::Zero();
  Vec<double, Dim> n = Vec<double, Dim>::Unit(0);
  Mat<double, Dim> K_p = Mat<double, Dim>::Zero(), K_q = Mat<double, Dim>::Zero();
};

/// @brief The bodies of a built-in trajectory (2D: disks, a disk on a straight edge, ellipses).
enum class TrajectoryShape { spheres, sphere_on_plane, ellipsoids };
/// @brief The motion of a built-in trajectory. `sliding`: q slides over p without rotating (the
/// normal turns; for unequal radii the contact point also rolls, theory §3.6); `rolling`: q rolls
/// over p without slip about a fixed axis (exact for spheres and the plane, nearly so for
/// ellipsoids); `twisting` (3D only): q spins about the fixed normal; `mixed`: both bodies
/// translate and rotate, the normal turns about two axes and the overlap varies.
enum class TrajectoryMotion { sliding, rolling, twisting, mixed };

inline const char* name(TrajectoryShape s) {
  switch (s) {
    case TrajectoryShape::spheres: return "spheres";
    case TrajectoryShape::sphere_on_plane: return "sphere on plane";
    case TrajectoryShape::ellipsoids: return "ellipsoids";
  }
  return "?";
}
inline const char* name(TrajectoryMotion m) {
  switch (m) {
    case TrajectoryMotion::sliding: return "sliding";
    case TrajectoryMotion::rolling: return "rolling";
    case TrajectoryMotion::twisting: return "twisting";
    case TrajectoryMotion::mixed: return "mixed";
  }
  return "?";
}

namespace detail {
/// Rotation by `angle` about the unit `axis` (2D: about e3; the axis is ignored).
template <int D>
Mat<double, D> rotation(const Vec<double, 3>& axis, double angle) {
  if constexpr (D == 2) {
    (void)axis;
    Mat<double, 2> R;
    R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    return R;
  } else {
    Mat<double, 3> E;
    E << 0, -axis(2), axis(1), axis(2), 0, -axis(0), -axis(1), axis(0), 0;
    return Mat<double, 3>::Identity() + std::sin(angle) * E + (1 - std::cos(angle)) * (E * E);
  }
}
inline Vec<double, 3> random_axis(Random& g) {
  for (;;) {
    const Vec<double, 3> v = g.vector<Vec<double, 3>>();
    if (v.norm() > 0.25) return v / v.norm();
  }
}
template <int D>
Vec<double, D> random_unit_vector(Random& g) {
  for (;;) {
    const Vec<double, D> v = g.vector<Vec<double, D>>();
    if (v.norm() > 0.25) return v / v.norm();
  }
}
/// The rotation vector of R1 R0ᵀ (2D: the angle).
template <int D>
Rot<double, D> rotation_step(const Mat<double, D>& R0, const Mat<double, D>& R1) {
  if constexpr (D == 2) {
    const Mat<double, 2> dR = R1 * R0.transpose();
    return Rot<double, 2>(std::atan2(dR(1, 0), dR(0, 0)));
  } else {
    return rotation_increment(R0, R1);
  }
}
/// Axis (3D) perpendicular to n, deterministic.
inline Vec<double, 3> perpendicular_axis(const Vec<double, 3>& n, Random& g) {
  const Vec<double, 3> a = random_axis(g);
  Vec<double, 3> t = a - a.dot(n) * n;
  if (t.norm() < 1e-3) t = n.unitOrthogonal();
  return t / t.norm();
}
template <int D>
Vec<double, 3> as3(const Vec<double, D>& v) {
  if constexpr (D == 2) return Vec<double, 3>(v(0), v(1), 0.0);
  else return v;
}
}  // namespace detail

/// @brief A seeded, smooth trajectory of two bodies in sustained contact, known exactly at every
/// time t in [0, duration] (the same continuous motion whatever the time step). Call it as
/// `sample(t)`.
template <int Dim>
class ContactTrajectory {
 public:
  ContactTrajectory(TrajectoryShape shape, TrajectoryMotion motion, std::uint64_t seed)
      : shape_(shape), motion_(motion) {
    if (Dim == 2 && motion == TrajectoryMotion::twisting)
      throw std::invalid_argument("rollkin::check::ContactTrajectory: no twisting in 2D");
    check::Random g(seed);
    using V = Vec<double, Dim>;
    x0_ = g.vector<V>();
    n0_ = detail::random_unit_vector<Dim>(g);
    Rp0_ = detail::rotation<Dim>(detail::random_axis(g), 3 * g.uniform());
    Rq0_ = detail::rotation<Dim>(detail::random_axis(g), 3 * g.uniform());
    rho_p_ = 1.0 + 0.2 * g.uniform();   // about 0.8 .. 1.2
    rho_q_ = 0.55 + 0.1 * g.uniform();  // about 0.45 .. 0.65: unequal radii
    Ap_ = V::Constant(1.0) + 0.3 * g.vector<V>();
    Aq_ = V::Constant(0.6) + 0.15 * g.vector<V>();
    delta0_ = 0.01 * (rho_p_ + rho_q_);
    g1_ = detail::perpendicular_axis(detail::as3<Dim>(n0_), g);
    g2_ = detail::random_axis(g);
    h1_ = detail::random_axis(g);
    h2_ = detail::random_axis(g);
    k1_ = detail::random_axis(g);
    k2_ = detail::random_axis(g);
    v_ = 0.3 * g.vector<V>();
    w_ = 0.1 * g.vector<V>();
    s_dir_ = detail::random_unit_vector<2>(g);
  }

  const char* shape_name() const { return check::name(shape_); }
  const char* motion_name() const { return check::name(motion_); }
  std::string name() const { return std::string(shape_name()) + ", " + motion_name(); }
  double duration() const { return 1.0; }

  /// The exact state at time t.
  ContactSample<Dim> operator()(double t) const {
    using V = Vec<double, Dim>;
    using M = Mat<double, Dim>;
    const bool mixed = motion_ == TrajectoryMotion::mixed;
    ContactSample<Dim> s;
    // body p
    s.p.x = x0_;
    s.p.R = Rp0_;
    if (mixed) {
      s.p.x += v_ * t + w_ * std::sin(2 * t);
      s.p.R = detail::rotation<Dim>(h1_, 0.7 * t) * detail::rotation<Dim>(h2_, 0.4 * std::sin(1.5 * t)) * Rp0_;
    }
    const double delta = delta0_ * (mixed ? 1 + 0.3 * std::sin(2 * t) : 1.0);
    // the normal's rotation angle about g1 (the rolling axis) and its extra turn
    double gam1 = 0, gam2 = 0;
    if (motion_ == TrajectoryMotion::sliding) {
      gam1 = t;
      gam2 = 0.3 * std::sin(2 * t);
    } else if (motion_ == TrajectoryMotion::rolling) {
      gam1 = t;
    } else if (mixed) {
      gam1 = 0.8 * t + 0.2 * std::sin(3 * t);
      gam2 = 0.5 * std::sin(2 * t);
    }
    const M N = detail::rotation<Dim>(g1_, gam1) * detail::rotation<Dim>(g2_, gam2);
    // body q's orientation (the rolling rate is set below, once the lever length is known)
    M Rq_extra = M::Identity();
    if (mixed)
      Rq_extra = detail::rotation<Dim>(k1_, 0.9 * t) * detail::rotation<Dim>(k2_, 0.5 * std::sin(2.5 * t));
    if (motion_ == TrajectoryMotion::twisting) Rq_extra = detail::rotation<Dim>(detail::as3<Dim>(n0_), 1.2 * t);

    if (shape_ == TrajectoryShape::sphere_on_plane) {
      // p is the plane z_body = 0 (its reference point on the surface); n = R_p e_n (body normal)
      const V nb = Rp0_.transpose() * n0_;  // body-frame normal, so that n(0) = n0 when p is at rest
      s.n = s.p.R * nb;
      // contact point on the plane, in p's frame: a path in the plane of nb
      const V e1 = plane_direction(nb);
      double arc = 0;
      if (motion_ == TrajectoryMotion::sliding) arc = t + 0.2 * std::sin(2 * t);
      if (motion_ == TrajectoryMotion::rolling) arc = t;
      if (mixed) arc = 0.6 * t + 0.2 * std::sin(3 * t);
      const V sp = arc * e1;
      const double aq = rho_q_ - delta / 2;
      M Rq = Rq_extra * Rq0_;
      if (motion_ == TrajectoryMotion::rolling) {
        // no slip on the resting plane: omega_q = n × v_q / a_q about the fixed axis n × e1
        const Vec<double, 3> axis = detail::as3<Dim>(s.n).cross(detail::as3<Dim>(V(s.p.R * e1)));
        Rq = detail::rotation<Dim>(axis, arc / aq) * Rq0_;
      }
      s.q.R = Rq;
      const V surf = s.p.x + s.p.R * sp;
      s.q.x = surf + (rho_q_ - delta) * s.n;
      s.x_c = surf - delta / 2 * s.n;
      s.K_p = M::Zero();
      s.K_q = sphere_curvature(rho_q_, s.n);
      return s;
    }
    s.n = N * n0_;
    if (shape_ == TrajectoryShape::spheres) {
      const double L = rho_p_ + rho_q_ - delta, aq = rho_q_ - delta / 2;
      s.q.R = Rq_extra * Rq0_;
      if (motion_ == TrajectoryMotion::rolling) s.q.R = detail::rotation<Dim>(g1_, gam1 * L / aq) * Rq0_;
      s.q.x = s.p.x + L * s.n;
      s.x_c = s.p.x + (rho_p_ - delta / 2) * s.n;
      s.K_p = sphere_curvature(rho_p_, s.n);
      s.K_q = sphere_curvature(rho_q_, s.n);
      return s;
    }
    // ellipsoids: the points of p and q whose outward normals are n and -n
    const double rp = Ap_.mean(), rq = Aq_.mean();
    s.q.R = Rq_extra * Rq0_;
    if (motion_ == TrajectoryMotion::rolling) s.q.R = detail::rotation<Dim>(g1_, gam1 * (rp + rq) / rq) * Rq0_;
    const auto sp = ellipsoid_at_normal(Ap_, s.p.R, s.n).value();
    const auto sq = ellipsoid_at_normal(Aq_, s.q.R, V(-s.n)).value();
    s.q.x = s.p.x + sp.point - delta * s.n - sq.point;
    s.x_c = s.p.x + sp.point - delta / 2 * s.n;
    s.K_p = sp.K;
    s.K_q = sq.K;
    return s;
  }

 private:
  Vec<double, Dim> plane_direction(const Vec<double, Dim>& nb) const {
    if constexpr (Dim == 2) {
      (void)nb;
      return Vec<double, 2>(-nb(1), nb(0));
    } else {
      const Vec<double, 3> a = Vec<double, 3>(s_dir_(0), s_dir_(1), 0.5);
      const Vec<double, 3> t = a - a.dot(nb) * nb;
      return t / t.norm();
    }
  }

  TrajectoryShape shape_;
  TrajectoryMotion motion_;
  Vec<double, Dim> x0_, n0_, Ap_, Aq_, v_, w_;
  Mat<double, Dim> Rp0_, Rq0_;
  Vec<double, 3> g1_, g2_, h1_, h2_, k1_, k2_;
  Vec<double, 2> s_dir_;
  double rho_p_ = 1, rho_q_ = 0.5, delta0_ = 0.015;
};

/// @brief A seeded superposed observer motion: `Q(t) = R(b1, ψ1(t)) R(b2, ψ2(t))`, with b1 the
/// trajectory's initial normal (a spin about n) and b2 a random axis, rates up to `rate`
/// (ψ1' = rate(0.6 + 0.4 cos 3t), ψ2' = 0.8 rate cos 2t), and a translation `c(t)` of size
/// `length` (0.5 t + 0.3 sin 2t along random axes). Call it as `observer(t)`.
template <int Dim>
class ObserverMotion {
 public:
  ObserverMotion(double rate, const Vec<double, Dim>& n0, double length, std::uint64_t seed)
      : rate_(rate), length_(length) {
    check::Random g(seed ^ 0x5DEECE66Dull);
    b1_ = detail::as3<Dim>(n0);
    b2_ = detail::random_axis(g);
    c1_ = g.vector<Vec<double, Dim>>();
    c2_ = g.vector<Vec<double, Dim>>();
  }
  Placement<Dim> operator()(double t) const {
    Placement<Dim> o;
    const double psi1 = rate_ * (0.6 * t + 0.4 / 3 * std::sin(3 * t));
    const double psi2 = 0.4 * rate_ * std::sin(2 * t);
    o.R = detail::rotation<Dim>(b1_, psi1) * detail::rotation<Dim>(b2_, psi2);
    o.x = length_ * (0.5 * t * c1_ + 0.3 * std::sin(2 * t) * c2_);
    return o;
  }

 private:
  double rate_, length_;
  Vec<double, 3> b1_, b2_;
  Vec<double, Dim> c1_, c2_;
};

/// @brief The same instant seen by an observer who moves the scene by `o`: every point
/// `x ↦ o.R x + o.x`, every orientation and direction turned by o.R, `K ↦ o.R K o.Rᵀ`.
template <int Dim>
ContactSample<Dim> observed(const Placement<Dim>& o, const ContactSample<Dim>& s) {
  ContactSample<Dim> r;
  r.p.x = o.R * s.p.x + o.x;
  r.q.x = o.R * s.q.x + o.x;
  r.p.R = o.R * s.p.R;
  r.q.R = o.R * s.q.R;
  r.x_c = o.R * s.x_c + o.x;
  r.n = o.R * s.n;
  r.K_p = o.R * s.K_p * o.R.transpose();
  r.K_q = o.R * s.K_q * o.R.transpose();
  return r;
}

/// @brief The contact of a sample, in Scalar S (checked: throws `rollkin::Error` if invalid).
template <class S, int D>
Contact<S, D> sample_contact(const ContactSample<D>& s) {
  return make_contact(s.p.x.template cast<S>(), s.q.x.template cast<S>(), s.x_c.template cast<S>(),
                      s.n.template cast<S>(), s.K_p.template cast<S>(), s.K_q.template cast<S>())
      .value();
}
/// @brief The finite motion between two samples: `x_{k+1} − x_k` and the log map of
/// `R_{k+1} R_kᵀ` for each body (theory §10).
template <class S, int D>
PairMotion<S, D> sample_motion(const ContactSample<D>& a, const ContactSample<D>& b) {
  PairMotion<S, D> m;
  m.du_p = (b.p.x - a.p.x).template cast<S>();
  m.du_q = (b.q.x - a.q.x).template cast<S>();
  m.dth_p = detail::rotation_step<D>(a.p.R, b.p.R).template cast<S>();
  m.dth_q = detail::rotation_step<D>(a.q.R, b.q.R).template cast<S>();
  return m;
}

/// @brief The verdict of a trajectory check.
enum class ObjectivityVerdict {
  exact,            ///< defect of rounding size at every time step
  in_the_limit,     ///< the defect converges to zero as dt → 0 (at the reported order)
  not_objective,    ///< the defect does not converge: O(1) for any dt
};
inline const char* name(ObjectivityVerdict v) {
  switch (v) {
    case ObjectivityVerdict::exact: return "exactly objective";
    case ObjectivityVerdict::in_the_limit: return "objective in the limit";
    case ObjectivityVerdict::not_objective: return "NOT objective";
  }
  return "?";
}

/// @brief Options of the trajectory checker.
struct TrajectoryOptions {
  int steps = 100;             ///< steps over the trajectory at the coarsest time step
  int halvings = 3;            ///< the time step is halved this many times (≥ 3 fits an order)
  double observer_rate = 3;    ///< the observer's rotation rate / the contact's own (seeded)
  std::uint64_t seed = 20261212;  ///< trajectories and observers (never from time)
  double tolerance = 0;        ///< "exact" threshold on the relative defect (0: 1e6 ε of Scalar)
  double min_order = 0.5;      ///< "in the limit" needs a fitted order at least this
  bool require_exact = false;  ///< `ok` needs `exact` (else `in_the_limit` is enough)
  /// Which built-in trajectories (all, by default; twisting is skipped in 2D).
  std::vector<TrajectoryShape> shapes = {TrajectoryShape::spheres, TrajectoryShape::sphere_on_plane,
                                         TrajectoryShape::ellipsoids};
  std::vector<TrajectoryMotion> motions = {TrajectoryMotion::sliding, TrajectoryMotion::rolling,
                                           TrajectoryMotion::twisting, TrajectoryMotion::mixed};
};

/// @brief The outcome on one trajectory.
struct TrajectoryResult {
  std::string trajectory;           ///< e.g. "spheres, sliding"
  std::vector<double> dt;           ///< the time steps, coarsest first
  std::vector<double> defect;       ///< max relative defect over the trajectory, per time step
  /// Least-squares slope of log defect against log dt (rounding noise when `exact`: not reported
  /// by `message()` then).
  double order = 0;
  ObjectivityVerdict verdict = ObjectivityVerdict::exact;
  // where the worst defect occurred, at the coarsest time step
  int worst_step = 0;               ///< step index (1 = first step)
  double worst_time = 0;
  std::string worst_output;         ///< "force", "torque_p" or "torque_q"
  /// Growth at the coarsest time step: the running maximum of the relative defect after
  /// `growth_steps[i]` steps (N/16, N/8, N/4, N/2, N) and its fitted power of the step count.
  std::vector<int> growth_steps;
  std::vector<double> growth;
  double growth_exponent = 0;
  std::vector<double> per_step;     ///< relative defect after each step (coarsest time step)
  double scale = 0;                 ///< the force scale F the defects are relative to (coarsest dt)
};

/// @brief The outcome over all trajectories (`trajectory_check`).
struct TrajectoryReport {
  bool ok = true;
  ObjectivityVerdict verdict = ObjectivityVerdict::exact;  ///< the worst over the trajectories
  double worst_defect = 0;          ///< the largest relative defect (coarsest time step)
  double order = 0;                 ///< the smallest fitted order over the non-exact trajectories (0 if none)
  double tolerance = 0;
  std::vector<TrajectoryResult> results;
  /// The result with the largest defect at the coarsest time step.
  const TrajectoryResult& worst() const {
    std::size_t k = 0;
    for (std::size_t i = 1; i < results.size(); ++i)
      if (results[i].defect.front() > results[k].defect.front()) k = i;
    return results.at(k);
  }
  explicit operator bool() const { return ok; }
  /// The verdict and, per trajectory, the defect at every dt; where it is above rounding (the
  /// verdict is not `exact`) also its fitted order in dt and its growth over the coarsest run
  /// (the running maximum after N/16 and after N steps, and their ratio). An exact trajectory
  /// has no order to report: its defects are rounding.
  std::string message() const {
    std::ostringstream os;
    os.precision(3);
    os << name(verdict) << " over time: worst relative defect " << worst_defect;
    if (verdict == ObjectivityVerdict::exact)
      os << ", at rounding on every trajectory and time step";
    else
      os << ", lowest order in dt " << order;
    os << " (" << (ok ? "ok" : "FAILED") << ", tolerance " << tolerance << ")";
    for (const auto& r : results) {
      os << "\n  " << r.trajectory << ": " << name(r.verdict) << ", defect";
      for (std::size_t i = 0; i < r.defect.size(); ++i) os << (i ? " | " : " ") << r.defect[i];
      os << " at dt";
      for (std::size_t i = 0; i < r.dt.size(); ++i) os << (i ? " | " : " ") << r.dt[i];
      if (r.verdict == ObjectivityVerdict::exact) {
        os << "; at rounding (no order)";
        continue;
      }
      os << "; order " << r.order << "; worst at step " << r.worst_step << " (t = " << r.worst_time
         << ", " << r.worst_output << ")";
      if (r.growth.size() >= 2 && r.growth.front() > 0)
        os << "; growth " << r.growth.front() << " after " << r.growth_steps.front() << " steps to "
           << r.growth.back() << " after " << r.growth_steps.back() << " (x"
           << r.growth.back() / r.growth.front() << ", exponent " << r.growth_exponent << ")";
    }
    return os.str();
  }
  /// Prints `message()` (Catch2 shows it as the expansion of a failed
  /// `ROLLKIN_CHECK_OBJECTIVE_OVER_TIME`).
  friend std::ostream& operator<<(std::ostream& os, const TrajectoryReport& r) { return os << r.message(); }
};

/// @brief The default "exact" threshold of the trajectory checker: 1e6 ε (2.2e-10 in double;
/// in float, 0.12: only O(1) failures can be told apart).
template <class Scalar>
double default_trajectory_tolerance() {
  return 1e6 * static_cast<double>(Tolerance<Scalar>::epsilon());
}

namespace detail {
inline double fit_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2) return 0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0;
}
template <class S, int D>
Rot<S, D> rotate_back(const Mat<double, D>& R, const Rot<S, D>& t) {
  if constexpr (D == 2) {
    (void)R;
    return t;
  } else {
    return (R.transpose().template cast<S>() * t).eval();
  }
}
}  // namespace detail

namespace detail {
inline void classify(TrajectoryResult& res, double tol, double min_order) {
  const double mx = *std::max_element(res.defect.begin(), res.defect.end());
  if (mx <= tol)
    res.verdict = ObjectivityVerdict::exact;
  else if (res.order >= min_order && res.defect.back() < res.defect.front())
    res.verdict = ObjectivityVerdict::in_the_limit;
  else
    res.verdict = ObjectivityVerdict::not_objective;
}
/// Measures a result against a larger force scale (the defects are relative to res.scale).
inline void rescale(TrajectoryResult& res, double scale) {
  if (!(scale > res.scale)) return;
  const double f = res.scale / scale;
  for (std::vector<double>* v : {&res.defect, &res.growth, &res.per_step})
    for (double& x : *v) x *= f;
  res.scale = scale;
}
}  // namespace detail

/// @brief Runs `model` over one trajectory (any callable `t ↦ ContactSample<Dim>` on
/// [0, duration]) as seen by the first observer and by the second (`observer`: any callable
/// `t ↦ Placement<Dim>`), for `steps`, 2 `steps`, … 2^halvings `steps` steps, and compares the
/// forces and torques. The relative defect of a step is the largest of `‖Q_kᵀ f'_k − f_k‖∞ / F`,
/// `‖Q_kᵀ τ^p'_k − τ^p_k‖∞ / (ℓ₀ F)` and the same for τ^q, with one scale for the run,
/// `F = max_j max(‖f_j‖∞, ‖τ^p_j‖∞/ℓ₀, ‖τ^q_j‖∞/ℓ₀)` (first observer at the coarsest time
/// step, used for every time step; ℓ₀ the initial branch length), so that an output that vanishes in exact arithmetic is not measured against its own
/// rounding.
template <class Model, class Trajectory, class Observer>
TrajectoryResult trajectory_defect(const Model& model, const Trajectory& trajectory,
                                   const Observer& observer, double duration,
                                   const TrajectoryOptions& options = {}, std::string label = "custom") {
  using S = typename Model::Scalar;
  constexpr int D = Model::Dim;
  TrajectoryResult res;
  res.trajectory = std::move(label);
  const double tol = options.tolerance > 0 ? options.tolerance : default_trajectory_tolerance<S>();
  if (options.steps < 1 || options.halvings < 0)
    throw std::invalid_argument("rollkin::check: steps must be >= 1 and halvings >= 0");
  const double ell0 = (trajectory(0.0).q.x - trajectory(0.0).p.x).norm();
  std::vector<double> logdt, logdef;
  for (int level = 0; level <= options.halvings; ++level) {
    const int n = options.steps << level;
    const double dt = duration / n;
    Model m1 = model, m2 = model;
    ContactSample<D> a1 = trajectory(0.0);
    ContactSample<D> a2 = observed<D>(observer(0.0), a1);
    auto s1 = m1.start(sample_contact<S, D>(a1));
    auto s2 = m2.start(sample_contact<S, D>(a2));
    std::vector<ContactResponse<S, D>> r1(static_cast<std::size_t>(n)), r2(static_cast<std::size_t>(n));
    std::vector<Mat<double, D>> Q(static_cast<std::size_t>(n));
    for (int k = 1; k <= n; ++k) {
      const double t = k * dt;
      const ContactSample<D> b1 = trajectory(t);
      const Placement<D> o = observer(t);
      const ContactSample<D> b2 = observed<D>(o, b1);
      const auto i = static_cast<std::size_t>(k - 1);
      r1[i] = m1.step(s1, sample_contact<S, D>(b1), sample_motion<S, D>(a1, b1), S(dt));
      r2[i] = m2.step(s2, sample_contact<S, D>(b2), sample_motion<S, D>(a2, b2), S(dt));
      Q[i] = o.R;
      a1 = b1;
      a2 = b2;
    }
    // one scale, in force units, for the three outputs: max_j max(‖f_j‖, ‖τ^p_j‖/ℓ₀, ‖τ^q_j‖/ℓ₀)
    double fscale = 0;
    for (const auto& r : r1)
      fscale = std::max({fscale, check::detail::inf_norm(check::flatten(r.force)),
                         check::detail::inf_norm(check::flatten(r.torque_p)) / ell0,
                         check::detail::inf_norm(check::flatten(r.torque_q)) / ell0});
    if (!(fscale > 0)) fscale = 1.0;
    // the same scale at every time step (the coarsest one's), so that the defects of the
    // halved steps are comparable
    if (level == 0) res.scale = fscale;
    fscale = res.scale;
    const double tpscale = ell0 * fscale, tqscale = ell0 * fscale;
    double worst = 0, running = 0;
    if (level == 0) {
      res.per_step.assign(static_cast<std::size_t>(n), 0.0);
      res.growth.clear();
      res.growth_steps.clear();
    }
    for (int k = 1; k <= n; ++k) {
      const auto i = static_cast<std::size_t>(k - 1);
      const Vec<S, D> fb = (Q[i].transpose().template cast<S>() * r2[i].force).eval();
      const double ef = check::detail::inf_norm(check::flatten(Vec<S, D>(fb - r1[i].force))) / fscale;
      const double ep = check::detail::inf_norm(check::flatten(
                            Rot<S, D>(detail::rotate_back<S, D>(Q[i], r2[i].torque_p) - r1[i].torque_p))) /
                        tpscale;
      const double eq = check::detail::inf_norm(check::flatten(
                            Rot<S, D>(detail::rotate_back<S, D>(Q[i], r2[i].torque_q) - r1[i].torque_q))) /
                        tqscale;
      double e = std::max({ef, ep, eq});
      if (!std::isfinite(e)) e = std::numeric_limits<double>::infinity();
      if (level == 0) {
        res.per_step[i] = e;
        if (e > worst || k == 1) {
          res.worst_step = k;
          res.worst_time = k * dt;
          res.worst_output = e == ef ? "force" : (e == ep ? "torque_p" : "torque_q");
        }
        running = std::max(running, e);
        for (int div : {16, 8, 4, 2, 1})
          if (k == std::max(1, n / div) && (res.growth_steps.empty() || res.growth_steps.back() != k)) {
            res.growth_steps.push_back(k);
            res.growth.push_back(running);
          }
      }
      worst = std::max(worst, e);
    }
    res.dt.push_back(dt);
    res.defect.push_back(worst);
    logdt.push_back(std::log(dt));
    logdef.push_back(std::log(std::max(worst, 1e-300)));
  }
  res.order = detail::fit_slope(logdt, logdef);
  {
    std::vector<double> lk, lg;
    for (std::size_t i = 0; i < res.growth.size(); ++i)
      if (res.growth[i] > 0) {
        lk.push_back(std::log(static_cast<double>(res.growth_steps[i])));
        lg.push_back(std::log(res.growth[i]));
      }
    res.growth_exponent = detail::fit_slope(lk, lg);
  }
  detail::classify(res, tol, options.min_order);
  return res;
}

/// @brief The trajectory check of a contact model over the built-in trajectories (every shape
/// × motion of `options`; 3D twisting only) with seeded observers (see the file comment). The
/// defects of every trajectory are measured against one scale, the largest force scale F of
/// `trajectory_defect` over all the trajectories (so that a response that vanishes in exact
/// arithmetic, such as a tangential spring on a pure twist, is not compared with its own
/// rounding). The report's `ok` is true when every trajectory is `exact` (`require_exact`) or at least
/// `in_the_limit`.
template <class Model>
TrajectoryReport trajectory_check(const Model& model, const TrajectoryOptions& options = {}) {
  using S = typename Model::Scalar;
  constexpr int D = Model::Dim;
  TrajectoryReport rep;
  rep.tolerance = options.tolerance > 0 ? options.tolerance : default_trajectory_tolerance<S>();
  rep.order = std::numeric_limits<double>::infinity();
  std::uint64_t k = 0;
  for (TrajectoryShape sh : options.shapes)
    for (TrajectoryMotion mo : options.motions) {
      if (D == 2 && mo == TrajectoryMotion::twisting) continue;
      ++k;
      const ContactTrajectory<D> traj(sh, mo, options.seed + 7919 * k);
      const ContactSample<D> s0 = traj(0.0);
      // the contact's own rotation rate: the fastest turn of n or of either body, sampled
      double own = 0;
      const int probes = 64;
      for (int j = 0; j < probes; ++j) {
        const double h = traj.duration() / probes;
        const ContactSample<D> a = traj(j * h), b = traj((j + 1) * h);
        const double nturn = std::acos(std::clamp(a.n.dot(b.n), -1.0, 1.0));
        const double rp = check::detail::inf_norm(check::flatten(detail::rotation_step<D>(a.p.R, b.p.R)));
        const double rq = check::detail::inf_norm(check::flatten(detail::rotation_step<D>(a.q.R, b.q.R)));
        own = std::max({own, nturn / h, rp / h, rq / h});
      }
      own = std::max(own, 1.0 / traj.duration());  // sliding on a resting plane turns nothing
      const double ell = (s0.q.x - s0.p.x).norm();
      const ObserverMotion<D> obs(options.observer_rate * own, s0.n, ell, options.seed + 104729 * k);
      rep.results.push_back(trajectory_defect(model, traj, obs, traj.duration(), options, traj.name()));
    }
  if (rep.results.empty()) throw std::invalid_argument("rollkin::check::trajectory_check: no trajectory");
  // One scale for the whole check: every trajectory's defect is measured against the model's
  // largest response F over all of them (the trajectories share duration and rates), so that a
  // response that vanishes in exact arithmetic on one trajectory (a tangential spring while the
  // bodies roll without slip or only twist) is not compared with its own rounding.
  double big = 0;
  for (const auto& r : rep.results) big = std::max(big, r.scale);
  for (auto& r : rep.results) {
    detail::rescale(r, big);
    detail::classify(r, rep.tolerance, options.min_order);
  }
  for (const auto& r : rep.results) {
    rep.worst_defect = std::max(rep.worst_defect, r.defect.front());
    if (r.verdict != ObjectivityVerdict::exact) rep.order = std::min(rep.order, r.order);
    if (static_cast<int>(r.verdict) > static_cast<int>(rep.verdict)) rep.verdict = r.verdict;
  }
  if (!std::isfinite(rep.order)) rep.order = 0;  // every trajectory exact: no order to fit
  rep.ok = options.require_exact ? rep.verdict == ObjectivityVerdict::exact
                                 : rep.verdict != ObjectivityVerdict::not_objective;
  return rep;
}

}  // namespace check
ROLLKIN_END_NAMESPACE

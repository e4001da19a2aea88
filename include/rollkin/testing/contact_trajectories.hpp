#pragma once
/// @file testing/contact_trajectories.hpp
/// @brief The exactly known contact trajectories and superposed observers of the trajectory
/// checker (testing/trajectory.hpp): two spheres, a sphere on a plane and two ellipsoids
/// (2D: disks, a disk on an edge, ellipses) sliding, rolling, twisting or in mixed motion,
/// sampled at any time t (`ContactTrajectory`), a seeded observer motion Q(t), c(t)
/// (`ObserverMotion`), a sample as the observer sees it (`observed`), and the `Contact` and
/// finite `PairMotion` a DEM code would have between two samples (theory §10).

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "../contact.hpp"
#include "../curvature.hpp"
#include "../increments.hpp"
#include "../motion.hpp"
#include "../testing.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace check {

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

}  // namespace check
ROLLKIN_END_NAMESPACE

#pragma once
// Shared support of the typed unit tests: aliases, seeded random geometries and motions,
// tolerance helpers. Everything is in an anonymous namespace (internal linkage in each test TU).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include <cmath>

#include "support/catch.hpp"
#include "support/configs.hpp"

namespace {
namespace rk = rollkin;
using Rng = rk::check::Random;

template <class S, int D>
using V = rk::Vec<S, D>;
template <class S, int D>
using Mt = rk::Mat<S, D>;
template <class S, int D>
using Rt = rk::Rot<S, D>;
template <int D>
using Vd = Eigen::Matrix<double, D, 1>;
template <int D>
using Md = Eigen::Matrix<double, D, D>;
template <int D>
using Rd = Eigen::Matrix<double, rk::rot_dim(D), 1>;

/// Relative tolerance of identities for O(1) inputs: 1000 ε of S (rollkin's default).
template <class S>
double tol() {
  return rk::check::default_tolerance<S>();
}

/// In-plane vector (x, y) (z = 0 in 3D).
template <class S, int D>
V<S, D> vxy(double x, double y) {
  V<S, D> v = V<S, D>::Zero();
  v(0) = S(x);
  v(1) = S(y);
  return v;
}
/// Rotation w about e3 (2D: the scalar; 3D: (0, 0, w)).
template <class S, int D>
Rt<S, D> rz(double w) {
  Rt<S, D> r = Rt<S, D>::Zero();
  r(rk::rot_dim(D) - 1) = S(w);
  return r;
}

template <int D>
Vd<D> random_unit(Rng& g) {
  for (;;) {
    const Vd<D> v = g.vector<Vd<D>>();
    if (v.norm() > 0.25) return v / v.norm();
  }
}

template <int D>
Md<D> random_rotation(Rng& g) {
  if constexpr (D == 2) {
    const double a = 3.141592653589793 * g.uniform();
    Md<2> R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return R;
  } else {
    const Eigen::Vector4d v = random_unit<4>(g);
    return Eigen::Quaterniond(v(0), v(1), v(2), v(3)).toRotationMatrix();
  }
}

enum class Shape { spheres, ellipsoids };

/// Two convex bodies touching at a random contact point with a random normal n (outward from p):
/// spheres of unequal radii in [0.5, 2] or ellipsoids (rollkin::ellipsoid_at_normal) with
/// semi-axes in [0.5, 2] and random orientation; reference points at the centres moved by up
/// to `offset` in each coordinate (off-centre reference points). Built in double, cast to S.
template <class S, int D>
rk::Contact<S, D> random_contact(Rng& g, Shape shape, double offset) {
  const Vd<D> n = random_unit<D>(g);
  const Vd<D> xc = g.vector<Vd<D>>();
  Vd<D> xp, xq;
  Md<D> Kp, Kq;
  if (shape == Shape::spheres) {
    const double rp = 1.25 + 0.75 * g.uniform(), rq = 1.25 + 0.75 * g.uniform();
    xp = xc - rp * n;
    xq = xc + rq * n;
    Kp = rk::sphere_curvature(rp, n);
    Kq = rk::sphere_curvature(rq, n);
  } else {
    const Vd<D> Ap = (Vd<D>::Constant(1.25) + 0.75 * g.vector<Vd<D>>()).eval();
    const Vd<D> Aq = (Vd<D>::Constant(1.25) + 0.75 * g.vector<Vd<D>>()).eval();
    const Md<D> Rp = random_rotation<D>(g), Rq = random_rotation<D>(g);
    const auto sp = rk::ellipsoid_at_normal(Ap, Rp, n).value();
    const auto sq = rk::ellipsoid_at_normal(Aq, Rq, Vd<D>(-n)).value();
    xp = xc - sp.point;
    xq = xc - sq.point;
    Kp = sp.K;
    Kq = sq.K;
  }
  xp += offset * g.vector<Vd<D>>();
  xq += offset * g.vector<Vd<D>>();
  return rk::make_contact(xp.template cast<S>(), xq.template cast<S>(), xc.template cast<S>(),
                          n.template cast<S>(), Kp.template cast<S>(), Kq.template cast<S>())
      .value();
}

template <class S, int D>
rk::PairMotion<S, D> random_motion(Rng& g, double scale = 1.0) {
  using Vm = Eigen::Matrix<double, rk::motion_dim(D), 1>;
  const Vm v = scale * g.vector<Vm>();
  return rk::PairMotion<S, D>::from_vector(v.template cast<S>());
}

// ---- independent double-precision reference formulas (written from docs/theory.md, not the
// library)
inline Eigen::Vector2d perp2(const Eigen::Vector2d& a) { return Eigen::Vector2d(-a(1), a(0)); }
/// rotation × vector: 3D w × r, 2D w e3 × r.
inline Eigen::Vector3d rxv(const Eigen::Vector3d& w, const Eigen::Vector3d& r) { return w.cross(r); }
inline Eigen::Vector2d rxv(const Eigen::Matrix<double, 1, 1>& w, const Eigen::Vector2d& r) {
  return w(0) * perp2(r);
}

template <int D>
struct RefContact {
  Vd<D> xp, xq, xc, n;
  Md<D> Kp, Kq;
  Vd<D> rp() const { return xc - xp; }
  Vd<D> rq() const { return xc - xq; }
  Vd<D> l() const { return xq - xp; }
  Md<D> P() const { return Md<D>::Identity() - n * n.transpose(); }
};
template <int D>
struct RefMotion {
  Vd<D> dup, duq;
  Rd<D> dtp, dtq;
};
template <class S, int D>
RefContact<D> ref(const rk::Contact<S, D>& c) {
  return {c.x_p().template cast<double>(), c.x_q().template cast<double>(),
          c.x_c().template cast<double>(), c.n().template cast<double>(),
          c.K_p().template cast<double>(), c.K_q().template cast<double>()};
}
template <class S, int D>
RefMotion<D> ref(const rk::PairMotion<S, D>& m) {
  return {m.du_p.template cast<double>(), m.du_q.template cast<double>(),
          m.dth_p.template cast<double>(), m.dth_q.template cast<double>()};
}
/// eq. (1), raw form.
template <int D>
Vd<D> ref_def(const RefContact<D>& c, const RefMotion<D>& m) {
  return (m.duq - m.dup) + (rxv(m.dtq, c.rq()) - rxv(m.dtp, c.rp()));
}
/// (K^p + K^q)⁺ on the tangent plane, from an explicit tangent basis (independent of the library).
template <int D>
Md<D> ref_Ainv(const RefContact<D>& c) {
  const Md<D> A = c.Kp + c.Kq;
  if constexpr (D == 2) {
    const Vd<2> t = perp2(c.n);
    return t * t.transpose() / t.dot(A * t);
  } else {
    Eigen::Vector3d a = std::abs(c.n(0)) < 0.5 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d t1 = (a - a.dot(c.n) * c.n).normalized(), t2 = c.n.cross(t1);
    Eigen::Matrix<double, 3, 2> T;
    T << t1, t2;
    const Eigen::Matrix2d A2 = T.transpose() * A * T;
    return T * A2.inverse() * T.transpose();
  }
}
/// eq. (11).
template <int D>
Vd<D> ref_type3(const RefContact<D>& c, const RefMotion<D>& m) {
  const Vd<D> d = c.P() * ref_def(c, m);
  const Vd<D> wxn = rxv(Rd<D>(m.dtq - m.dtp), c.n);
  return -ref_Ainv(c) * (wxn + 0.5 * (c.Kp - c.Kq) * d);
}

/// CHECK that two values are near: H4_CHECK_NEAR(a, b, rel, abs) with relative tolerance rel
/// and absolute tolerance abs (rollkin::check::near; variadic because of template commas).
#define H4_CHECK_NEAR(...)                                          \
  do {                                                              \
    const auto h4_near_ = rollkin::check::near(__VA_ARGS__);      \
    INFO(h4_near_.message);                                         \
    CHECK(h4_near_.ok);                                             \
  } while (0)

}  // namespace

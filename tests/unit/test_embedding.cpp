// 2D = 3D embedding (spec §10, D8): for random planar contacts and motions (disks and ellipses,
// off-centre reference points) every measure of the 2D library equals the 3D one of
// rollkin::embed(c), embed(m); the embedded 3D Type 3 reports singular_curvature_sum (the
// curvature sum vanishes out of plane) and its pseudo-inverse fallback equals the 2D value.
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include <cmath>

#include "support/catch.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
namespace {
namespace rk = rollkin;
using Rng = rk::testing::detail::Random;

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
  return rk::testing::default_tolerance<S>();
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

// ---- independent double-precision reference formulas (written from the spec, not the library)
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
/// and absolute tolerance abs (rollkin::testing::near; variadic because of template commas).
#define H4_CHECK_NEAR(...)                                          \
  do {                                                              \
    const auto h4_near_ = rollkin::testing::near(__VA_ARGS__);      \
    INFO(h4_near_.message);                                         \
    CHECK(h4_near_.ok);                                             \
  } while (0)

}  // namespace

namespace {
template <class S>
V<S, 3> e3v(const V<S, 2>& a) {
  return V<S, 3>(a(0), a(1), S(0));
}
template <class S>
V<S, 3> e3r(const Rt<S, 2>& w) {
  return V<S, 3>(S(0), S(0), w(0));
}
template <class S>
Mt<S, 3> e3m(const Mt<S, 2>& K) {
  Mt<S, 3> E = Mt<S, 3>::Zero();
  E.template topLeftCorner<2, 2>() = K;
  return E;
}
}  // namespace

TEMPLATE_TEST_CASE("embedding: embed() is the z-embedding", "[embedding]", float, double) {
  using S = TestType;
  Rng g(0xe3b0u);
  for (int k = 0; k < 20; ++k) {
    const auto c = random_contact<S, 2>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, 2>(g);
    const auto c3 = rk::embed(c);
    const auto m3 = rk::embed(m);
    CHECK(c3.x_p() == e3v(c.x_p()));
    CHECK(c3.x_q() == e3v(c.x_q()));
    CHECK(c3.x_c() == e3v(c.x_c()));
    CHECK(c3.n() == e3v(c.n()));
    CHECK(c3.K_p() == e3m(c.K_p()));
    CHECK(c3.K_q() == e3m(c.K_q()));
    CHECK(rk::Contact<S, 3>::validate(c3.x_p(), c3.x_q(), c3.x_c(), c3.n(), c3.K_p(), c3.K_q()) ==
          rk::Status::ok);
    CHECK(m3.du_p == e3v(m.du_p));
    CHECK(m3.du_q == e3v(m.du_q));
    CHECK(m3.dth_p == e3r(m.dth_p));
    CHECK(m3.dth_q == e3r(m.dth_q));
    // the embedded curvature sum is singular out of plane
    CHECK(c.type3_status() == rk::Status::ok);
    CHECK(c3.type3_status() == rk::Status::singular_curvature_sum);
  }
}

TEMPLATE_TEST_CASE("embedding: every 2D measure equals the 3D one of the embedding",
                   "[embedding]", float, double) {
  using S = TestType;
  using V2 = V<S, 2>;
  using V3 = V<S, 3>;
  Rng g(0xe3b1u);
  const double rtol = 10 * tol<S>();
  for (int k = 0; k < 60; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, 2>(g, k % 3 == 0 ? Shape::spheres : Shape::ellipsoids,
                                        k % 2 == 0 ? 0.0 : 0.5);
    const auto m = random_motion<S, 2>(g);
    const auto c3 = rk::embed(c);
    const auto m3 = rk::embed(m);
    const double ab = rtol * 8;
    const V2 t = rk::tangent_basis(c.n()).t1();  // perp(n)
    const V3 t3 = e3v(t);

    H4_CHECK_NEAR(rk::deformation(c3, m3), e3v(V2(rk::deformation(c, m))), rtol, ab);
    H4_CHECK_NEAR(rk::tangential_deformation(c3, m3), e3v(V2(rk::tangential_deformation(c, m))), rtol, ab);
    CHECK(static_cast<double>(rk::normal_deformation(c3, m3)) ==
          Catch::Approx(static_cast<double>(rk::normal_deformation(c, m))).epsilon(rtol).margin(ab));
    H4_CHECK_NEAR(rk::relative_rotation(c3, m3), e3r(Rt<S, 2>(rk::relative_rotation(c, m))), rtol, ab);
    H4_CHECK_NEAR(rk::rolling_type1(c3, m3), e3r(Rt<S, 2>(rk::rolling_type1(c, m))), rtol, ab);
    H4_CHECK_NEAR(rk::rolling_type1_cross_n(c3, m3), e3v(V2(rk::rolling_type1_cross_n(c, m))), rtol, ab);
    CHECK(static_cast<double>(rk::twist(c3, m3)) == Catch::Approx(0).margin(ab));  // no twist in 2D

    // Type 3 and the travel: 3D flags the out-of-plane singularity, its fallback is the 2D value
    const auto u2 = rk::rolling_type3(c, m);
    const auto u3 = rk::rolling_type3(c3, m3);
    REQUIRE(u2.ok());
    CHECK(u3.status() == rk::Status::singular_curvature_sum);
    CHECK_THROWS_AS(u3.value(), rk::Error);
    H4_CHECK_NEAR(u3.value_or_fallback(), e3v(u2.value()), rtol, ab);
    const auto tr2 = rk::contact_travel(c, m).value();
    const auto tr3 = rk::contact_travel(c3, m3);
    CHECK(tr3.status() == rk::Status::singular_curvature_sum);
    H4_CHECK_NEAR(tr3.value_or_fallback().dr_p, e3v(tr2.dr_p), rtol, ab);
    H4_CHECK_NEAR(tr3.value_or_fallback().dr_q, e3v(tr2.dr_q), rtol, ab);

    // Type 2 along t = perp(n) (and along a random in-plane direction), and the geometric vector
    const auto t2 = rk::rolling_type2(c, m, t);
    const auto t23 = rk::rolling_type2(c3, m3, t3);
    REQUIRE(t2.ok());
    REQUIRE(t23.ok());
    CHECK(static_cast<double>(t23.value()) ==
          Catch::Approx(static_cast<double>(t2.value())).epsilon(rtol).margin(ab));
    const V2 w = random_unit<2>(g).template cast<S>();
    CHECK(static_cast<double>(rk::rolling_type2(c3, m3, e3v(w)).value_or_fallback()) ==
          Catch::Approx(static_cast<double>(rk::rolling_type2(c, m, w).value_or_fallback()))
              .epsilon(rtol)
              .margin(ab));
    // out-of-plane direction e3: an in-plane motion has no Type 2 rolling along it
    CHECK(static_cast<double>(rk::rolling_type2(c3, m3, V3::UnitZ()).value()) == Catch::Approx(0).margin(ab));
    H4_CHECK_NEAR(rk::rolling_type2_vector(c3, m3).value(), e3v(V2(rk::rolling_type2_vector(c, m).value())),
                  rtol, ab);

    // non-objective reference measures
    CHECK(static_cast<double>(rk::tangential_average(c3, m3, t3)) ==
          Catch::Approx(static_cast<double>(rk::tangential_average(c, m, t))).epsilon(rtol).margin(ab));
    H4_CHECK_NEAR(rk::iwashita_oda_rolling(c3, m3), e3v(V2(rk::iwashita_oda_rolling(c, m))), rtol, ab);

    // rigid coordinates, Options C and B
    for (const auto which : {rk::RigidCoordinates::contact_mean, rk::RigidCoordinates::branch}) {
      const auto r2 = rk::rigid_coordinates(c, m, which);
      const auto r3 = rk::rigid_coordinates(c3, m3, which);
      H4_CHECK_NEAR(r3.dw_c, e3v(r2.dw_c), rtol, ab);
      H4_CHECK_NEAR(r3.dOmega, e3r(r2.dOmega), rtol, ab);
    }

    // decomposition: 3D basis (t, e3) (t × e3 = n); y2 = [d_n, d_t, u, dw_c(2), dΩ] maps to
    // y3 = [d_n, d_t, 0, u, 0, 0, dw_c(2), 0, 0, 0, dΩ]
    rk::TangentBasis<S, 3> b3;
    b3.matrix << t3, V3::UnitZ();
    REQUIRE(t3.cross(V3::UnitZ()).isApprox(c3.n()));
    for (const auto rolling : {rk::RollingCoordinates::type3, rk::RollingCoordinates::type1}) {
      for (const auto rigid : {rk::RigidCoordinates::contact_mean, rk::RigidCoordinates::branch}) {
        CAPTURE(static_cast<int>(rolling), static_cast<int>(rigid));
        const rk::DecompositionOptions opt{rolling, rigid};
        const auto d2 = rk::decompose(c, m, opt);
        const auto d3 = rk::decompose(c3, m3, b3, opt);
        REQUIRE(d2.ok());
        CHECK(d3.status() == (rolling == rk::RollingCoordinates::type3
                                  ? rk::Status::singular_curvature_sum
                                  : rk::Status::ok));
        const auto& y2 = d2.value().y;
        Eigen::Matrix<S, 12, 1> y3;
        y3 << y2(0), y2(1), S(0), y2(2), S(0), S(0), y2(3), y2(4), S(0), S(0), S(0), y2(5);
        H4_CHECK_NEAR(d3.value_or_fallback().y, y3, rtol, ab);
        // the reconstruction of the 3D coordinates is the embedded 2D motion
        const auto back = rk::reconstruct(c3, d3.value_or_fallback()).value_or_fallback();
        H4_CHECK_NEAR(back.vector(), m3.vector(), rtol, ab);
      }
    }
  }
}

// The matrices: the 2D T equals the 3D T of the embedding restricted to the in-plane rows and
// columns (Type 1, where the 3D map is invertible; and Type 3 with its pseudo-inverse rows).
TEMPLATE_TEST_CASE("embedding: 2D decomposition matrix is the restriction of the 3D one",
                   "[embedding][matrices]", float, double) {
  using S = TestType;
  Rng g(0xe3b2u);
  const double rtol = 10 * tol<S>();
  const int rows[6] = {0, 1, 3, 6, 7, 11};   // y2 -> y3
  const int cols[6] = {0, 1, 3, 4, 8, 11};   // m2 -> m3: du^p(2), du^q(2), dθ^p_z, dθ^q_z
  for (int k = 0; k < 20; ++k) {
    const auto c = random_contact<S, 2>(g, Shape::ellipsoids, 0.4);
    const auto c3 = rk::embed(c);
    rk::TangentBasis<S, 3> b3;
    b3.matrix << e3v(V<S, 2>(rk::tangent_basis(c.n()).t1())), V<S, 3>::UnitZ();
    for (const auto rolling : {rk::RollingCoordinates::type3, rk::RollingCoordinates::type1}) {
      for (const auto rigid : {rk::RigidCoordinates::contact_mean, rk::RigidCoordinates::branch}) {
        const rk::DecompositionOptions opt{rolling, rigid};
        const auto T2 = rk::decomposition_matrix(c, opt).value();
        const auto T3 = rk::decomposition_matrix(c3, b3, opt).value_or_fallback();
        Eigen::Matrix<S, 6, 6> R;
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) R(i, j) = T3(rows[i], cols[j]);
        H4_CHECK_NEAR(R, T2, rtol, rtol * 8);
      }
    }
  }
}

// embedding.hpp, 2D = 3D embedding (theory §8): for random planar contacts and motions (disks
// and ellipses, off-centre reference points) every measure of the 2D library equals the 3D one of
// rollkin::embed(c), embed(m); the embedded 3D Type 3 reports singular_curvature_sum (the
// curvature sum vanishes out of plane) and its pseudo-inverse fallback equals the 2D value.
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>

#include "support/catch.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/random_geometry.hpp"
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

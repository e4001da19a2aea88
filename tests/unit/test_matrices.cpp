// matrices.hpp (theory §2, §5, §6, §9): the ranks of T in singular geometries, and
// non_finite_result with a zero matrix when finite inputs overflow. The identities between B,
// W, P, G, T and T⁻¹: test_matrix_identities_{float,double}.cpp.
// GCC 12 at -O1 with -fsanitize=address,undefined reports a false -Wmaybe-uninitialized inside
// Eigen's AssignEvaluator.h (check_for_aliasing on fixed-size products, e.g. T.topRows = G·B),
// which -isystem does not silence because it is diagnosed after inlining; silence it here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <cmath>
#include <limits>
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/matrices_cases.hpp"
}  // namespace

// Ranks of T (theory §9): Type 3 on flat–flat 10, parallel cylinders 11; Type 1 always 12; and
// 2D flat–flat Type 3: 5, Type 1: 6.
TEMPLATE_TEST_CASE("decomposition: rank of T in singular geometries (3D)", "[decomposition][rank]",
                   float, double) {
  using S = TestType;
  using V3 = V<S, 3>;
  using M3 = Mt<S, 3>;
  Rng g(0xdec4u);
  const double thr = rank_threshold<S>();
  for (int k = 0; k < 6; ++k) {
    const Vd<3> nd = random_unit<3>(g);
    const V3 n = nd.cast<S>();
    const V3 xc = g.vector<Vd<3>>().cast<S>();
    const auto tb = rk::tangent_basis(n);
    const V3 xp = xc - S(1.3) * n + S(0.2) * tb.t1(), xq = xc + S(0.8) * n - S(0.1) * tb.t2();
    const V3 d = tb.t1();  // curved direction of the cylinders (axes along t2)
    const M3 Kp_cyl = -d * d.transpose() / S(1.3), Kq_cyl = -d * d.transpose() / S(0.8);
    struct Case {
      const char* name;
      M3 Kp, Kq;
      Eigen::Index rank3;
    };
    const Case cases[] = {
        {"flat-flat", M3::Zero(), M3::Zero(), 10},
        {"parallel cylinders", Kp_cyl, Kq_cyl, 11},
        {"sphere in cup, same radius", rk::cup_curvature(S(1.1), n),
         rk::sphere_curvature(S(1.1), n), 10},
        {"spheres", rk::sphere_curvature(S(1.3), n), rk::sphere_curvature(S(0.8), n), 12}};
    for (const auto& cs : cases) {
      CAPTURE(cs.name, k);
      const auto c = rk::make_contact(xp, xq, xc, n, cs.Kp, cs.Kq).value();
      for (const auto rigid : kRigid) {
        const auto T3 = rk::decomposition_matrix(c, {rk::RollingCoordinates::type3, rigid});
        CHECK(T3.ok() == (cs.rank3 == 12));
        CHECK(svd_rank(T3.value_or_fallback(), thr) == cs.rank3);
        const auto T1 = rk::decomposition_matrix(c, {rk::RollingCoordinates::type1, rigid});
        CHECK(T1.ok());
        CHECK(svd_rank(T1.value(), thr) == 12);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(T1.value().template cast<double>());
        lu.setThreshold(thr);
        CHECK(lu.rank() == 12);
      }
    }
  }
}

TEMPLATE_TEST_CASE("decomposition: rank of T in singular geometries (2D)", "[decomposition][rank]",
                   float, double) {
  using S = TestType;
  using V2 = V<S, 2>;
  const V2 n = V2(S(0.6), S(0.8));
  const V2 xc(S(0.1), S(-0.2));
  const auto flat = rk::make_contact(V2(xc - S(1) * n), V2(xc + S(2) * n), xc, n,
                                     rk::plane_curvature<S, 2>(), rk::plane_curvature<S, 2>())
                        .value();
  const auto conform =
      rk::make_contact(V2(xc - S(3) * n), V2(xc + S(1) * n), xc, n, rk::cup_curvature(S(0.7), n),
                       rk::sphere_curvature(S(0.7), n))
          .value();
  for (const auto* c : {&flat, &conform}) {
    const auto T3 = rk::decomposition_matrix(
        *c, {rk::RollingCoordinates::type3, rk::RigidCoordinates::contact_mean});
    CHECK(T3.status() == rk::Status::singular_curvature_sum);
    CHECK(svd_rank(T3.value_or_fallback(), rank_threshold<S>()) == 5);
    CHECK(svd_rank(rk::decomposition_matrix(
                       *c, {rk::RollingCoordinates::type1, rk::RigidCoordinates::branch})
                       .value(),
                   rank_threshold<S>()) == 6);
  }
}

// Regression test: finite curvatures near the range of S made the matrices Inf/NaN (before,
// with the Type 3 status of a singular sum). Now every value is finite, an overflow gives
// non_finite_result and a zero matrix, and a contact whose (K^p+K^q)⁺ overflowed passes its
// status on to the Type 3 rows, like a singular sum (rows 0).
TEMPLATE_TEST_CASE_SIG("matrices: non_finite_result and a zero matrix when the geometry overflows",
                       "[matrices][overflow]", ((typename S, int D), S, D), (float, 2), (float, 3),
                       (double, 2), (double, 3)) {
  using MM = rk::MotionMatrix<S, D>;
  const int e = std::numeric_limits<S>::max_exponent10;  // 38 / 308
  const V<S, D> n = V<S, D>::Unit(D - 1), e0 = V<S, D>::Unit(0);
  // spheres of radius 10^(8−e) (|K| ~ 10^(e−8): ‖A‖² overflows, so type3_status() is
  // non_finite_result) and lever arms of 10^9: a Type 3 reconstruction, dθ = −(K^p+K^q) u
  // times r, is out of range; Type 1 coordinates are not
  const S rho = S(std::pow(10.0, 8 - e)), L = S(1e9);
  const auto c = rk::make_contact(V<S, D>(-L * (n + e0)), V<S, D>(L * (n - e0)), V<S, D>::Zero(), n,
                                  rk::sphere_curvature(rho, n), rk::sphere_curvature(rho, n));
  REQUIRE(c.ok());
  REQUIRE(c.value().type3_status() == rk::Status::non_finite_result);
  const auto b = rk::tangent_basis(n);
  for (const auto rigid : kRigid) {
    CAPTURE(static_cast<int>(rigid));
    const rk::DecompositionOptions o3{rk::RollingCoordinates::type3, rigid};
    const rk::DecompositionOptions o1{rk::RollingCoordinates::type1, rigid};
    const auto T3 = rk::decomposition_matrix(c.value(), b, o3);  // rolling rows 0, finite
    CHECK(T3.status() == rk::Status::non_finite_result);
    CHECK(T3.value_or_fallback().allFinite());
    CHECK(T3.value_or_fallback().template middleRows<D - 1>(D).isZero());
    const auto Ti3 = rk::reconstruction_matrix(c.value(), b, o3);  // overflows
    CHECK(Ti3.status() == rk::Status::non_finite_result);
    CHECK(Ti3.value_or_fallback() == MM::Zero());
    const auto T1 = rk::decomposition_matrix(c.value(), b, o1);
    const auto Ti1 = rk::reconstruction_matrix(c.value(), b, o1);
    REQUIRE(T1.ok());
    REQUIRE(Ti1.ok());
    CHECK(T1.value().allFinite());
    CHECK(Ti1.value().allFinite());
  }
  const S rho_far = S(std::pow(10.0, e / 2 + 1));  // |K| ~ 10^(−e/2): the inverse overflows
  const auto far =
      rk::make_contact(V<S, D>(-n), n, V<S, D>::Zero(), n, rk::sphere_curvature(rho_far, n),
                       rk::sphere_curvature(rho_far, n));
  REQUIRE(far.ok());
  REQUIRE(far.value().type3_status() == rk::Status::non_finite_result);
  const auto G3 = rk::objective_coordinate_matrix(far.value(), b, rk::RollingCoordinates::type3);
  CHECK(G3.status() == rk::Status::non_finite_result);
  CHECK(G3.value_or_fallback().allFinite());
  CHECK(G3.value_or_fallback().template middleRows<D - 1>(D).isZero());  // rolling rows: 0
  CHECK(rk::objective_coordinate_matrix(far.value(), b, rk::RollingCoordinates::type1).ok());
}

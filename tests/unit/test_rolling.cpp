// rolling.hpp: Type 1 rolling and twist against eqs. (3)–(6) (theory §3.3); Type 3 rolling
// against an independent eq. (11) and the two contact conditions it solves, and the contact
// travel over each body (theory §3.6); the statuses and fallbacks of rolling_type3 and
// contact_travel, including finite inputs that overflow (theory §9). Closed forms:
// test_closed_forms.cpp; relabelling, objectivity, reference points: the property files.
#include <cmath>
#include <limits>
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>
#include <utility>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/random_geometry.hpp"

TEMPLATE_TEST_CASE_SIG("rolling: Type 1, its order-free form and twist are eqs. 3 to 6",
                       "[rolling][type1]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x0011u + static_cast<unsigned>(D));
  for (int k = 0; k < 8; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const auto rc = ref(c);
    const auto rm = ref(m);
    const Rd<D> w = rm.dtq - rm.dtp;  // dθ^rel, eq. (2)
    const double t = tol<S>();
    H4_CHECK_NEAR(rk::rolling_type1_cross_n(c, m), rxv(w, rc.n), t, t);  // eq. (5)
    if constexpr (D == 3) {
      H4_CHECK_NEAR(rk::rolling_type1(c, m), Vd<3>(rc.P() * w), t, t);  // eq. (3)
      CHECK(static_cast<double>(rk::twist(c, m)) == Catch::Approx(w.dot(rc.n)).margin(t));  // (6)
      H4_CHECK_NEAR(rk::twist_vector(c, m), Vd<3>(w.dot(rc.n) * rc.n), t, t);  // eq. (4)
      // (3) + (4) = dθ^rel; (5) is (3) turned by 90° in the tangent plane
      H4_CHECK_NEAR(V<S, D>(rk::rolling_type1(c, m) + rk::twist_vector(c, m)), w, t, t);
      H4_CHECK_NEAR(rk::rolling_type1_cross_n(c, m), V<S, D>(rk::rolling_type1(c, m).cross(c.n())),
                    t, t);
    } else {
      H4_CHECK_NEAR(rk::rolling_type1(c, m), w, t, t);  // every planar rotation is rolling
    }
  }
}

TEMPLATE_TEST_CASE_SIG("rolling: Type 3 is eq. 11 and solves the contact conditions of theory 3.6",
                       "[rolling][type3]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x0013u + static_cast<unsigned>(D));
  const double t = 100 * tol<S>();
  for (int k = 0; k < 8; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const auto rc = ref(c);
    const auto rm = ref(m);
    const auto u = rk::rolling_type3(c, m);
    REQUIRE(u.ok());
    H4_CHECK_NEAR(u.value(), ref_type3(rc, rm), t, t);
    const auto tr = rk::contact_travel(c, m);
    REQUIRE(tr.ok());
    const Vd<D> drp = tr.value().dr_p.template cast<double>(),
                drq = tr.value().dr_q.template cast<double>();
    const Vd<D> d = ref_def(rc, rm), n = rc.n;
    // 1: the contact point stays common, δr^p − δr^q = du^def
    H4_CHECK_NEAR(Vd<D>(drp - drq), d, t, t);
    // 2: the normals stay opposite, dθ^rel × n = −K^p δr^p_t − K^q δr^q_t
    const Vd<D> wxn = rxv(Rd<D>(rm.dtq - rm.dtp), n);
    H4_CHECK_NEAR(Vd<D>(-rc.Kp * rc.P() * drp - rc.Kq * rc.P() * drq), wxn, t, t);
    // Type 3 is the tangential mean; the normal parts are ±½ (n·du^def) n (mid-way in the overlap)
    H4_CHECK_NEAR(Vd<D>(rc.P() * (drp + drq) / 2), u.value(), t, t);
    CHECK(std::abs(static_cast<double>(u.value().dot(c.n()))) <= t);
    H4_CHECK_NEAR(Vd<D>(n.dot(drp) * n), Vd<D>(0.5 * n.dot(d) * n), t, t);
  }
}

// Contact holds Type 3 on its own basis T = tangent_basis(n) (tangent blocks of K) when n is a
// unit vector to rounding, and uses the 3×3 formulas otherwise (a normal unit only to
// Tolerance::unit()). Both must give eq. (11) for every contact make_contact accepts: K tangent
// and symmetric only to √ε (the blocks must project K, not assume K n = 0), and n unit only to
// √ε; and decompose on the contact's own basis must equal decompose on tangent_basis(n).
TEMPLATE_TEST_CASE_SIG("rolling: Type 3 for curvatures and normals accepted only to the tolerance",
                       "[rolling][type3][contact]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x0017u + static_cast<unsigned>(D));
  const double t = 100 * tol<S>();
  const double root = std::sqrt(static_cast<double>(std::numeric_limits<S>::epsilon()));
  using Access = rk::detail::ContactAccess;
  for (int k = 0; k < 8; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const auto rm = ref(m);
    const auto rc = ref(c);
    CHECK(Access::tangent_form(c));
    // K^p, K^q off the tangent plane and asymmetric by 0.3 √ε ‖K‖ (a nᵀ, a random unit vector)
    const Vd<D> a = random_unit<D>(g), b = random_unit<D>(g);
    const Md<D> Kp = rc.Kp + 0.3 * root * rc.Kp.norm() * a * rc.n.transpose();
    const Md<D> Kq = rc.Kq + 0.3 * root * rc.Kq.norm() * b * rc.n.transpose();
    const auto ck = rk::make_contact(c.x_p(), c.x_q(), c.x_c(), c.n(), Kp.template cast<S>(),
                                     Kq.template cast<S>());
    REQUIRE(ck.ok());
    CHECK(Access::tangent_form(ck.value()));
    const auto uk = rk::rolling_type3(ck.value(), m);
    REQUIRE(uk.ok());
    H4_CHECK_NEAR(uk.value(), ref_type3(ref(ck.value()), rm), t, t);  // projects K exactly
    H4_CHECK_NEAR(uk.value(), rk::detail::type3_general(ck.value(), rk::objective_core(ck.value(), m)),
                  t, t);
    H4_CHECK_NEAR(ck.value().curvature_sum_inverse(), ref_Ainv(ref(ck.value())), t, t);
    // n unit only to 0.3 √ε: the 3×3 formulas, within that of the unit-normal contact
    const V<S, D> nn = (c.n().template cast<double>() * (1 + 0.3 * root)).template cast<S>();
    const auto cn = rk::make_contact(c.x_p(), c.x_q(), c.x_c(), nn, c.K_p(), c.K_q());
    REQUIRE(cn.ok());
    CHECK(!Access::tangent_form(cn.value()));
    const auto un = rk::rolling_type3(cn.value(), m);
    REQUIRE(un.ok());
    H4_CHECK_NEAR(un.value(), rk::rolling_type3(c, m).value(), 10 * root, 10 * root);
    H4_CHECK_NEAR(cn.value().curvature_sum_inverse(), c.curvature_sum_inverse(), 10 * root,
                  10 * root);
    // decompose on the contact's own basis = on tangent_basis(n), for all three contacts
    for (const rk::Contact<S, D>* cc : {&c, &ck.value(), &cn.value()}) {
      for (const auto rolling : {rk::RollingCoordinates::type3, rk::RollingCoordinates::type1}) {
        const rk::DecompositionOptions o{rolling, rk::RigidCoordinates::contact_mean};
        const auto own = rk::decompose(*cc, m, o);
        const auto given = rk::decompose(*cc, m, rk::tangent_basis(cc->n()), o);
        REQUIRE(own.ok());
        REQUIRE(given.ok());
        CHECK(own.value().basis.matrix == given.value().basis.matrix);
        H4_CHECK_NEAR(own.value().y, given.value().y, t, t);
      }
    }
  }
}

TEMPLATE_TEST_CASE_SIG("rolling: statuses and fallbacks of rolling_type3 and contact_travel",
                       "[rolling][type3][bad_input]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const S big = std::numeric_limits<S>::max() / S(1.5);  // 2 big overflows
  const V<S, D> n = V<S, D>::Unit(D - 1);
  const auto spheres =
      rk::make_contact(V<S, D>(-n), V<S, D>(S(2) * n), V<S, D>::Zero(), n,
                       rk::sphere_curvature(S(1), n), rk::sphere_curvature(S(2), n))
          .value();
  const auto flat = rk::make_contact(V<S, D>(-n), V<S, D>(S(2) * n), V<S, D>::Zero(), n,
                                     Mt<S, D>::Zero(), Mt<S, D>::Zero())
                        .value();
  Rng g(0x0015u + static_cast<unsigned>(D));
  const auto m = random_motion<S, D>(g);
  const auto both = [](const rk::Contact<S, D>& c, const rk::PairMotion<S, D>& mm, rk::Status s) {
    const auto u = rk::rolling_type3(c, mm);
    const auto tr = rk::contact_travel(c, mm);
    CHECK(u.status() == s);
    CHECK(tr.status() == s);
    CHECK(u.value_or_fallback().allFinite());
    CHECK(tr.value_or_fallback().dr_p.allFinite());
    CHECK(tr.value_or_fallback().dr_q.allFinite());
    return std::make_pair(u.value_or_fallback(), tr.value_or_fallback());
  };
  both(spheres, m, rk::Status::ok);
  // singular sum: the pseudo-inverse fallback, zero for flat on flat; travel = ±½ du^def
  const auto [u_flat, tr_flat] = both(flat, m, rk::Status::singular_curvature_sum);
  CHECK(u_flat.isZero());
  H4_CHECK_NEAR(V<S, D>(tr_flat.dr_p - tr_flat.dr_q), rk::deformation(flat, m), tol<S>(), tol<S>());
  // a non-finite motion: 0
  rk::PairMotion<S, D> bad = m;
  bad.dth_q(0) = std::numeric_limits<S>::quiet_NaN();
  const auto [u_bad, tr_bad] = both(spheres, bad, rk::Status::non_finite_input);
  CHECK(u_bad.isZero());
  CHECK(tr_bad.dr_p.isZero());
  // finite motions whose deformation overflows (du^q − du^p beyond the range of S): 0, and
  // the status says so (regression: ok with Inf)
  rk::PairMotion<S, D> huge;
  huge.du_q = big * n + big * V<S, D>::Unit(0);
  huge.du_p = -huge.du_q;
  REQUIRE(huge.finite());
  const auto [u_huge, tr_huge] = both(spheres, huge, rk::Status::non_finite_result);
  CHECK(u_huge.isZero());
  CHECK(tr_huge.dr_q.isZero());
  // a contact whose (K^p+K^q)⁺ overflowed (test_contact.cpp): its Type 3 is not ok either
  const S rho = S(std::pow(10.0, std::numeric_limits<S>::max_exponent10 / 2 + 1));
  const auto far = rk::make_contact(V<S, D>(-n), n, V<S, D>::Zero(), n,
                                    rk::sphere_curvature(rho, n), rk::sphere_curvature(rho, n));
  REQUIRE(far.ok());
  REQUIRE(far.value().type3_status() == rk::Status::non_finite_result);
  const auto [u_far, tr_far] = both(far.value(), m, rk::Status::non_finite_result);
  CHECK(u_far.isZero());
  (void)tr_far;
}

// Property file, relabelling: behaviour under p <-> q, every row of the table of theory §7, on
// random geometries (unequal spheres, ellipsoids from rollkin::ellipsoid_at_normal, off-centre
// reference points) in 2D and 3D: rollkin::check::relabel_check plus direct comparisons
// against a relabelled contact built by hand with make_contact (which also checks rollkin::swapped itself).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>

#include "support/catch.hpp"
#include "support/measures.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/random_geometry.hpp"

namespace {
/// The relabelled contact built from scratch (theory §7): x^p <-> x^q, n -> −n, K^p <-> K^q.
template <class S, int D>
rk::Contact<S, D> relabelled_by_hand(const rk::Contact<S, D>& c) {
  return rk::make_contact(c.x_q(), c.x_p(), c.x_c(), V<S, D>(-c.n()), c.K_q(), c.K_p()).value();
}
template <class S, int D>
rk::PairMotion<S, D> relabelled_by_hand(const rk::PairMotion<S, D>& m) {
  rk::PairMotion<S, D> s;
  s.du_p = m.du_q;
  s.du_q = m.du_p;
  s.dth_p = m.dth_q;
  s.dth_q = m.dth_p;
  return s;
}

template <class S, int D>
Eigen::Matrix<S, rk::core_dim(D), 1> stack(const rk::RigidMotion<S, D>& r) {
  Eigen::Matrix<S, rk::core_dim(D), 1> v;
  v << r.dw_c, r.dOmega;
  return v;
}

template <class S, int D>
V<S, D> random_tangent(Rng& g, const rk::Contact<S, D>& c) {
  const Vd<D> n = c.n().template cast<double>();
  for (;;) {
    const Vd<D> v = g.vector<Vd<D>>();
    const Vd<D> t = v - v.dot(n) * n;
    if (t.norm() > 0.2) return t.normalized().template cast<S>();
  }
}

/// Relabelling check: sign·f(c, m) == f(swapped) for the library's swapped() (relabel_check)
/// and for the hand-built relabelled contact and motion (cs, ms).
template <class F, class S, int D>
void relabel(const char* what, F&& f, double sign, const rk::Contact<S, D>& c,
             const rk::PairMotion<S, D>& m, const rk::Contact<S, D>& cs,
             const rk::PairMotion<S, D>& ms, double rtol) {
  INFO(what);
  const auto r = rk::check::relabel_check(f, c, m, sign, rtol);
  INFO("relabel_check: " << r.message);
  CHECK(r.ok);
  const Eigen::VectorXd a = rk::check::flatten(f(c, m));
  const Eigen::VectorXd b = rk::check::flatten(f(cs, ms));
  H4_CHECK_NEAR(b, Eigen::VectorXd(sign * a), rtol,
                rtol * std::max(1.0, rk::check::detail::inf_norm(a)));
}
#define H4_RELABEL(...) relabel(#__VA_ARGS__, __VA_ARGS__, c, m, cs, ms, rtol)
}  // namespace

TEMPLATE_TEST_CASE_SIG("relabel: swapped() equals the relabelling of theory 7", "[relabel]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x5a9u + static_cast<unsigned>(D));
  for (int k = 0; k < 10; ++k) {
    const auto c = random_contact<S, D>(g, Shape::ellipsoids, 0.3);
    const auto m = random_motion<S, D>(g);
    const auto cs = rk::swapped(c), ch = relabelled_by_hand(c);
    CHECK(cs.x_p() == ch.x_p());
    CHECK(cs.x_q() == ch.x_q());
    CHECK(cs.x_c() == ch.x_c());
    CHECK(cs.n() == ch.n());
    CHECK(cs.K_p() == ch.K_p());
    CHECK(cs.K_q() == ch.K_q());
    CHECK(cs.r_p() == c.r_q());
    CHECK(cs.r_q() == c.r_p());
    CHECK(cs.l() == V<S, D>(-c.l()));
    CHECK(cs.type3_status() == ch.type3_status());
    H4_CHECK_NEAR(cs.curvature_sum_inverse(), ch.curvature_sum_inverse(), tol<S>(), 0.0);
    CHECK(rk::swapped(m).vector() == relabelled_by_hand(m).vector());
    CHECK(rk::swapped(rk::swapped(m)).vector() == m.vector());
  }
}

TEMPLATE_TEST_CASE_SIG("relabel: every row of the table of theory 7", "[relabel]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0x7ab1e9u + static_cast<unsigned>(D));
  const double rtol = 10 * tol<S>();
  const Shape shapes[] = {Shape::spheres, Shape::ellipsoids};
  const double offsets[] = {0.0, 0.4};
  for (const Shape shape : shapes) {
    for (const double off : offsets) {
      for (int k = 0; k < 8; ++k) {
        CAPTURE(static_cast<int>(shape), off, k);
        const auto c = random_contact<S, D>(g, shape, off);
        const auto m = random_motion<S, D>(g);
        const auto cs = relabelled_by_hand(c);
        const auto ms = relabelled_by_hand(m);
        const V<S, D> t = random_tangent(g, c);
        const V<S, D> w = random_unit<D>(g).template cast<S>();  // any unit direction
        // basis used for an explicit Type 2 vector: the robust one rotated by a random angle
        const auto tb = rk::tangent_basis(c.n());
        Eigen::Matrix<S, D, D - 1> basis = tb.matrix;
        if constexpr (D == 3) {
          const double ang = 3 * g.uniform();
          basis.col(0) = S(std::cos(ang)) * tb.t1() + S(std::sin(ang)) * tb.t2();
          basis.col(1) = c.n().cross(V<S, D>(basis.col(0)));
        }

        // rows 1, 2, 3 (Type 3), 4 (Type 2 along t and w, the Type 2 vector), 5 and 6: every
        // measure of the table with a sign (support/measures.hpp); the others below
        rollkin_test_measures::for_each_measure<S, D>(t, w, [&](auto row, auto f) {
          if constexpr (decltype(row)::relabel != 0)
            relabel(row.name, f, static_cast<double>(decltype(row)::relabel), c, m, cs, ms, rtol);
        });
        // row 3: δr^p <-> δr^q
        {
          const auto a = rk::contact_travel(c, m).value();
          const auto b = rk::contact_travel(cs, ms).value();
          H4_CHECK_NEAR(b.dr_p, a.dr_q, rtol, rtol * 4);
          H4_CHECK_NEAR(b.dr_q, a.dr_p, rtol, rtol * 4);
          const auto b2 = rk::contact_travel(rk::swapped(c), rk::swapped(m)).value();
          H4_CHECK_NEAR(b2.dr_p, a.dr_q, rtol, rtol * 4);
        }
        // row 4: the Type 2 vector in any basis
        H4_RELABEL(
            [&basis](const auto& cc, const auto& mm) {
              V<S, D> v = V<S, D>::Zero();
              for (int i = 0; i < D - 1; ++i) {
                const V<S, D> ti = basis.col(i);
                v += rk::rolling_type2(cc, mm, ti).value() * ti;
              }
              return v;
            },
            1.0);
        // (consequence of oddness in t: the Type 2 measure along the normal changes sign, n -> −n)
        if (shape == Shape::ellipsoids || off > 0)
          H4_RELABEL([](const auto& cc, const auto& mm) { return rk::rolling_type2_normal(cc, mm); },
                     -1.0);
      }
    }
  }
}

// The objective decomposition coordinates under relabelling: with the basis (t1, t2) replaced
// by (t1, −t2) so that t1 × t2 = −n stays right-handed in 3D (2D: t = perp(−n) = −perp(n)),
// d_n and the twist are unchanged, du^def·t_i flips with −du^def, Type 3 components follow
// the basis; the rigid part is unchanged (Options C and B, Types 1 and 3).
TEMPLATE_TEST_CASE_SIG("relabel: decomposition coordinates", "[relabel][decomposition]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0xdec0u + static_cast<unsigned>(D));
  const double rtol = 10 * tol<S>();
  for (int k = 0; k < 12; ++k) {
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.3);
    const auto m = random_motion<S, D>(g);
    const auto b = rk::tangent_basis(c.n());
    rk::TangentBasis<S, D> bs = b;
    bs.matrix.col(D - 2) = -b.matrix.col(D - 2);  // 3D: (t1, −t2); 2D: −t1 = perp(−n)
    if constexpr (D == 2) REQUIRE(bs.t1() == rk::tangent_basis(V<S, D>(-c.n())).t1());
    for (const auto rolling : {rk::RollingCoordinates::type3, rk::RollingCoordinates::type1}) {
      for (const auto rigid : {rk::RigidCoordinates::contact_mean, rk::RigidCoordinates::branch}) {
        const rk::DecompositionOptions opt{rolling, rigid};
        const auto y = rk::decompose(c, m, b, opt).value().y;
        const auto ys = rk::decompose(rk::swapped(c), rk::swapped(m), bs, opt).value().y;
        Eigen::Matrix<S, rk::motion_dim(D), 1> expect = y;
        using Mo = rk::Modes<S, D>;
        // du^def -> −du^def; components on (t1, −t2): t1 flips, t2 keeps (3D); 2D: −t1 keeps
        if constexpr (D == 3) {
          expect(Mo::i_tangential) = -y(Mo::i_tangential);
          expect(Mo::i_rolling + 1) = -y(Mo::i_rolling + 1);  // rolling vector unchanged
        } else {
          expect(Mo::i_rolling) = -y(Mo::i_rolling);
        }
        CAPTURE(k, static_cast<int>(rolling), static_cast<int>(rigid));
        H4_CHECK_NEAR(ys, expect, rtol, rtol * std::max(1.0, rk::check::detail::inf_norm(
                                                                  rk::check::flatten(y))));
      }
    }
  }
}

// The 12-mode (6 in 2D) decomposition of spec §8 and the matrices of spec §2: inversion,
// matrix forms, weakened objectivity (exact change of the rigid coordinates under a superposed
// rigid motion), P W = I, B W = 0, rank B, ker B = range W, ranks of T in singular geometries,
// reference-point (in)dependence and relabelling invariance of the rigid coordinates.
// GCC 12 at -O1 with -fsanitize=address,undefined reports a false -Wmaybe-uninitialized inside
// Eigen's AssignEvaluator.h (check_for_aliasing on fixed-size products, e.g. T.topRows = G·B),
// which -isystem does not silence because it is diagnosed after inlining; silence it here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

#include "support/catch.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/random_geometry.hpp"
constexpr rk::RollingCoordinates kRolling[] = {rk::RollingCoordinates::type3,
                                               rk::RollingCoordinates::type1};
constexpr rk::RigidCoordinates kRigid[] = {rk::RigidCoordinates::contact_mean,
                                           rk::RigidCoordinates::branch};

/// The tangent bases used: robust (§12), geometric (§5), and the robust one rotated at random.
template <class S, int D>
std::vector<rk::TangentBasis<S, D>> bases(Rng& g, const rk::Contact<S, D>& c) {
  std::vector<rk::TangentBasis<S, D>> out{rk::tangent_basis(c.n()), rk::geometric_tangent_basis(c)};
  rk::TangentBasis<S, D> b = rk::tangent_basis(c.n());
  if constexpr (D == 3) {
    const double a = 3 * g.uniform();
    const V<S, 3> t1 = S(std::cos(a)) * b.t1() + S(std::sin(a)) * b.t2();
    b.matrix.col(0) = t1;
    b.matrix.col(1) = c.n().cross(t1);
  } else {
    (void)g;
    b.matrix = -b.matrix;  // the other orientation of the 2D tangent
  }
  out.push_back(b);
  return out;
}

/// Numerical rank by SVD: singular values above `rel`·σ_max.
template <class Mat>
Eigen::Index svd_rank(const Mat& A, double rel) {
  const Eigen::MatrixXd Ad = A.template cast<double>();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ad);
  const auto& s = svd.singularValues();
  Eigen::Index r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > rel * s(0)) ++r;
  return r;
}
template <class S>
double rank_threshold() {
  return std::sqrt(static_cast<double>(Eigen::NumTraits<S>::epsilon()));  // 3.4e-4 / 1.5e-8
}

/// dΩ × x computed here (3D cross, 2D dΩ perp(x)).
template <class S, int D>
V<S, D> omega_cross(const Rt<S, D>& w, const V<S, D>& x) {
  if constexpr (D == 3) {
    return w.cross(x);
  } else {
    return V<S, D>(-w(0) * x(1), w(0) * x(0));
  }
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("decomposition: reconstruct(decompose(m)) == m", "[decomposition]",
                       ((typename S, int D), S, D), (float, 2), (float, 3), (double, 2),
                       (double, 3)) {
  Rng g(0xdec1u + static_cast<unsigned>(D));
  const double rtol = 100 * tol<S>();
  for (int k = 0; k < 24; ++k) {
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, k % 3 ? 0.4 : 0.0);
    const auto m = random_motion<S, D>(g);
    for (const auto& b : bases(g, c)) {
      for (const auto rolling : kRolling) {
        for (const auto rigid : kRigid) {
          CAPTURE(k, static_cast<int>(rolling), static_cast<int>(rigid));
          const rk::DecompositionOptions opt{rolling, rigid};
          const auto md = rk::decompose(c, m, b, opt);
          REQUIRE(md.ok());
          CHECK(md.value().basis.matrix == b.matrix);
          const auto back = rk::reconstruct(c, md.value());
          REQUIRE(back.ok());
          H4_CHECK_NEAR(back.value().vector(), m.vector(), rtol, rtol);
          // and the other way: decompose(reconstruct(y)) == y for random coordinates y
          rk::Modes<S, D> modes;
          modes.basis = b;
          modes.options = opt;
          modes.y = random_motion<S, D>(g).vector();
          const auto y2 = rk::decompose(c, rk::reconstruct(c, modes).value(), b, opt).value().y;
          H4_CHECK_NEAR(y2, modes.y, rtol, rtol);
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE_SIG("decomposition: matrices T, T^-1, B, W, P", "[decomposition][matrices]",
                       ((typename S, int D), S, D), (float, 2), (float, 3), (double, 2),
                       (double, 3)) {
  constexpr int N = rk::motion_dim(D), C = rk::core_dim(D);
  Rng g(0xdec2u + static_cast<unsigned>(D));
  const double rtol = 100 * tol<S>();
  for (int k = 0; k < 16; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const auto B = rk::core_matrix(c);
    const auto W = rk::rigid_basis_matrix(c);
    // B m = (du^def, dθ^rel), with du^def from the raw eq. (1) written here
    Eigen::Matrix<double, C, 1> core;
    core << ref_def(ref(c), ref(m)), Rd<D>((ref(m).dtq - ref(m).dtp));
    H4_CHECK_NEAR(B * m.vector(), core, rtol, rtol);
    // W [dw; dΩ] is the rigid pair motion: deformation 0, rotations equal
    H4_CHECK_NEAR(B * W, (Eigen::Matrix<S, C, C>::Zero()).eval(), rtol, rtol);
    CHECK(svd_rank(B, rank_threshold<S>()) == C);
    CHECK(svd_rank(W, rank_threshold<S>()) == C);
    // ker B = range W: the kernel of B (dimension N − C) lies in range W (rank [W ker] = C)
    Eigen::FullPivLU<Eigen::MatrixXd> lu(B.template cast<double>());
    const Eigen::MatrixXd ker = lu.kernel();
    CHECK(ker.cols() == N - C);
    Eigen::MatrixXd WK(N, W.cols() + ker.cols());
    WK << W.template cast<double>(), ker;
    CHECK(svd_rank(WK, 1e-10) == C);
    // the rigid pair motion of rk::rigid_pair_motion is W [dw_c; dΩ]
    rk::RigidMotion<S, D> rm{random_unit<D>(g).template cast<S>(), Rt<S, D>::Constant(S(0.3))};
    Eigen::Matrix<S, C, 1> a;
    a << rm.dw_c, rm.dOmega;
    H4_CHECK_NEAR(rk::rigid_pair_motion(c, rm).vector(), (W * a).eval(), rtol, rtol);
    for (const auto rigid : kRigid) {
      const auto P = rk::rigid_projector(c, rigid);
      H4_CHECK_NEAR(P * W, (Eigen::Matrix<S, C, C>::Identity()).eval(), rtol, rtol);  // P W = I
      // projector agrees with rigid_coordinates
      const auto r = rk::rigid_coordinates(c, m, rigid);
      Eigen::Matrix<S, C, 1> rv;
      rv << r.dw_c, r.dOmega;
      H4_CHECK_NEAR(P * m.vector(), rv, rtol, rtol);
      // P_C of the spec written out: [½I ½I −½[r^p]× −½[r^q]× ; 0 0 ½I ½I]
      if (rigid == rk::RigidCoordinates::contact_mean) {
        Eigen::Matrix<double, C, N> PC = Eigen::Matrix<double, C, N>::Zero();
        const auto rc = ref(c);
        for (int j = 0; j < N; ++j) {
          Eigen::Matrix<double, N, 1> e = Eigen::Matrix<double, N, 1>::Unit(j);
          const RefMotion<D> u{e.template segment<D>(0), e.template segment<D>(D),
                               e.template segment<rk::rot_dim(D)>(2 * D),
                               e.template segment<rk::rot_dim(D)>(2 * D + rk::rot_dim(D))};
          PC.col(j) << 0.5 * (u.dup + rxv(u.dtp, rc.rp()) + u.duq + rxv(u.dtq, rc.rq())),
              0.5 * (u.dtp + u.dtq);
        }
        H4_CHECK_NEAR(P, PC, rtol, rtol);
      }
    }
    for (const auto& b : bases(g, c)) {
      for (const auto rolling : kRolling) {
        for (const auto rigid : kRigid) {
          CAPTURE(static_cast<int>(rolling), static_cast<int>(rigid));
          const rk::DecompositionOptions opt{rolling, rigid};
          const auto T = rk::decomposition_matrix(c, b, opt);
          const auto Ti = rk::reconstruction_matrix(c, b, opt);
          REQUIRE(T.ok());
          REQUIRE(Ti.ok());
          const auto y = rk::decompose(c, m, b, opt).value().y;
          H4_CHECK_NEAR(y, (T.value() * m.vector()).eval(), rtol, rtol);
          using I = Eigen::Matrix<S, N, N>;
          H4_CHECK_NEAR(Ti.value() * T.value(), I::Identity().eval(), rtol, rtol);
          H4_CHECK_NEAR(T.value() * Ti.value(), I::Identity().eval(), rtol, rtol);
          CHECK(svd_rank(T.value(), rank_threshold<S>()) == N);
          // T = [G B ; P]
          const auto G = rk::objective_coordinate_matrix(c, b, rolling).value();
          H4_CHECK_NEAR(T.value().template topRows<C>(), (G * B).eval(), rtol, rtol);
          H4_CHECK_NEAR(T.value().template bottomRows<C>(), rk::rigid_projector(c, rigid), rtol, rtol);
        }
      }
    }
  }
}

// Weakened objectivity (spec §2, §8.2): y[0:core) unchanged; the rigid coordinates change by
// exactly (dw + dΩ × x^c, dΩ), for Option C (dv^{p,q} -> dv^{p,q} + dw + dΩ × (x^{p,q} + r^{p,q}),
// x + r = x^c) and, by the same amount, for Option B (dΩ_B gains l × (dΩ × l)/ℓ² + (dΩ·e)e = dΩ;
// dw_B gains dw + dΩ × x^m + dΩ × (x^c − x^m)).
TEMPLATE_TEST_CASE_SIG("decomposition: superposed rigid motion changes only rigid coordinates",
                       "[decomposition][objectivity]", ((typename S, int D), S, D), (float, 2),
                       (float, 3), (double, 2), (double, 3)) {
  constexpr int C = rk::core_dim(D);
  Rng g(0xdec3u + static_cast<unsigned>(D));
  const double rtol = 100 * tol<S>();
  for (int k = 0; k < 16; ++k) {
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const V<S, D> dw = g.vector<Vd<D>>().template cast<S>();
    const Rt<S, D> dO = g.vector<Rd<D>>().template cast<S>();
    const auto ms = rk::superpose_rigid(c, m, dw, dO);
    // the superposition itself, written out (spec §2)
    H4_CHECK_NEAR(ms.du_p, V<S, D>(m.du_p + dw + omega_cross<S, D>(dO, c.x_p())), rtol, rtol);
    H4_CHECK_NEAR(ms.du_q, V<S, D>(m.du_q + dw + omega_cross<S, D>(dO, c.x_q())), rtol, rtol);
    Eigen::Matrix<S, C, 1> change;
    change << V<S, D>(dw + omega_cross<S, D>(dO, c.x_c())), dO;
    for (const auto& b : bases(g, c)) {
      for (const auto rolling : kRolling) {
        for (const auto rigid : kRigid) {
          CAPTURE(k, static_cast<int>(rolling), static_cast<int>(rigid));
          const rk::DecompositionOptions opt{rolling, rigid};
          const auto y0 = rk::decompose(c, m, b, opt).value().y;
          const auto y1 = rk::decompose(c, ms, b, opt).value().y;
          H4_CHECK_NEAR(y1.template head<C>().eval(), y0.template head<C>().eval(), rtol, rtol);
          H4_CHECK_NEAR((y1 - y0).template tail<C>().eval(), change, rtol, rtol);
          // and through the toolkit: the objective part has no defect
          const auto rep = rk::testing::objectivity_defect(
              [&b, opt](const auto& cc, const auto& mm) {
                return rk::decompose(cc, mm, b, opt).value().objective();
              },
              c, m);
          INFO(rep.message());
          CHECK(rep.ok);
        }
      }
    }
  }
}

// Ranks of T (spec §8.2): Type 3 on flat–flat 10, parallel cylinders 11; Type 1 always 12; and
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
    const Case cases[] = {{"flat-flat", M3::Zero(), M3::Zero(), 10},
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
  const auto conform = rk::make_contact(V2(xc - S(3) * n), V2(xc + S(1) * n), xc, n,
                                        rk::cup_curvature(S(0.7), n), rk::sphere_curvature(S(0.7), n))
                           .value();
  for (const auto* c : {&flat, &conform}) {
    const auto T3 = rk::decomposition_matrix(*c, {rk::RollingCoordinates::type3, rk::RigidCoordinates::contact_mean});
    CHECK(T3.status() == rk::Status::singular_curvature_sum);
    CHECK(svd_rank(T3.value_or_fallback(), rank_threshold<S>()) == 5);
    CHECK(svd_rank(rk::decomposition_matrix(*c, {rk::RollingCoordinates::type1, rk::RigidCoordinates::branch}).value(),
                   rank_threshold<S>()) == 6);
  }
}

// Option C coordinates are reference-point independent, Option B's are not (spec §8.1); the
// objective coordinates are independent for Types 1 and 3 (spec §3, §4).
TEMPLATE_TEST_CASE_SIG("decomposition: reference-point (in)dependence of the coordinates",
                       "[decomposition][reference_points]", ((typename S, int D), S, D),
                       (float, 2), (float, 3), (double, 2), (double, 3)) {
  Rng g(0xdec5u + static_cast<unsigned>(D));
  rk::testing::CheckOptions o;
  o.tolerance = 100 * tol<S>();
  for (int k = 0; k < 8; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.3);
    const auto m = random_motion<S, D>(g);
    const auto b = rk::tangent_basis(c.n());  // depends on n only
    for (const auto rolling : kRolling) {
      const rk::DecompositionOptions oc{rolling, rk::RigidCoordinates::contact_mean};
      const rk::DecompositionOptions ob{rolling, rk::RigidCoordinates::branch};
      const auto yc = [&b, oc](const auto& cc, const auto& mm) { return rk::decompose(cc, mm, b, oc).value().y; };
      const auto yb_rigid = [&b, ob](const auto& cc, const auto& mm) {
        return rk::decompose(cc, mm, b, ob).value().rigid().dOmega;
      };
      const auto yb_obj = [&b, ob](const auto& cc, const auto& mm) {
        return rk::decompose(cc, mm, b, ob).value().objective();
      };
      const auto rc = rk::testing::reference_point_defect(yc, c, m, o);
      INFO(rc.message());
      CHECK(rc.ok);
      CHECK(rc.trials > 0);
      const auto ro = rk::testing::reference_point_defect(yb_obj, c, m, o);
      INFO(ro.message());
      CHECK(ro.ok);
      const auto rb = rk::testing::reference_point_defect(yb_rigid, c, m, o);
      INFO(rb.message());
      CHECK_FALSE(rb.ok);
      CHECK(rb.relative_defect > 1e-3);
    }
  }
}

// Both rigid-coordinate options are invariant under p <-> q relabelling (spec §8.2, §9).
TEMPLATE_TEST_CASE_SIG("decomposition: rigid coordinates invariant under relabelling",
                       "[decomposition][relabel]", ((typename S, int D), S, D), (float, 2),
                       (float, 3), (double, 2), (double, 3)) {
  Rng g(0xdec6u + static_cast<unsigned>(D));
  for (int k = 0; k < 12; ++k) {
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    for (const auto rolling : kRolling) {
      for (const auto rigid : kRigid) {
        const rk::DecompositionOptions opt{rolling, rigid};
        const auto r = rk::testing::relabel_check(
            [opt](const auto& cc, const auto& mm) {
              const auto md = rk::decompose(cc, mm, opt).value();
              Eigen::Matrix<S, rk::core_dim(D), 1> v;
              v << md.rigid().dw_c, md.rigid().dOmega;
              return v;
            },
            c, m, 1.0, 10 * tol<S>());
        INFO(r.message);
        CHECK(r.ok);
      }
    }
  }
}

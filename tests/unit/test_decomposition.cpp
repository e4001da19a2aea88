// decomposition.hpp (theory §6, §8): reconstruct(decompose(m)) = m and back, weakened objectivity
// (exact change of the rigid coordinates under a superposed rigid motion, theory §5),
// reference-point (in)dependence and relabelling invariance of the rigid coordinates. The
// matrices B, W, P, G, T, T⁻¹ and the ranks of T are in test_matrices.cpp.
// GCC 12 at -O1 with -fsanitize=address,undefined reports a false -Wmaybe-uninitialized inside
// Eigen's AssignEvaluator.h (check_for_aliasing on fixed-size products),
// which -isystem does not silence because it is diagnosed after inlining; silence it here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include "support/catch.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/decomposition_cases.hpp"

namespace {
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
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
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

// Weakened objectivity (theory §5, §6): y[0:core) unchanged; the rigid coordinates change by
// exactly (dw + dΩ × x^c, dΩ), for Option C (dv^{p,q} -> dv^{p,q} + dw + dΩ × (x^{p,q} + r^{p,q}),
// x + r = x^c) and, by the same amount, for Option B (dΩ_B gains l × (dΩ × l)/ℓ² + (dΩ·e)e = dΩ;
// dw_B gains dw + dΩ × x^m + dΩ × (x^c − x^m)).
TEMPLATE_TEST_CASE_SIG("decomposition: superposed rigid motion changes only rigid coordinates",
                       "[decomposition][objectivity]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  constexpr int C = rk::core_dim(D);
  Rng g(0xdec3u + static_cast<unsigned>(D));
  const double rtol = 100 * tol<S>();
  for (int k = 0; k < 16; ++k) {
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const V<S, D> dw = g.vector<Vd<D>>().template cast<S>();
    const Rt<S, D> dO = g.vector<Rd<D>>().template cast<S>();
    const auto ms = rk::superpose_rigid(c, m, dw, dO);
    // the superposition itself, written out (theory §2)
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
          const auto rep = rk::check::objectivity_defect(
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

// Option C coordinates are reference-point independent, Option B's are not (theory §5); the
// objective coordinates are independent for Types 1 and 3 (theory §2, §3.6).
TEMPLATE_TEST_CASE_SIG("decomposition: reference-point (in)dependence of the coordinates",
                       "[decomposition][reference_points]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  Rng g(0xdec5u + static_cast<unsigned>(D));
  rk::check::CheckOptions o;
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
      const auto rc = rk::check::reference_point_defect(yc, c, m, o);
      INFO(rc.message());
      CHECK(rc.ok);
      CHECK(rc.trials > 0);
      const auto ro = rk::check::reference_point_defect(yb_obj, c, m, o);
      INFO(ro.message());
      CHECK(ro.ok);
      const auto rb = rk::check::reference_point_defect(yb_rigid, c, m, o);
      INFO(rb.message());
      CHECK_FALSE(rb.ok);
      CHECK(rb.relative_defect > 1e-3);
    }
  }
}

// Both rigid-coordinate options are invariant under p <-> q relabelling (theory §5, §7).
TEMPLATE_TEST_CASE_SIG("decomposition: rigid coordinates invariant under relabelling",
                       "[decomposition][relabel]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(0xdec6u + static_cast<unsigned>(D));
  for (int k = 0; k < 12; ++k) {
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    for (const auto rolling : kRolling) {
      for (const auto rigid : kRigid) {
        const rk::DecompositionOptions opt{rolling, rigid};
        const auto r = rk::check::relabel_check(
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

TEST_CASE("decomposition: mode_names label the coordinates at Modes' indices", "[decomposition]") {
  using M3 = rollkin::Modes<double, 3>;
  using M2 = rollkin::Modes<double, 2>;
  constexpr auto n3 = rollkin::mode_names<3>();
  constexpr auto n2 = rollkin::mode_names<2>();
  STATIC_REQUIRE(n3.size() == std::size_t(M3::size));
  STATIC_REQUIRE(n2.size() == std::size_t(M2::size));
  const auto name = [](const char* s) { return std::string(s); };
  CHECK(name(n3[M3::i_normal]) == "normal");
  CHECK(name(n3[M3::i_tangential + 1]) == "slide_2");
  CHECK(name(n3[M3::i_rolling]) == "roll_1");
  CHECK(name(n3[M3::i_twist]) == "twist");
  CHECK(name(n3[M3::i_translation + 2]) == "wc_z");
  CHECK(name(n3[M3::i_rotation]) == "omega_x");
  CHECK(name(n2[M2::i_tangential]) == "slide");
  CHECK(name(n2[M2::i_rolling]) == "roll");
  CHECK(name(n2[M2::i_translation + 1]) == "wc_y");
  CHECK(name(n2[M2::i_rotation]) == "omega");
}

// testing.hpp, testing/catch2.hpp: the objectivity toolkit itself (rollkin::check) — near(),
// objectivity_defect, reference_point_defect, relabel_check, shift_reference_points (on Contact
// and SphereContact, with `auto&` measures), the reports' messages, the Catch2 matcher IsNear
// and the ROLLKIN_CHECK_* macros (their failure text: ctest toolkit.catch2_failure_message).

#include "support/catch.hpp"

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"
#include <rollkin/testing/catch2.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

namespace {

namespace rk = rollkin;
namespace rt = rollkin::check;

template <class S, int D>
using V = rk::Vec<S, D>;
template <class S, int D>
using Mt = rk::Mat<S, D>;
template <class S, int D>
using Rv = rk::Rot<S, D>;

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

template <class S, int D>
V<S, D> rot_x(const Rv<S, D>& w, const V<S, D>& x) {
  if constexpr (D == 2) {
    return V<S, D>(-w(0) * x(1), w(0) * x(0));
  } else {
    return w.cross(x);
  }
}

template <class S, int D>
rk::PairMotion<S, D> random_motion(rt::Random& rng) {
  return rk::PairMotion<S, D>{rng.template vector<V<S, D>>(), rng.template vector<V<S, D>>(),
                              rng.template vector<Rv<S, D>>(), rng.template vector<Rv<S, D>>()};
}

/// Disks/spheres ρp = 1, ρq = 2, off-centre reference points, normal (3,4,(12))/|·|.
template <class S, int D>
rk::Contact<S, D> test_contact() {
  V<S, D> n;
  if constexpr (D == 2) {
    n << S(0.6), S(0.8);
  } else {
    n << S(3) / S(13), S(4) / S(13), S(12) / S(13);
  }
  const Mt<S, D> P = Mt<S, D>::Identity() - n * n.transpose();
  const V<S, D> xc = V<S, D>::Constant(S(0.25));
  const V<S, D> ep = V<S, D>::Constant(S(0.1));
  const auto c = rk::make_contact(V<S, D>(xc - n + ep), V<S, D>(xc + S(2) * n - ep), xc, n,
                                  Mt<S, D>(-P), Mt<S, D>(-P / S(2)));
  REQUIRE(c.ok());
  return c.value();
}

}  // namespace

// ---- near() -------------------------------------------------------------------------------

TEST_CASE("toolkit: near() is relative away from zero, with an exact boundary", "[toolkit][near]") {
  // |6 − 8| = 2 = 0.25 · max(6, 8): allowed exactly at rel = 0.25, not just below
  const auto r = rt::near(6.0, 8.0, 0.25);
  CHECK(r.ok);
  CHECK(r.max_error == 2.0);
  CHECK(r.allowed == 2.0);
  const auto below = rt::near(6.0, 8.0, std::nextafter(0.25, 0.0));
  CHECK_FALSE(below.ok);
  CHECK(below.max_error == 2.0);
  CHECK(below.allowed < 2.0);
  // symmetric in its arguments (relative to the larger of the two)
  CHECK(rt::near(8.0, 6.0, 0.25).ok);
  CHECK_FALSE(rt::near(8.0, 6.0, std::nextafter(0.25, 0.0)).ok);
  // relative: the same tolerance accepts a large absolute error for large values
  CHECK(rt::near(1e6, 1e6 + 1.0, 1e-6).ok);
  CHECK_FALSE(rt::near(1.0, 2.0, 1e-6).ok);
  // the absolute floor wins when it is larger: max(abs, rel · scale)
  const auto a = rt::near(6.0, 8.0, 0.1, 2.0);
  CHECK(a.ok);
  CHECK(a.allowed == 2.0);
}

TEST_CASE("toolkit: near() is absolute near zero", "[toolkit][near]") {
  // rel alone cannot accept any error against 0 (0·rel·1e-13 ≈ 1e-19)
  CHECK_FALSE(rt::near(0.0, 1e-13, 1e-6).ok);
  const auto r = rt::near(0.0, 1e-13, 1e-6, 1e-13);
  CHECK(r.ok);
  CHECK(r.max_error == 1e-13);
  CHECK(r.allowed == 1e-13);
  CHECK_FALSE(rt::near(0.0, 1e-13, 1e-6, std::nextafter(1e-13, 0.0)).ok);
  CHECK(rt::near(0.0, 0.0, 0.0).ok);  // exact zero equals zero with no tolerance at all
  CHECK(rt::near(1.5, 1.5, 0.0).ok);
  CHECK_FALSE(rt::near(1.5, std::nextafter(1.5, 2.0), 0.0).ok);
}

TEST_CASE("toolkit: near() on vectors uses the max norm and reports error, allowance, values",
          "[toolkit][near]") {
  const Eigen::Vector3d a(1, 6, -3), b(1, 8, -3);
  const auto r = rt::near(a, b, 0.25);
  CHECK(r.ok);
  CHECK(r.max_error == 2.0);
  CHECK(r.allowed == 2.0);  // 0.25 · ‖b‖∞
  const auto f = rt::near(a, b, 0.2);
  CHECK_FALSE(f.ok);
  CHECK(contains(f.message, "NOT near"));
  CHECK(contains(f.message, "max error 2"));
  CHECK(contains(f.message, "allowed 1.6"));
  CHECK(contains(f.message, "a = [1, 6, -3]"));
  CHECK(contains(f.message, "b = [1, 8, -3]"));
  CHECK(static_cast<bool>(r));
  CHECK_FALSE(static_cast<bool>(f));
  // matrices are compared entry-wise; float inputs work and are compared in double
  const Eigen::Matrix2f A = Eigen::Matrix2f::Identity(), B = Eigen::Matrix2f::Identity() * 1.5f;
  CHECK_FALSE(rt::near(A, B, 0.3).ok);
  CHECK(rt::near(A, B, 0.34).ok);
  // Checked<T> inputs use their (fallback) value
  const rk::Checked<Eigen::Vector3d> ch(b, rk::Status::singular_curvature_sum);
  CHECK(rt::near(ch, b, 0.0).ok);
}

TEST_CASE("toolkit: near() rejects different sizes", "[toolkit][near]") {
  const auto r = rt::near(Eigen::Vector3d(1, 2, 3), Eigen::Vector2d(1, 2), 1.0, 1.0);
  CHECK_FALSE(r.ok);
  CHECK(contains(r.message, "sizes differ: 3 vs 2"));
  const auto s = rt::near(1.0, Eigen::Vector2d(1, 1), 1.0, 1.0);
  CHECK_FALSE(s.ok);
  CHECK(contains(s.message, "sizes differ: 1 vs 2"));
}

TEST_CASE("toolkit: near() treats NaN and infinity as failure (scalars)", "[toolkit][near][nan]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_FALSE(rt::near(nan, 1.0, 1.0, 1e300).ok);
  CHECK_FALSE(rt::near(1.0, nan, 1.0, 1e300).ok);
  CHECK_FALSE(rt::near(nan, nan, 1.0, 1e300).ok);
  CHECK_FALSE(rt::near(nan, 1.0, 1.0, 1e300).max_error <= 1e300);
  CHECK_FALSE(rt::near(inf, 0.0, 0.0, 1e300).ok);  // absolute tolerance only
}

// Regression test: before the fix `r.ok = std::isfinite(r.max_error) && ...` an infinite value
// passed any positive relative tolerance.
TEST_CASE("toolkit: near() with a relative tolerance treats an infinite value as failure",
          "[toolkit][near][inf]") {
  // allowed = rel · max(‖a‖∞, ‖b‖∞) is infinite when one value is: inf was "near" 0.
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_FALSE(rt::near(inf, 0.0, 1e-12).ok);
  CHECK_FALSE(rt::near(0.0, inf, 1e-12).ok);
  CHECK_FALSE(rt::near(Eigen::Vector2d(1, inf), Eigen::Vector2d(1, 2), 1e-12).ok);
}

// Regression test: before detail::inf_norm used `maxCoeff<Eigen::PropagateNaN>()`, a NaN after
// the first entry was ignored.
TEST_CASE("toolkit: near() treats NaN as failure at any position of a vector",
          "[toolkit][near][nan]") {
  // A NaN entry after the first was dropped by ‖·‖∞ (Eigen's maxCoeff ignores NaN operands
  // after the first), so near() reported "max error 0" and passed.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d a(1, nan, 0), b(1, 0, 0);
  const Eigen::Vector4d c4(0, 0, 0, nan), z4 = Eigen::Vector4d::Zero();
  const Eigen::Vector3d first(nan, 0, 0);
  CHECK_FALSE(rt::near(first, b, 1e-12).ok);  // NaN first
  CHECK_FALSE(rt::near(a, b, 1e-12).ok);      // NaN in the middle
  CHECK_FALSE(rt::near(b, a, 1e-12).ok);
  CHECK_FALSE(rt::near(c4, z4, 1.0, 1.0).ok);  // NaN last, generous tolerances
  CHECK_FALSE(rt::near(c4, c4, 1.0, 1.0).ok);
  // ... and so an objectivity check of a measure that returns NaN must not pass
  const auto c = test_contact<double, 3>();
  rt::Random rng(7);
  const auto m = random_motion<double, 3>(rng);
  const auto rep = rt::objectivity_defect(
      [nan](const rk::Contact<double, 3>& cc, const rk::PairMotion<double, 3>& mm) {
        return Eigen::Vector2d(rk::normal_deformation(cc, mm), nan);
      },
      c, m);
  INFO(rep.message());
  CHECK_FALSE(rep.ok);
}

// ---- objectivity_defect ----------------------------------------------------------------

TEMPLATE_TEST_CASE_SIG("toolkit: objectivity_defect flags du^q.t with the exact change and "
                       "passes du^def.t",
                       "[toolkit][objectivity]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const auto c = test_contact<S, D>();
  rt::Random rng(11);
  const auto m = random_motion<S, D>(rng);
  const V<S, D> t = rk::tangent_basis(c.n()).t1();
  const auto bad = [t](const rk::Contact<S, D>&, const rk::PairMotion<S, D>& mm) { return mm.du_q.dot(t); };
  const auto good = [t](const rk::Contact<S, D>& cc, const rk::PairMotion<S, D>& mm) {
    const V<S, D> d = mm.du_q - mm.du_p + rot_x<S, D>(mm.dth_q, cc.r_q()) - rot_x<S, D>(mm.dth_p, cc.r_p());
    return d.dot(t);
  };
  const auto rb = rt::objectivity_defect(bad, c, m);
  INFO(rb.message());
  CHECK_FALSE(rb.ok);
  CHECK(rb.relative_defect > 0.1);
  CHECK(contains(rb.message(), "NOT objective"));
  CHECK(rb.tolerance == rt::default_tolerance<S>());
  CHECK(rb.trials == rt::CheckOptions{}.trials + 2);
  // the reported worst case is consistent: f(after) − f(before) = (dw + dΩ × x^q)·t
  const double predicted = static_cast<double>((rb.dw + rot_x<S, D>(rb.dOmega, c.x_q())).dot(t));
  REQUIRE(rb.after.size() == 1);
  CHECK(rt::near(rb.after(0) - rb.before(0), predicted, 1e-3, 1e-3 * rt::default_tolerance<S>()).ok);
  CHECK(rt::near(std::abs(predicted), rb.max_defect, 1e-3).ok);
  CHECK(rt::near(rt::rigid_motion_change(bad, c, m, rb.dw, rb.dOmega), Eigen::VectorXd::Constant(1, predicted),
                 rt::default_tolerance<S>(), 10 * rt::default_tolerance<S>()).ok);

  const auto rg = rt::objectivity_defect(good, c, m);
  INFO(rg.message());
  CHECK(rg.ok);
  CHECK(rg.relative_defect < rt::default_tolerance<S>());
  CHECK(contains(rg.message(), "objective"));
  CHECK_FALSE(contains(rg.message(), "NOT objective"));
  // a user tolerance is honoured
  rt::CheckOptions o;
  o.tolerance = 10.0;
  const auto rl = rt::objectivity_defect(bad, c, m, o);
  CHECK(rl.tolerance == 10.0);
  CHECK(rl.ok);
}

TEMPLATE_TEST_CASE_SIG("toolkit: objectivity_defect is deterministic per seed, seeds differ",
                       "[toolkit][objectivity][seed]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const auto c = test_contact<S, D>();
  rt::Random rng(12);
  const auto m = random_motion<S, D>(rng);
  const V<S, D> t = rk::tangent_basis(c.n()).t1();
  const auto bad = [t](const rk::Contact<S, D>&, const rk::PairMotion<S, D>& mm) { return mm.du_q.dot(t); };
  rt::CheckOptions o1, o2;
  o1.seed = 1;
  o2.seed = 2;
  const auto a = rt::objectivity_defect(bad, c, m, o1);
  const auto b = rt::objectivity_defect(bad, c, m, o1);
  const auto d = rt::objectivity_defect(bad, c, m, o2);
  CHECK(a.dw == b.dw);
  CHECK(a.dOmega == b.dOmega);
  CHECK(a.relative_defect == b.relative_defect);
  CHECK(a.max_defect == b.max_defect);
  CHECK(a.after == b.after);
  CHECK(a.dw != d.dw);
  CHECK(a.relative_defect != d.relative_defect);
  // the default seed is fixed (never time): two default runs agree too
  const auto e = rt::objectivity_defect(bad, c, m);
  const auto f = rt::objectivity_defect(bad, c, m);
  CHECK(e.dw == f.dw);
  CHECK(rt::CheckOptions{}.seed == 20261212u);
  // the scales are honoured: |dw|∞ ≤ translation_scale, |dΩ|∞ ≤ rotation_scale
  rt::CheckOptions o;
  o.translation_scale = 5.0;
  o.rotation_scale = 0.01;
  const auto g = rt::objectivity_defect(bad, c, m, o);
  // (dw_c is the drawn translation at the contact; dw = dw_c − dΩ × x^c is superpose_rigid's)
  CHECK(static_cast<double>(g.dw_c.cwiseAbs().maxCoeff()) <= 5.0);
  CHECK(static_cast<double>(g.dw_c.cwiseAbs().maxCoeff()) > 0.5);
  CHECK(rt::near(g.dw, V<S, D>(g.dw_c - rot_x<S, D>(g.dOmega, c.x_c())), rt::default_tolerance<S>(), rt::default_tolerance<S>()).ok);
  CHECK(static_cast<double>(g.dOmega.cwiseAbs().maxCoeff()) <= 0.01 * (1 + 1e-6));
}

TEST_CASE("toolkit: objectivity_defect always tries a pure spin about n and a pure translation",
          "[toolkit][objectivity][spin]") {
  const auto c = test_contact<double, 3>();
  rt::Random rng(13);
  const auto m = random_motion<double, 3>(rng);
  using C = rk::Contact<double, 3>;
  using PM = rk::PairMotion<double, 3>;
  rt::CheckOptions none;
  none.trials = 0;  // only the two special trials
  const auto spin = rt::objectivity_defect([](const C& cc, const PM& mm) { return mm.dth_p.dot(cc.n()); }, c, m, none);
  CHECK_FALSE(spin.ok);
  CHECK(spin.trials == 2);
  CHECK(spin.dw_c == Eigen::Vector3d::Zero());
  CHECK(rt::near(spin.dOmega.cross(c.n()), Eigen::Vector3d::Zero(), 0, 1e-15).ok);  // ∥ n
  const auto trans = rt::objectivity_defect([](const C&, const PM& mm) { return mm.du_p; }, c, m, none);
  CHECK_FALSE(trans.ok);
  CHECK(trans.dOmega == Eigen::Vector3d::Zero());
  // the tangential part of dθ^p is moved by neither special trial, but by random ones
  const auto tang = [](const C& cc, const PM& mm) { return Eigen::Vector3d(cc.projector() * mm.dth_p); };
  CHECK(rt::objectivity_defect(tang, c, m, none).ok);
  CHECK_FALSE(rt::objectivity_defect(tang, c, m).ok);
}

// ---- reference_point_defect, shift_reference_points ------------------------------------

TEMPLATE_TEST_CASE_SIG("toolkit: reference_point_defect flags Type 2, passes Type 3, "
                       "shift_reference_points keeps the physical motion",
                       "[toolkit][reference-points]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const auto c = test_contact<S, D>();
  rt::Random rng(14);
  const auto m = random_motion<S, D>(rng);
  using C = rk::Contact<S, D>;
  using PM = rk::PairMotion<S, D>;
  const V<S, D> t = rk::tangent_basis(c.n()).t1();
  const auto t2 = rt::reference_point_defect([t](const C& cc, const PM& mm) { return rk::rolling_type2(cc, mm, t); }, c, m);
  INFO(t2.message());
  CHECK_FALSE(t2.ok);
  CHECK(t2.relative_defect > 1e-2);
  const double half = static_cast<double>(c.l().norm()) / 2;
  CHECK(static_cast<double>(t2.dw.cwiseAbs().maxCoeff()) <= half);
  CHECK(static_cast<double>(t2.shift_q.cwiseAbs().maxCoeff()) <= half);
  const auto t3 = rt::reference_point_defect([](const C& cc, const PM& mm) { return rk::rolling_type3(cc, mm); }, c, m);
  INFO(t3.message());
  CHECK(t3.ok);
  CHECK(t3.trials > 0);
  // determinism
  const auto t2b = rt::reference_point_defect([t](const C& cc, const PM& mm) { return rk::rolling_type2(cc, mm, t); }, c, m);
  CHECK(t2b.dw == t2.dw);
  CHECK(t2b.shift_q == t2.shift_q);

  const V<S, D> sp = (S(0.3) * rng.template vector<V<S, D>>()).eval();
  const V<S, D> sq = (S(0.3) * rng.template vector<V<S, D>>()).eval();
  const auto [cc, mm] = rt::shift_reference_points(c, m, sp, sq);
  CHECK(rt::near(cc.x_p(), V<S, D>(c.x_p() + sp), 0, 0).ok);
  CHECK(rt::near(cc.x_q(), V<S, D>(c.x_q() + sq), 0, 0).ok);
  CHECK(cc.x_c() == c.x_c());
  CHECK(cc.n() == c.n());
  CHECK(rt::near(mm.du_p, V<S, D>(m.du_p + rot_x<S, D>(m.dth_p, sp)), rt::default_tolerance<S>(), rt::default_tolerance<S>()).ok);
  CHECK(mm.dth_p == m.dth_p);
  CHECK(mm.dth_q == m.dth_q);
  // material velocities at the contact are unchanged
  const double tl = rt::default_tolerance<S>();
  CHECK(rt::near(rk::contact_velocity_p(cc, mm), rk::contact_velocity_p(c, m), tl, tl * 10).ok);
  CHECK(rt::near(rk::contact_velocity_q(cc, mm), rk::contact_velocity_q(c, m), tl, tl * 10).ok);
  // an invalid shift (coincident reference points) throws from the checked factory
  CHECK_THROWS_AS(rt::shift_reference_points(c, m, V<S, D>::Zero(), V<S, D>(c.x_p() - c.x_q())), rk::Error);
}

// ---- relabel_check ---------------------------------------------------------------------

TEMPLATE_TEST_CASE_SIG("toolkit: relabel_check sign semantics of theory 7", "[toolkit][relabel]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const auto c = test_contact<S, D>();
  rt::Random rng(15);
  const auto m = random_motion<S, D>(rng);
  using C = rk::Contact<S, D>;
  using PM = rk::PairMotion<S, D>;
  const auto def = [](const C& cc, const PM& mm) { return rk::deformation(cc, mm); };
  const auto rot = [](const C& cc, const PM& mm) { return rk::relative_rotation(cc, mm); };
  const auto nd = [](const C& cc, const PM& mm) { return rk::normal_deformation(cc, mm); };
  const auto t3 = [](const C& cc, const PM& mm) { return rk::rolling_type3(cc, mm); };
  const auto t1n = [](const C& cc, const PM& mm) { return rk::rolling_type1_cross_n(cc, mm); };
  CHECK(rt::relabel_check(def, c, m, -1.0).ok);
  CHECK_FALSE(rt::relabel_check(def, c, m, +1.0).ok);
  CHECK(rt::relabel_check(rot, c, m, -1.0).ok);
  CHECK_FALSE(rt::relabel_check(rot, c, m, +1.0).ok);
  CHECK(rt::relabel_check(nd, c, m, +1.0).ok);
  CHECK_FALSE(rt::relabel_check(nd, c, m, -1.0).ok);
  CHECK(rt::relabel_check(t3, c, m, +1.0).ok);
  CHECK_FALSE(rt::relabel_check(t3, c, m, -1.0).ok);
  CHECK(rt::relabel_check(t1n, c, m, +1.0).ok);
  if constexpr (D == 3) {
    const auto tw = [](const C& cc, const PM& mm) { return rk::twist(cc, mm); };
    const auto twv = [](const C& cc, const PM& mm) { return rk::twist_vector(cc, mm); };
    CHECK(rt::relabel_check(tw, c, m, +1.0).ok);
    CHECK(rt::relabel_check(twv, c, m, -1.0).ok);
    CHECK_FALSE(rt::relabel_check(twv, c, m, +1.0).ok);
  }
  // a measure that is neither even nor odd fails both
  const auto dup = [](const C&, const PM& mm) { return mm.du_p; };
  CHECK_FALSE(rt::relabel_check(dup, c, m, +1.0).ok);
  CHECK_FALSE(rt::relabel_check(dup, c, m, -1.0).ok);
}

// ---- Catch2 adapter ----------------------------------------------------------------------

TEST_CASE("toolkit: Catch2 matcher IsNear", "[toolkit][catch2][matcher]") {
  const Eigen::Vector3d a(1, 2, 3);
  const Eigen::Vector3d b = a + Eigen::Vector3d::Constant(1e-14);
  REQUIRE_THAT(b, rt::IsNear(a, 1e-12));
  REQUIRE_THAT(2.0 + 1e-15, rt::IsNear(2.0, 1e-12));
  REQUIRE_THAT(1e-14, rt::IsNear(0.0, 0.0, 1e-13));  // absolute near zero
  CHECK_THAT(b, !rt::IsNear(Eigen::Vector3d(1, 2, 4), 1e-3));
  CHECK_THAT(1.0, !rt::IsNear(1.1, 1e-3));
  // an Eigen expression as the expected value
  REQUIRE_THAT(Eigen::Vector3d(2, 4, 6), rt::IsNear(a + a, 0.0));
  // the matcher's own verdict and description
  const auto mt = rt::IsNear(a, 1e-12);
  CHECK(mt.match(b));
  CHECK_FALSE(mt.match(Eigen::Vector3d(1, 2, 4)));
  CHECK(contains(mt.describe(), "max error 1"));
  CHECK(contains(mt.describe(), "NOT near"));
  // float
  REQUIRE_THAT(Eigen::Vector2f(1.0f, 2.0f), rt::IsNear(Eigen::Vector2f(1.0f, 2.00001f), 1e-4));
}

TEMPLATE_TEST_CASE_SIG("toolkit: ROLLKIN_CHECK_OBJECTIVE / ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT pass",
                       "[toolkit][catch2][macros]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const auto c = test_contact<S, D>();
  rt::Random rng(16);
  const auto m = random_motion<S, D>(rng);
  using C = rk::Contact<S, D>;
  using PM = rk::PairMotion<S, D>;
  ROLLKIN_CHECK_OBJECTIVE([](const C& cc, const PM& mm) { return rk::rolling_type3(cc, mm); }, c, m);
  rt::CheckOptions o;
  o.trials = 8;
  o.seed = 99;
  ROLLKIN_CHECK_OBJECTIVE([](const C& cc, const PM& mm) { return rk::deformation(cc, mm); }, c, m, o);
  ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT([](const C& cc, const PM& mm) { return rk::rolling_type3(cc, mm); }, c, m);
  ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT([](const C& cc, const PM& mm) { return rk::deformation(cc, mm); }, c, m, o);
}

// [!shouldfail]: these test cases pass only if the macro makes them fail.
TEST_CASE("toolkit: ROLLKIN_CHECK_OBJECTIVE fails for a non-objective measure",
          "[toolkit][catch2][macros][!shouldfail]") {
  const auto c = test_contact<double, 3>();
  rt::Random rng(17);
  const auto m = random_motion<double, 3>(rng);
  ROLLKIN_CHECK_OBJECTIVE([](const rk::Contact<double, 3>& cc, const rk::PairMotion<double, 3>& mm) {
    return rk::tangential_average(cc, mm, rk::tangent_basis(cc.n()).t1());
  }, c, m);
}

TEST_CASE("toolkit: ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT fails for Type 2",
          "[toolkit][catch2][macros][!shouldfail]") {
  const auto c = test_contact<double, 2>();
  rt::Random rng(18);
  const auto m = random_motion<double, 2>(rng);
  ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT([](const rk::Contact<double, 2>& cc, const rk::PairMotion<double, 2>& mm) {
    return rk::rolling_type2(cc, mm, rk::tangent_basis(cc.n()).t1());
  }, c, m);
}

// ---- SphereContact, `auto&` measures, the messages ----------------------------------------

namespace {
/// Spheres/disks ρp = 1, ρq = 2 with a normal off the axes, as a SphereContact.
template <class S, int D>
rk::SphereContact<S, D> test_sphere_contact() {
  V<S, D> n;
  if constexpr (D == 2) {
    n << S(0.6), S(0.8);
  } else {
    n << S(3) / S(13), S(4) / S(13), S(12) / S(13);
  }
  const V<S, D> xp = V<S, D>::Constant(S(0.25));
  const auto c = rk::make_sphere_contact(xp, V<S, D>(xp + S(2.9) * n), S(1), S(2));
  REQUIRE(c.ok());
  return c.value();
}
/// Type 3 of spheres written by hand from the radii (theory §3.6): R* (dθ^rel × n) + ½ (ρp−ρq)/(ρp+ρq) P du^def.
template <class Cn, class M>
auto type3_from_radii(const Cn& sc, const M& mm) {
  using S = typename Cn::Scalar;
  constexpr int D = Cn::Dim;
  const S rp = sc.rho_p(), rq = sc.rho_q();
  const V<S, D> n = sc.n();
  const V<S, D> d = mm.du_q - mm.du_p + rot_x<S, D>(mm.dth_q, sc.r_q()) - rot_x<S, D>(mm.dth_p, sc.r_p());
  const V<S, D> pd = d - n * n.dot(d);
  const Rv<S, D> rel = mm.dth_q - mm.dth_p;
  V<S, D> rel_x_n;
  if constexpr (D == 2) {
    rel_x_n << -rel(0) * n(1), rel(0) * n(0);  // (ω e3) × n
  } else {
    rel_x_n = rel.cross(n);
  }
  return V<S, D>(rp * rq / (rp + rq) * rel_x_n + S(0.5) * (rp - rq) / (rp + rq) * pd);
}
/// Iwashita–Oda-type mean surface velocity from the lever arms: not objective for ρp ≠ ρq.
template <class Cn, class M>
auto mean_surface_rotation(const Cn& sc, const M& mm) {
  using S = typename Cn::Scalar;
  constexpr int D = Cn::Dim;
  return V<S, D>((rot_x<S, D>(mm.dth_p, sc.r_p()) + rot_x<S, D>(mm.dth_q, sc.r_q())) / S(2));
}

template <class F, class C, class M, class = void>
struct has_reference_point_check : std::false_type {};
template <class F, class C, class M>
struct has_reference_point_check<
    F, C, M, std::void_t<decltype(rt::reference_point_defect(std::declval<F>(), std::declval<const C&>(), std::declval<const M&>()))>>
    : std::true_type {};
}  // namespace

TEMPLATE_TEST_CASE_SIG("toolkit: the checks take a SphereContact: a measure written with the radii, no adapter",
                       "[toolkit][spheres]", ((typename S, int D), S, D), (double, 2), (double, 3)) {
  const auto sc = test_sphere_contact<S, D>();
  rt::Random rng(21);
  const auto m = random_motion<S, D>(rng);
  const auto by_radii = [](auto& cc, auto& mm) { return type3_from_radii(cc, mm); };
  // the hand formula is rollkin's Type 3 (so the measure is the one we think it is) ...
  CHECK(rt::near(by_radii(sc, m), rk::rolling_type3(sc.contact(), m).value(), 1e-12, 1e-15).ok);
  // ... objective, on the sphere contact itself
  const auto r3 = rt::objectivity_defect(by_radii, sc, m);
  INFO(r3.message());
  CHECK(r3.ok);
  CHECK(r3.trials == rt::CheckOptions{}.trials + 2);
  // the same superposed motions as on the general contact: the same worst draw, same defect size
  const auto rg = rt::objectivity_defect([](auto& cc, auto& mm) { return rk::rolling_type3(cc, mm); }, sc.contact(), m);
  CHECK(r3.relative_defect < rt::default_tolerance<S>());
  CHECK(rg.relative_defect < rt::default_tolerance<S>());
  // a non-objective measure on the sphere contact is flagged, with the contact of the worst case
  const auto bad = rt::objectivity_defect([](auto& cc, auto& mm) { return mean_surface_rotation(cc, mm); }, sc, m);
  INFO(bad.message());
  CHECK_FALSE(bad.ok);
  CHECK(bad.relative_defect > 1e-2);
  CHECK(bad.contact.x_c() == sc.contact().x_c());
  // rigid_motion_change: the change under the reported worst motion is the reported defect
  const Eigen::VectorXd ch = rt::rigid_motion_change([](auto& cc, auto& mm) { return mean_surface_rotation(cc, mm); },
                                                     sc, m, bad.dw, bad.dOmega);
  CHECK(rt::near(rt::detail::inf_norm(ch), bad.max_defect, 1e-6).ok);
  // relabelling swaps the radii: ρp − ρq changes sign, Type 3 (by radii and rollkin's) does not,
  // du^def does
  const auto diff = [](auto& cc, auto&) { return cc.rho_p() - cc.rho_q(); };
  CHECK(rt::relabel_check(diff, sc, m, -1.0).ok);
  CHECK_FALSE(rt::relabel_check(diff, sc, m, +1.0).ok);
  CHECK(rt::relabel_check(by_radii, sc, m, +1.0).ok);
  CHECK_FALSE(rt::relabel_check(by_radii, sc, m, -1.0).ok);
  CHECK(rt::relabel_check([](auto& cc, auto& mm) { return rk::deformation(cc, mm); }, sc, m, -1.0).ok);
  // the Catch2 macro takes it too
  ROLLKIN_CHECK_OBJECTIVE(by_radii, sc, m);
  // reference points: a SphereContact's are its centres, so the check is not offered for it
  // (compile-time), and is for the general contact
  using PM = rk::PairMotion<S, D>;
  STATIC_REQUIRE(!has_reference_point_check<decltype(by_radii), rk::SphereContact<S, D>, PM>::value);
  STATIC_REQUIRE(has_reference_point_check<decltype(by_radii), rk::Contact<S, D>, PM>::value);
}

TEST_CASE("toolkit: measures taking `auto&` work in every check (they get lvalues)", "[toolkit][auto-ref]") {
  const auto c = test_contact<double, 3>();
  rt::Random rng(22);
  const auto m = random_motion<double, 3>(rng);
  // (a non-const reference would not bind to the relabelled temporaries: this test compiles
  // only because every check passes named values)
  const auto t3 = [](auto& cc, auto& mm) { return rk::rolling_type3(cc, mm); };
  const auto def = [](auto& cc, auto& mm) { return rk::deformation(cc, mm); };
  CHECK(rt::objectivity_defect(t3, c, m).ok);
  CHECK(rt::reference_point_defect(t3, c, m).ok);
  CHECK(rt::relabel_check(t3, c, m, +1.0).ok);
  CHECK(rt::relabel_check(def, c, m, -1.0).ok);
  CHECK(rt::near(rt::rigid_motion_change(def, c, m, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3)),
                 Eigen::VectorXd::Zero(3), 0, 1e-13).ok);
  ROLLKIN_CHECK_OBJECTIVE(t3, c, m);
  ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT(t3, c, m);
  const auto sc = test_sphere_contact<double, 3>();
  CHECK(rt::relabel_check(t3, sc, m, +1.0).ok);
  CHECK(rt::objectivity_defect(t3, sc, m).ok);
}

TEST_CASE("toolkit: the report's message names the seed and the worst superposed motion", "[toolkit][message]") {
  const auto c = test_contact<double, 3>();
  rt::Random rng(23);
  const auto m = random_motion<double, 3>(rng);
  using C = rk::Contact<double, 3>;
  using PM = rk::PairMotion<double, 3>;
  const auto avg = [](const C& cc, const PM& mm) { return rk::tangential_average(cc, mm, rk::tangent_basis(cc.n()).t1()); };
  rt::CheckOptions o;
  o.seed = 4242;
  const auto rep = rt::objectivity_defect(avg, c, m, o);
  const std::string msg = rep.message();
  INFO(msg);
  REQUIRE_FALSE(rep.ok);
  CHECK(contains(msg, "NOT objective: relative defect "));
  CHECK(contains(msg, "66 trials, seed 4242)"));
  CHECK(rep.seed == 4242u);
  REQUIRE(rep.worst_trial >= 1);
  REQUIRE(rep.worst_trial <= 66);
  CHECK(contains(msg, "worst superposed rigid motion: trial " + std::to_string(rep.worst_trial) + " ("));
  // the printed motion is the reported one: rotation, its spin about n, translation at x^c and at the origin
  CHECK(contains(msg, "rotation dOmega = " + rt::detail::to_string(rt::flatten(rep.dOmega), 6)));
  std::ostringstream spin;
  spin.precision(6);
  spin << "(spin about n " << rep.dOmega.dot(c.n()) << ")";
  CHECK(contains(msg, spin.str()));
  CHECK(contains(msg, "translation dw_c = " + rt::detail::to_string(rt::flatten(rep.dw_c), 6) + " at x^c"));
  CHECK(contains(msg, "(dw = " + rt::detail::to_string(rt::flatten(rep.dw), 6) + " at the origin)"));
  CHECK(contains(msg, "before = " + rt::detail::to_string(rep.before)));
  CHECK(contains(msg, "after  = " + rt::detail::to_string(rep.after)));
  // the trial number locates the draw: the first `worst_trial` draws of the seed contain it
  if (rep.worst_trial <= o.trials) {
    rt::CheckOptions first = o;
    first.trials = rep.worst_trial;
    CHECK(rt::objectivity_defect(avg, c, m, first).relative_defect >= rep.relative_defect);
  }
  // the special draws are named: only a spin about n moves dθ^p·n
  rt::CheckOptions none;
  none.trials = 0;
  const auto sp = rt::objectivity_defect([](const C& cc, const PM& mm) { return mm.dth_p.dot(cc.n()); }, c, m, none);
  CHECK(contains(sp.message(), "trial 1 (pure spin about n)"));
  CHECK(sp.worst_draw == std::string("pure spin about n"));
  const auto tr = rt::objectivity_defect([](const C&, const PM& mm) { return mm.du_p; }, c, m, none);
  CHECK(contains(tr.message(), "(pure translation)"));
  // the stream operator prints the message (Catch2 shows it as the expansion of a failed check)
  std::ostringstream os;
  os << rep;
  CHECK(os.str() == msg);
  CHECK_FALSE(static_cast<bool>(rep));
  // the reference-point check names the worst shifts
  const auto t2 = rt::reference_point_defect([](const C& cc, const PM& mm) { return rk::rolling_type2_vector(cc, mm); }, c, m);
  REQUIRE_FALSE(t2.ok);
  CHECK(contains(t2.message(), "NOT reference-point independent"));
  CHECK(contains(t2.message(), "worst shift of the reference points: trial " + std::to_string(t2.worst_trial) +
                                   ": s_p = " + rt::detail::to_string(rt::flatten(t2.dw), 6) +
                                   ", s_q = " + rt::detail::to_string(rt::flatten(t2.shift_q), 6)));
}

// Not run by default ([.]): ctest toolkit.catch2_failure_message runs it and checks that Catch2
// prints the user's expression and the report (tests/CMakeLists.txt).
TEST_CASE("toolkit: failure message of the Catch2 macros", "[.][toolkit-failure-message]") {
  const auto c = test_contact<double, 3>();
  rt::Random rng(24);
  const auto m = random_motion<double, 3>(rng);
  const auto my_rolling = [](auto& cc, auto& mm) { return rk::tangential_average(cc, mm, rk::tangent_basis(cc.n()).t1()); };
  ROLLKIN_CHECK_OBJECTIVE(my_rolling, c, m);
  ROLLKIN_CHECK_REFERENCE_POINT_INDEPENDENT([](auto& cc, auto& mm) { return rk::rolling_type2_vector(cc, mm); }, c, m);
}

// rolling_type2.hpp, Type 2 rolling (theory §3.7, §4, §8, §11): an independent implementation
// of the raw eq. (8), the seed's typo, symmetries, the exact identity Type 2 = −Type 3 and its
// failures, the Type 2 vector and its tangent basis, and the normal direction.

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>

#include "support/catch.hpp"
#include "support/contact_pairs.hpp"
#include "support/independent_helpers.hpp"

namespace {

namespace rk = rollkin;
namespace rt = rollkin::check;

template <class S, int D>
using V = rk::Vec<S, D>;
template <class S, int D>
using Mt = rk::Mat<S, D>;
template <class S, int D>
using Rv = rk::Rot<S, D>;
template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;

template <class S>
double tol() {
  return rt::default_tolerance<S>();
}

/// Random unit tangent: cos φ t1 + sin φ t2 of an own basis of the tangent plane.
template <class S, int D>
V<S, D> random_tangent(const V<S, D>& n, rt::Random& rng) {
  if constexpr (D == 2) {
    return S(rng.uniform() < 0 ? -1 : 1) * V<S, D>(-n(1), n(0));
  } else {
    V<S, D> a = random_unit<S, D>(rng);
    a -= a.dot(n) * n;
    while (a.norm() < S(0.2)) {
      a = random_unit<S, D>(rng);
      a -= a.dot(n) * n;
    }
    return a / a.norm();
  }
}

template <class S, int D>
Mt<S, D> sphere_K(S rho, const V<S, D>& n) {  // own: K = −P/ρ (theory §1; ρ < 0: a cup)
  return (-(Mt<S, D>::Identity() - n * n.transpose()) / rho).eval();
}

// ---- independent reference implementation of the raw eq. (8) ---------------------------

template <class S, int D>
V3<S> e3v(const V<S, D>& a) {
  if constexpr (D == 2) {
    return V3<S>(a(0), a(1), S(0));
  } else {
    return a;
  }
}
template <class S, int D>
V3<S> e3r(const Rv<S, D>& w) {
  if constexpr (D == 2) {
    return V3<S>(S(0), S(0), w(0));
  } else {
    return w;
  }
}

/// What multiplies (dθ^q·z) in eq. (8): the corrected r^q·λ, or a reading of the seed's
/// typo "r^q·dλ" (the term dropped, or λ replaced by something else, here r^p·λ).
enum class LeverQ { corrected, dropped, r_p };

template <class S, int D>
S raw_eq8(const rk::Contact<S, D>& c, const rk::PairMotion<S, D>& m, const V<S, D>& t2,
          LeverQ lever = LeverQ::corrected) {
  const V3<S> t = e3v<S, D>(t2);
  const V3<S> xp = e3v<S, D>(c.x_p()), xq = e3v<S, D>(c.x_q()), xc = e3v<S, D>(c.x_c());
  const V3<S> l = xq - xp, rp = xc - xp, rq = xc - xq;
  const V3<S> lperp = l - l.dot(t) * t;                      // (10)
  const S ellp = lperp.norm();
  const V3<S> lam = lperp / ellp;                            // (9)
  const V3<S> z = lam.cross(t);                              // (9)
  const V3<S> thp = e3r<S, D>(m.dth_p), thq = e3r<S, D>(m.dth_q);
  const V3<S> dup = e3v<S, D>(m.du_p), duq = e3v<S, D>(m.du_q);
  const S cq = lever == LeverQ::corrected ? rq.dot(lam) : lever == LeverQ::r_p ? rp.dot(lam) : S(0);
  return S(0.5) * (thp.dot(z) * rp.dot(lam) + thq.dot(z) * cq -
                   (duq - dup).dot(t) / ellp * (rp + rq).dot(lam));  // (8)
}

/// Random geometry: arbitrary reference points, contact point and normal (Type 2 does not use
/// K; K = 0 keeps make_contact happy).
template <class S, int D>
rk::Contact<S, D> random_geometry(rt::Random& rng) {
  for (;;) {
    const V<S, D> xp = (S(2) * rng.template vector<V<S, D>>()).eval();
    const V<S, D> xq = (S(2) * rng.template vector<V<S, D>>()).eval();
    if ((xq - xp).norm() < S(0.5)) continue;
    const V<S, D> xc = ((xp + xq) / S(2) + S(0.5) * rng.template vector<V<S, D>>()).eval();
    const auto c = rk::make_contact(xp, xq, xc, random_unit<S, D>(rng), Mt<S, D>::Zero(),
                                    Mt<S, D>::Zero());
    REQUIRE(c.ok());
    return c.value();
  }
}

/// A unit t with ℓ^{⊥t} ≥ 0.2 ℓ (eq. 8 divides by ℓ^{⊥t}).
template <class S, int D>
V<S, D> direction_off_branch(const rk::Contact<S, D>& c, rt::Random& rng) {
  const V<S, D> e = c.l() / c.l().norm();
  V<S, D> t = random_unit<S, D>(rng);
  while ((t - t.dot(e) * e).norm() < S(0.2)) t = random_unit<S, D>(rng);
  return t;
}

/// Tolerance scale for Type 2 comparisons: |m| times the lever arms, over ℓ^{⊥t}.
template <class S, int D>
double t2_scale(const rk::Contact<S, D>& c, const rk::PairMotion<S, D>& m, const V<S, D>& t) {
  const V<S, D> l = c.l();
  const double lp = static_cast<double>((l - l.dot(t) * t).norm());
  const double arms = 1.0 + static_cast<double>(c.r_p().norm() + c.r_q().norm());
  return static_cast<double>(m.vector().cwiseAbs().maxCoeff()) * arms * arms / lp;
}

/// Σ T2(t_i) t_i over an explicitly given basis.
template <class S, int D>
V<S, D> type2_sum(const rk::Contact<S, D>& c, const rk::PairMotion<S, D>& m,
                  const Eigen::Matrix<S, D, D - 1>& basis) {
  V<S, D> v = V<S, D>::Zero();
  for (int i = 0; i < D - 1; ++i) {
    const V<S, D> t = basis.col(i);
    v += rk::rolling_type2(c, m, t).value() * t;
  }
  return v;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("type2: raw eq. (8) (own code) equals rolling_type2 for any unit t",
                       "[type2][eq8]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(2001);
  for (int trial = 0; trial < 60; ++trial) {
    CAPTURE(trial);
    const auto c = random_geometry<S, D>(rng);
    const auto m = random_motion<S, D>(rng);
    // any unit t (mostly not tangent), and a tangent one
    const V<S, D> t = trial % 3 ? direction_off_branch<S, D>(c, rng) : random_tangent<S, D>(c.n(), rng);
    const V<S, D> e = c.l() / c.l().norm();
    if ((t - t.dot(e) * e).norm() < S(0.2)) continue;  // tangent nearly parallel to l
    const auto got = rk::rolling_type2(c, m, t);
    REQUIRE(got.ok());
    const S want = raw_eq8<S, D>(c, m, t);
    const double s = t2_scale<S, D>(c, m, t);
    const auto r = rt::near(got.value(), want, tol<S>(), tol<S>() * s);
    INFO(r.message);
    CHECK(r.ok);
    CHECK(std::abs(want) > S(1e-4) * S(s));  // not vacuous
  }
}

TEST_CASE("type2: raw 2D formula T2 = 1/2 (dth^p r^p.n + dth^q r^q.n - "
          "(du^q-du^p).t (r^p+r^q).n/(l.n))",
          "[type2][eq8][2d]") {
  // the 2D specialisation of eq. (8) (theory §8) along t = perp(n), coded separately from raw_eq8
  rt::Random rng(2002);
  for (int trial = 0; trial < 30; ++trial) {
    const auto c = random_geometry<double, 2>(rng);
    if (std::abs(c.l().dot(c.n())) < 0.2 * c.l().norm()) continue;
    const auto m = random_motion<double, 2>(rng);
    const Eigen::Vector2d n = c.n(), t(-n(1), n(0));
    const double want = 0.5 * (m.dth_p(0) * c.r_p().dot(n) + m.dth_q(0) * c.r_q().dot(n) -
                               (m.du_q - m.du_p).dot(t) * (c.r_p() + c.r_q()).dot(n) / c.l().dot(n));
    const auto r = rt::near(rk::rolling_type2(c, m, t).value(), want, 1e-12, 1e-12 * t2_scale<double, 2>(c, m, t));
    INFO(r.message);
    CHECK(r.ok);
  }
}

TEMPLATE_TEST_CASE_SIG("type2: the seed's typo r^q.dlambda makes eq. (8) non-objective",
                       "[type2][typo][objectivity]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  // Superposing (dw, dΩ) changes the raw form by ½ (dΩ·z)(c_q − r^q·λ), where c_q is what
  // multiplies dθ^q·z: objective iff c_q = r^q·λ (theory §3.7; theory §12, row 2).
  rt::Random rng(2003);
  for (int trial = 0; trial < 6; ++trial) {
    CAPTURE(trial);
    const auto c = trial % 2 ? random_geometry<S, D>(rng)
                             : sphere_pair<S, D>(rng.template vector<V<S, D>>(),
                                                 random_unit<S, D>(rng), S(1), S(2));
    const auto m = random_motion<S, D>(rng);
    const V<S, D> t = trial % 2 ? direction_off_branch<S, D>(c, rng) : random_tangent<S, D>(c.n(), rng);
    using C = rk::Contact<S, D>;
    using PM = rk::PairMotion<S, D>;
    const auto ok_form = [t](const C& cc, const PM& mm) { return raw_eq8<S, D>(cc, mm, t); };
    const auto rep_ok = rt::objectivity_defect(ok_form, c, m);
    INFO(rep_ok.message());
    CHECK(rep_ok.ok);
    // own geometry for the predicted change
    const V3<S> t3 = e3v<S, D>(t), l = e3v<S, D>(c.l());
    const V3<S> lp = l - l.dot(t3) * t3;
    const V3<S> lam = lp / lp.norm(), z = lam.cross(t3);
    const S b = e3v<S, D>(c.r_q()).dot(lam), a = e3v<S, D>(c.r_p()).dot(lam);
    for (const LeverQ typo : {LeverQ::dropped, LeverQ::r_p}) {
      CAPTURE(static_cast<int>(typo));
      const auto typo_form = [t, typo](const C& cc, const PM& mm) { return raw_eq8<S, D>(cc, mm, t, typo); };
      const auto rep = rt::objectivity_defect(typo_form, c, m);
      INFO(rep.message());
      CHECK_FALSE(rep.ok);
      CHECK(rep.relative_defect > 1e-3);
      const S cq = typo == LeverQ::dropped ? S(0) : a;
      const double predicted = static_cast<double>(S(0.5) * e3r<S, D>(rep.dOmega).dot(z) * (cq - b));
      const Eigen::VectorXd change = rt::rigid_motion_change(typo_form, c, m, rep.dw, rep.dOmega);
      const auto r = rt::near(change(0), predicted, tol<S>(), tol<S>() * 10 * t2_scale<S, D>(c, m, t));
      INFO(r.message);
      CHECK(r.ok);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("type2: odd in t and invariant under p <-> q", "[type2][symmetry]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(2004);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const auto c = trial % 2 ? random_geometry<S, D>(rng) : ellipsoid_pair<S, D>(rng);
    const auto m = random_motion<S, D>(rng);
    const V<S, D> t = direction_off_branch<S, D>(c, rng);
    const double s = t2_scale<S, D>(c, m, t);
    const S v = rk::rolling_type2(c, m, t).value();
    CHECK(std::abs(v) > S(1e-5) * S(s));
    CHECK(rt::near(rk::rolling_type2(c, m, V<S, D>(-t)).value(), -v, tol<S>(), tol<S>() * s).ok);
    CHECK(rt::near(rk::rolling_type2(rk::swapped(c), rk::swapped(m), t).value(), v, tol<S>(), tol<S>() * s).ok);
    // relabelling by hand (theory §7), not through swapped()
    const auto c2 = rk::make_contact(c.x_q(), c.x_p(), c.x_c(), V<S, D>(-c.n()), c.K_q(), c.K_p());
    REQUIRE(c2.ok());
    const rk::PairMotion<S, D> m2{m.du_q, m.du_p, m.dth_q, m.dth_p};
    CHECK(rt::near(rk::rolling_type2(c2.value(), m2, t).value(), v, tol<S>(), tol<S>() * s).ok);
    CHECK(rt::relabel_check([t](const rk::Contact<S, D>& cc, const rk::PairMotion<S, D>& mm) {
            return rk::rolling_type2(cc, mm, t);
          }, c, m, +1.0, tol<S>() * s).ok);
    // the Type 2 vector is even in the basis sign and unchanged by relabelling too
    CHECK(rt::relabel_check([](const rk::Contact<S, D>& cc, const rk::PairMotion<S, D>& mm) {
            return rk::rolling_type2_vector(cc, mm);
          }, c, m, +1.0, tol<S>() * s).ok);
  }
}

TEMPLATE_TEST_CASE_SIG("type2: spheres/disks with centre references: T2(t) = -t.Type3 for any motion",
                       "[type2][type3][spheres]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(2005);
  for (int trial = 0; trial < 30; ++trial) {
    CAPTURE(trial);
    const S rp = S(0.3) + S(rng.uniform() + 1.0), rq = S(0.3) + S(3.0 * (rng.uniform() + 1.0));
    // also a concave cup (signed radius < 0, K = +P/|ρ|) holding a smaller sphere
    const bool cup = trial % 5 == 4;
    const S rp_signed = cup ? -(rq + S(1)) : rp;
    const auto c = sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng),
                                     rp_signed, rq);
    auto m = random_motion<S, D>(rng);  // generic: rolling, sliding, normal deformation, twist
    const V<S, D> t = random_tangent<S, D>(c.n(), rng);
    const auto t3 = rk::rolling_type3(c, m);
    REQUIRE(t3.ok());
    const S want = -t.dot(t3.value());
    const double s = 10.0 * static_cast<double>(std::abs(rp_signed) + rq);
    const auto r = rt::near(rk::rolling_type2(c, m, t).value(), want, tol<S>(), tol<S>() * s);
    INFO(r.message);
    CHECK(r.ok);
    CHECK(std::abs(want) > S(1e-4));
    // and the vector over the geometric basis is −Type 3 (basis independent)
    CHECK(rt::near(rk::rolling_type2_vector(c, m).value(), V<S, D>(-t3.value()), tol<S>(), tol<S>() * s).ok);
    // explicit pure sliding along t (no rotation): T3 = ½(ρp−ρq)/(ρp+ρq) s t (theory §3.6),
    // T2 = −t·T3
    rk::PairMotion<S, D> slide;
    slide.du_q = S(0.01) * t;
    const S coupling = S(0.5) * (rp_signed - rq) / (rp_signed + rq) * S(0.01);
    CHECK(rt::near(rk::rolling_type3(c, slide).value(), V<S, D>(coupling * t), 10 * tol<S>(), 10 * tol<S>() * S(0.01)).ok);
    CHECK(rt::near(rk::rolling_type2(c, slide, t).value(), -coupling, 10 * tol<S>(), 10 * tol<S>() * S(0.01)).ok);
    // explicit pure normal approach: both vanish
    rk::PairMotion<S, D> approach;
    approach.du_q = S(-0.01) * c.n();
    CHECK(rt::near(rk::rolling_type3(c, approach).value(), V<S, D>::Zero(), 0, 10 * tol<S>() * S(0.01)).ok);
    CHECK(rt::near(rk::rolling_type2(c, approach, t).value(), S(0), 0, 10 * tol<S>() * S(0.01)).ok);
  }
}

TEST_CASE("type2: closed forms 11.2 sphere on sphere and 11.4 sphere in a cup",
          "[type2][closed-form]") {
  const double dx = 1e-3;
  const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY(), e3 = Eigen::Vector3d::UnitZ();
  {  // theory §11.2: p radius 1 at 0, q radius 0.5 at 1.5 e3, q rolls without slip
    const auto c = rk::make_contact(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.5 * e3), e3, e3,
                                    sphere_K<double, 3>(1.0, e3), sphere_K<double, 3>(0.5, e3)).value();
    const rk::PairMotion<double, 3> m{Eigen::Vector3d::Zero(), dx * e1, Eigen::Vector3d::Zero(), (dx / 0.5) * e2};
    CHECK(rt::near(rk::rolling_type3(c, m).value(), Eigen::Vector3d(dx / 1.5 * e1), 1e-12).ok);
    CHECK(rk::rolling_type2(c, m, e1).value() == Catch::Approx(-6.6666666666666667e-4).epsilon(1e-12));
    CHECK(std::abs(rk::rolling_type2(c, m, e2).value()) < 1e-18);
  }
  {  // theory §11.4: cup radius 3 (centre 0), ball radius 1 at (0,0,-2), contact (0,0,-3), n = e3
    const Eigen::Vector3d xq(0, 0, -2), xc(0, 0, -3);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - e3 * e3.transpose();
    const auto c = rk::make_contact(Eigen::Vector3d::Zero(), xq, xc, e3, Eigen::Matrix3d(P / 3.0),
                                    Eigen::Matrix3d(-P)).value();
    const rk::PairMotion<double, 3> m{Eigen::Vector3d::Zero(), dx * e1, Eigen::Vector3d::Zero(), dx * e2};
    CHECK(rt::near(rk::deformation(c, m), Eigen::Vector3d::Zero(), 0, 1e-18).ok);  // no slip
    CHECK(rt::near(rk::rolling_type3(c, m).value(), Eigen::Vector3d(1.5e-3 * e1), 1e-12).ok);
    CHECK(rk::rolling_type2(c, m, e1).value() == Catch::Approx(-1.5e-3).epsilon(1e-12));
  }
}

TEMPLATE_TEST_CASE_SIG("type2: T2 != -T3 for off-centre reference points and for ellipsoids",
                       "[type2][type3][failure]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(2006);
  for (int trial = 0; trial < 8; ++trial) {
    CAPTURE(trial);
    const auto c = trial % 2
                       ? ellipsoid_pair<S, D>(rng)
                       : sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng),
                                           S(1), S(2), (S(0.4) * rng.template vector<V<S, D>>()).eval(),
                                           (S(0.4) * rng.template vector<V<S, D>>()).eval());
    const auto m = random_motion<S, D>(rng);
    const V<S, D> t = random_tangent<S, D>(c.n(), rng);
    const S t2 = rk::rolling_type2(c, m, t).value();
    const S t3 = t.dot(rk::rolling_type3(c, m).value());
    INFO("T2 = " << t2 << ", -t.T3 = " << -t3);
    CHECK(std::abs(t2 + t3) > S(1e-3) * (std::abs(t2) + std::abs(t3)));
  }
}

TEMPLATE_TEST_CASE_SIG("type2: overlapping spheres, proportional contact: T2 = -T3 + (1-alpha) R* t.(dth x n)",
                       "[type2][type3][overlap]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(2007);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const S rp = S(0.5) + S(rng.uniform() + 1.0), rq = S(0.5) + S(2.0 * (rng.uniform() + 1.0));
    const S alpha = S(0.8) + S(0.1) * S(rng.uniform());  // ℓ = α(ρp+ρq): overlap
    const S ell = alpha * (rp + rq);
    const V<S, D> n = random_unit<S, D>(rng);
    const V<S, D> xp = rng.template vector<V<S, D>>();
    const V<S, D> xq = xp + ell * n;
    const V<S, D> xc = xp + (rp / (rp + rq)) * ell * n;  // r^p = ρp/(ρp+ρq) l
    const auto c = rk::make_contact(xp, xq, xc, n, sphere_K<S, D>(rp, n), sphere_K<S, D>(rq, n)).value();
    const auto m = random_motion<S, D>(rng);
    const V<S, D> t = random_tangent<S, D>(n, rng);
    const S Rstar = rp * rq / (rp + rq);
    const V<S, D> wxn = rot_x<S, D>(Rv<S, D>(m.dth_q - m.dth_p), n);
    const S predicted = -t.dot(rk::rolling_type3(c, m).value()) + (S(1) - alpha) * Rstar * t.dot(wxn);
    const S got = rk::rolling_type2(c, m, t).value();
    const double s = static_cast<double>(rp + rq);
    const auto r = rt::near(got, predicted, tol<S>(), tol<S>() * s);
    INFO(r.message);
    CHECK(r.ok);
    // the discrepancy term is far above the tolerance, so the check above discriminates
    // between "T2 = −T3" and the formula of theory §4 (skip motions with a tiny rolling part)
    const double gap = static_cast<double>(std::abs((S(1) - alpha) * Rstar * t.dot(wxn)));
    if (std::abs(t.dot(wxn)) > S(0.2)) CHECK(gap > 20 * tol<S>() * s);
  }
}

TEMPLATE_TEST_CASE_SIG("type2: sphere/disk on a plane, plane reference at depth D: "
                       "T2 = 1/2 (-dx - dx(D-rho)/(D+rho)), Type 3 = dx",
                       "[type2][plane][closed-form]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const S rho = S(0.5), dx = S(1e-3);
  const V<S, D> n = V<S, D>::Unit(D - 1), e1 = V<S, D>::Unit(0);
  const V<S, D> xc = V<S, D>::Zero();
  const V<S, D> xq = rho * n;
  rk::PairMotion<S, D> m;  // p (the plane) fixed, q rolls by dx without slip
  m.du_q = dx * e1;
  if constexpr (D == 3) {
    m.dth_q = (dx / rho) * V<S, D>::Unit(1);
  } else {
    m.dth_q(0) = -dx / rho;
  }
  const double printed[] = {-6.667e-4, -9.524e-4, -1.000e-3};  // theory §11.3
  int k = 0;
  for (const S depth : {S(1), S(10), S(1e6)}) {
    CAPTURE(depth);
    const V<S, D> xp = -depth * n;
    const auto c = rk::make_contact(xp, xq, xc, n, Mt<S, D>::Zero(), sphere_K<S, D>(rho, n));
    REQUIRE(c.ok());
    REQUIRE(rt::near(rk::deformation(c.value(), m), V<S, D>::Zero(), 0, 1e-9).ok);  // no slip
    const S formula = S(0.5) * (-dx - dx * (depth - rho) / (depth + rho));
    const S got = rk::rolling_type2(c.value(), m, e1).value();
    CHECK(rt::near(got, formula, 10 * tol<S>(), 0).ok);
    CHECK(static_cast<double>(got) == Catch::Approx(printed[k++]).epsilon(1e-3));
    // Type 3 does not depend on D: dx e1
    CHECK(rt::near(rk::rolling_type3(c.value(), m).value(), V<S, D>(dx * e1), 10 * tol<S>(), 0).ok);
  }
}

TEST_CASE("type2: 2D ellipses with references at the centres of curvature: T2 = -T3 exactly",
          "[type2][type3][2d][ellipse]") {
  rt::Random rng(2008);
  for (int trial = 0; trial < 25; ++trial) {
    CAPTURE(trial);
    // p: ellipse_at_parameter; q: an ellipse rotated so that its outward normal at s_q is −n
    const double ap = 1.0 + 0.6 * rng.uniform(), bp = 0.6 + 0.3 * rng.uniform();
    const double aq = 1.5 + 0.8 * rng.uniform(), bq = 0.5 + 0.3 * rng.uniform();
    const auto P = rk::ellipse_at_parameter(ap, bp, 2.0 * rng.uniform(), 3.0 * rng.uniform());
    REQUIRE(P.ok());
    const Eigen::Vector2d n = P.value().normal;
    const double sq = 3.0 * rng.uniform();
    const Eigen::Vector2d Nb = rk::ellipse_at_parameter(aq, bq, 0.0, sq).value().normal;
    const double angle = std::atan2(-n(1), -n(0)) - std::atan2(Nb(1), Nb(0));
    const auto Q = rk::ellipse_at_parameter(aq, bq, angle, sq);
    REQUIRE(Q.ok());
    REQUIRE(rt::near(Q.value().normal, Eigen::Vector2d(-n), 1e-12, 1e-12).ok);
    const Eigen::Vector2d t(-n(1), n(0));
    // own curvature from the closed form κ = ab/(a² sin²s + b² cos²s)^{3/2} (theory §1)
    const double kp = -t.dot(P.value().K * t), kq = -t.dot(Q.value().K * t);
    REQUIRE(kp > 0);
    REQUIRE(kq > 0);
    const Eigen::Vector2d xc = rng.vector<Eigen::Vector2d>();
    const auto m = random_motion<double, 2>(rng);
    // (a) references at the centres of curvature
    const auto cc = rk::make_contact(Eigen::Vector2d(xc - n / kp), Eigen::Vector2d(xc + n / kq), xc, n,
                                     P.value().K, Q.value().K).value();
    const double t2 = rk::rolling_type2(cc, m, t).value();
    const double t3 = t.dot(rk::rolling_type3(cc, m).value());
    const auto r = rt::near(t2, -t3, 1e-12, 1e-12 * (1.0 / kp + 1.0 / kq));
    INFO(r.message);
    CHECK(r.ok);
    // (b) the usual centroids: fails
    const Eigen::Vector2d gp = xc - P.value().point, gq = xc - Q.value().point;
    const auto cg = rk::make_contact(gp, gq, xc, n, P.value().K, Q.value().K).value();
    // the same physical motion described with the centroids as reference points (theory §2)
    rk::PairMotion<double, 2> mg = m;
    mg.du_p += m.dth_p(0) * Eigen::Vector2d(-(gp - cc.x_p())(1), (gp - cc.x_p())(0));
    mg.du_q += m.dth_q(0) * Eigen::Vector2d(-(gq - cc.x_q())(1), (gq - cc.x_q())(0));
    const double g2 = rk::rolling_type2(cg, mg, t).value();
    const double g3 = t.dot(rk::rolling_type3(cg, mg).value());
    INFO("centroids: T2 = " << g2 << ", -T3 = " << -g3);
    CHECK(std::abs(g2 + g3) > 1e-4 * (std::abs(g2) + std::abs(g3)));
    CHECK(rt::near(g3, t3, 1e-12, 1e-12).ok);  // Type 3 itself is reference-point independent
  }
}

TEST_CASE("type2: vector for ellipsoids depends on the tangent basis, geometric basis is "
          "frame-indifferent, global-axes basis is not",
          "[type2][vector][basis][3d]") {
  using S = double;
  rt::Random rng(2009);
  double max_basis_effect = 0;
  for (int trial = 0; trial < 10; ++trial) {
    CAPTURE(trial);
    const auto c = ellipsoid_pair<S, 3>(rng, S(1));  // semi-axes in [0.5, 2.5]
    const auto m = random_motion<S, 3>(rng);
    const V<S, 3> n = c.n();
    // own geometric basis: t1 = unit(P l), t2 = n × t1 (theory §6.1)
    const V<S, 3> pl = c.l() - c.l().dot(n) * n;
    REQUIRE(pl.norm() > 1e-3 * c.l().norm());
    Eigen::Matrix<S, 3, 2> G;
    G.col(0) = pl / pl.norm();
    G.col(1) = n.cross(V<S, 3>(G.col(0)));
    const V<S, 3> vg = rk::rolling_type2_vector(c, m).value();
    CHECK(rt::near(vg, type2_sum<S, 3>(c, m, G), 1e-12, 1e-12).ok);
    CHECK(std::abs(vg.dot(n)) < 1e-12 * (1 + vg.norm()));  // a tangent vector
    // basis dependence: the global-axes basis and a rotated basis give other vectors
    const Eigen::Matrix<S, 3, 2> Tg = rk::tangent_basis(n).matrix;
    const V<S, 3> vt = type2_sum<S, 3>(c, m, Tg);
    Eigen::Matrix<S, 3, 2> Gr;
    Gr.col(0) = std::cos(0.7) * G.col(0) + std::sin(0.7) * G.col(1);
    Gr.col(1) = n.cross(V<S, 3>(Gr.col(0)));
    const V<S, 3> vr = type2_sum<S, 3>(c, m, Gr);
    INFO("geometric " << vg.transpose() << " | global " << vt.transpose() << " | rotated " << vr.transpose());
    // (rounding is ~1e-15 relative; the basis effect is 1e-4 .. 0.7 relative for these shapes)
    CHECK((vg - vr).norm() > 1e-6 * vg.norm());
    CHECK((vg - vt).norm() > 1e-6 * vg.norm());
    max_basis_effect = std::max(max_basis_effect, (vg - vr).norm() / vg.norm());

    // rotate the whole configuration by Q (points, normal, K, displacements, rotations)
    const Eigen::Matrix3d Q = random_rotation<S, 3>(rng);
    const auto cQ = rk::make_contact(V<S, 3>(Q * c.x_p()), V<S, 3>(Q * c.x_q()), V<S, 3>(Q * c.x_c()),
                                     V<S, 3>(Q * n), Eigen::Matrix3d(Q * c.K_p() * Q.transpose()),
                                     Eigen::Matrix3d(Q * c.K_q() * Q.transpose())).value();
    const rk::PairMotion<S, 3> mQ{Q * m.du_p, Q * m.du_q, Q * m.dth_p, Q * m.dth_q};
    // the scalar along a rotated direction is unchanged, the geometric vector rotates by Q ...
    const V<S, 3> t = direction_off_branch<S, 3>(c, rng);
    CHECK(rt::near(rk::rolling_type2(cQ, mQ, V<S, 3>(Q * t)).value(), rk::rolling_type2(c, m, t).value(), 1e-12, 1e-12).ok);
    CHECK(rt::near(rk::rolling_type2_vector(cQ, mQ).value(), V<S, 3>(Q * vg), 1e-12, 1e-12).ok);
    CHECK(rt::near(rk::rolling_type3(cQ, mQ).value(), V<S, 3>(Q * rk::rolling_type3(c, m).value()), 1e-12, 1e-12).ok);
    // ... while the global-axes basis is not frame-indifferent
    const V<S, 3> vtQ = type2_sum<S, 3>(cQ, mQ, rk::tangent_basis(V<S, 3>(Q * n)).matrix);
    INFO("global basis after rotation " << vtQ.transpose() << " vs Q*before " << (Q * vt).transpose());
    CHECK((vtQ - Q * vt).norm() > 1e-6 * vt.norm());
  }
  CHECK(max_basis_effect > 1e-2);  // and it is not a small effect
}

TEMPLATE_TEST_CASE_SIG("type2: vector is frame-indifferent, and basis independent for spheres",
                       "[type2][vector][frame]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(2010);
  for (int trial = 0; trial < 8; ++trial) {
    CAPTURE(trial);
    const auto c = trial % 2 ? ellipsoid_pair<S, D>(rng)
                             : sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng),
                                                 S(1), S(1) + S(trial));
    const auto m = random_motion<S, D>(rng);
    const V<S, D> v = rk::rolling_type2_vector(c, m).value();
    CHECK(v.norm() > S(1e-3));
    const Mt<S, D> Q = random_rotation<S, D>(rng);
    const auto cQ = rk::make_contact(V<S, D>(Q * c.x_p()), V<S, D>(Q * c.x_q()), V<S, D>(Q * c.x_c()),
                                     V<S, D>(Q * c.n()), Mt<S, D>(Q * c.K_p() * Q.transpose()),
                                     Mt<S, D>(Q * c.K_q() * Q.transpose()));
    REQUIRE(cQ.ok());
    rk::PairMotion<S, D> mQ{Q * m.du_p, Q * m.du_q, m.dth_p, m.dth_q};
    if constexpr (D == 3) {
      mQ.dth_p = Q * m.dth_p;
      mQ.dth_q = Q * m.dth_q;
    }
    const double s = 100.0;
    CHECK(rt::near(rk::rolling_type2_vector(cQ.value(), mQ).value(), V<S, D>(Q * v), tol<S>(), tol<S>() * s).ok);
    if (trial % 2 == 0) {  // spheres, centre references: any orthonormal tangent basis gives −Type 3
      Eigen::Matrix<S, D, D - 1> B;
      B.col(0) = random_tangent<S, D>(c.n(), rng);
      if constexpr (D == 3) B.col(1) = c.n().cross(V<S, D>(B.col(0)));
      CHECK(rt::near(type2_sum<S, D>(c, m, B), v, tol<S>(), tol<S>() * s).ok);
      CHECK(rt::near(v, V<S, D>(-rk::rolling_type3(c, m).value()), tol<S>(), tol<S>() * s).ok);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("type2: rolling_type2_normal", "[type2][normal]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(2011);
  const auto m = random_motion<S, D>(rng);
  SECTION("spheres with centre references: l parallel to n, undefined") {
    const auto c = sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng), S(1), S(3));
    const auto r = rk::rolling_type2_normal(c, m);
    CHECK(r.status() == rk::Status::direction_parallel_to_branch);
    CHECK_FALSE(r.ok());
    CHECK(r.value_or_fallback() == S(0));
    CHECK_THROWS_AS(r.value(), rk::Error);
  }
  SECTION("ellipsoids (centroids): defined and equal to raw eq. (8) with t = n") {
    for (int trial = 0; trial < 5; ++trial) {
      const auto c = ellipsoid_pair<S, D>(rng);
      const auto r = rk::rolling_type2_normal(c, m);
      const V<S, D> e = c.l() / c.l().norm();
      if ((c.n() - c.n().dot(e) * e).norm() < S(0.05)) continue;  // nearly central contact
      REQUIRE(r.ok());
      const double s = t2_scale<S, D>(c, m, c.n());
      CHECK(rt::near(r.value(), raw_eq8<S, D>(c, m, c.n()), tol<S>(), tol<S>() * s).ok);
    }
  }
}

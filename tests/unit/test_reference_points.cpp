// Property file, reference points: (in)dependence of every measure (theory §2, §3.7, §5):
// moving the reference point χ^p of p by s (another material point of p) changes x^p by s and
// du^p by dθ^p × s; the physical motion is the same. Deformation, dθ^rel, Types 1 and 3, twist,
// contact travel and the Option C rigid coordinates must not change; Type 2 and Option B must
// change by O(1).

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>
#include <string>

#include "support/catch.hpp"
#include "support/contact_pairs.hpp"
#include "support/independent_helpers.hpp"
#include "support/measures.hpp"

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
double tol() {
  return rt::default_tolerance<S>();
}

/// Three kinds of geometry: spheres/disks 1:3 with centre references, the same with off-centre
/// references, and ellipsoids/ellipses with centroid references.
template <class S, int D>
rk::Contact<S, D> geometry(int kind, rt::Random& rng) {
  switch (kind % 3) {
    case 0:
      return sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng), S(1), S(3));
    case 1:
      return sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng), S(1), S(2),
                               (S(0.4) * rng.template vector<V<S, D>>()).eval(),
                               (S(0.4) * rng.template vector<V<S, D>>()).eval());
    default:
      return ellipsoid_pair<S, D>(rng);
  }
}

/// Own reference-point shift (theory §2), independent of check::shift_reference_points.
template <class S, int D>
std::pair<rk::Contact<S, D>, rk::PairMotion<S, D>> shift(const rk::Contact<S, D>& c,
                                                          const rk::PairMotion<S, D>& m,
                                                          const V<S, D>& sp, const V<S, D>& sq) {
  const auto cc = rk::make_contact(V<S, D>(c.x_p() + sp), V<S, D>(c.x_q() + sq), c.x_c(), c.n(),
                                   c.K_p(), c.K_q());
  REQUIRE(cc.ok());
  rk::PairMotion<S, D> mm = m;
  mm.du_p = m.du_p + rot_x<S, D>(m.dth_p, sp);
  mm.du_q = m.du_q + rot_x<S, D>(m.dth_q, sq);
  return {cc.value(), mm};
}

template <class S, int D, class F>
void require_independent(const std::string& name, F f, const rk::Contact<S, D>& c,
                         const rk::PairMotion<S, D>& m) {
  INFO("measure: " << name);
  const Eigen::VectorXd f0 = rt::flatten(f(c, m));
  CHECK(f0.cwiseAbs().maxCoeff() > 1e-3);  // not vacuous (|m| = O(1))
  const auto rep = rt::reference_point_defect(f, c, m);
  INFO(rep.message());
  CHECK(rep.ok);
  CHECK(rep.trials > rt::CheckOptions{}.trials / 2);
  // direct loop with this file's own shift
  rt::Random rng(31337);
  const double ell = static_cast<double>(c.l().norm());
  for (int k = 0; k < 8; ++k) {
    const V<S, D> sp = (S(0.4 * ell) * rng.template vector<V<S, D>>()).eval();
    const V<S, D> sq = (S(0.4 * ell) * rng.template vector<V<S, D>>()).eval();
    if (rk::Contact<S, D>::validate(V<S, D>(c.x_p() + sp), V<S, D>(c.x_q() + sq), c.x_c(), c.n(),
                                    c.K_p(), c.K_q()) != rk::Status::ok)
      continue;
    const auto [cc, mm] = shift<S, D>(c, m, sp, sq);
    const double scale = 10.0 * (1.0 + ell) * std::max(1.0, f0.cwiseAbs().maxCoeff());
    const auto r = rt::near(f(cc, mm), f(c, m), tol<S>(), tol<S>() * scale);
    INFO("shift " << k << ": " << r.message);
    CHECK(r.ok);
  }
}

template <class S, int D, class F>
void require_dependent(const std::string& name, F f, const rk::Contact<S, D>& c,
                       const rk::PairMotion<S, D>& m) {
  INFO("measure: " << name);
  const auto rep = rt::reference_point_defect(f, c, m);
  INFO(rep.message());
  CHECK_FALSE(rep.ok);
  CHECK(rep.relative_defect > 1e-2);  // O(1), not rounding
  // the report's worst shift reproduces the change, through the own shift
  const auto [cc, mm] = shift<S, D>(c, m, rep.dw, rep.shift_q);
  const Eigen::VectorXd d = rt::flatten(f(cc, mm)) - rt::flatten(f(c, m));
  CHECK(rt::near(d, Eigen::VectorXd(rep.after - rep.before), tol<S>(), tol<S>() * 10 * (1.0 + rep.max_defect)).ok);
}

}  // namespace

namespace {
/// A unit direction well away from the branch vector (Type 2 is undefined along it).
template <class S, int D>
V<S, D> away_from_branch(const rk::Contact<S, D>& c, rt::Random& rng) {
  const V<S, D> e = c.l() / c.l().norm();
  for (;;) {
    const V<S, D> v = rng.template vector<V<S, D>>();
    if (v.norm() < S(0.25)) continue;
    const V<S, D> u = v / v.norm();
    if ((u - u.dot(e) * e).norm() >= S(0.3)) return u;
  }
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("refpoints: the independent measures of the table (deformation, rotation, Types 1 "
                       "and 3, twist, travel, Option C, ...) do not change",
                       "[reference-points]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(3001);
  for (int kind = 0; kind < 6; ++kind) {
    CAPTURE(kind);
    const auto c = geometry<S, D>(kind, rng);
    const auto m = random_motion<S, D>(rng);
    const V<S, D> t = rk::tangent_basis(c.n()).t1();
    rollkin_test_measures::for_each_measure<S, D>(t, away_from_branch<S, D>(c, rng), [&](auto row, auto f) {
      if constexpr (decltype(row)::reference_point_independent) require_independent(row.name, f, c, m);
    });
  }
}

TEMPLATE_TEST_CASE_SIG("refpoints: the dependent measures of the table (Type 2, Option B, Iwashita-Oda) "
                       "change by O(1)",
                       "[reference-points][type2][rigid]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(3002);
  for (int kind = 0; kind < 6; ++kind) {
    CAPTURE(kind);
    const auto c = geometry<S, D>(kind, rng);
    const auto m = random_motion<S, D>(rng);
    const V<S, D> t = rk::tangent_basis(c.n()).t1();
    rollkin_test_measures::for_each_measure<S, D>(t, away_from_branch<S, D>(c, rng), [&](auto row, auto f) {
      if constexpr (!decltype(row)::reference_point_independent) require_dependent(row.name, f, c, m);
    });
  }
}

TEMPLATE_TEST_CASE_SIG("refpoints: Type 2 changes with the reference points in closed form",
                       "[reference-points][type2][closed-form]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  // Sphere/disk q (radius ρ) rolling by dx on a plane p: moving the plane's reference point
  // along −n from depth 1 to depth D changes T2(e1) from −dx/(1+ρ) to −D dx/(D+ρ) (theory §4)
  // while Type 3 stays dx e1 (theory §11.3).
  const S rho = S(0.5), dx = S(1e-3);
  const V<S, D> n = V<S, D>::Unit(D - 1), e1 = V<S, D>::Unit(0);
  rk::PairMotion<S, D> m;
  m.du_q = dx * e1;
  if constexpr (D == 3) {
    m.dth_q = (dx / rho) * V<S, D>::Unit(1);
  } else {
    m.dth_q(0) = -dx / rho;
  }
  const auto c = rk::make_contact(V<S, D>(-n), V<S, D>(rho * n), V<S, D>::Zero(), n, Mt<S, D>::Zero(),
                                  Mt<S, D>(-(Mt<S, D>::Identity() - n * n.transpose()) / rho)).value();
  for (const S depth : {S(2), S(10), S(100)}) {
    CAPTURE(depth);
    const auto [cc, mm] = shift<S, D>(c, m, V<S, D>((S(1) - depth) * n), V<S, D>::Zero());  // plane fixed: du^p stays 0
    CHECK(rt::near(rk::rolling_type2(cc, mm, e1).value(), -depth * dx / (depth + rho), 10 * tol<S>()).ok);
    CHECK(rt::near(rk::rolling_type2(c, m, e1).value(), -dx / (S(1) + rho), 10 * tol<S>()).ok);
    CHECK(rt::near(rk::rolling_type3(cc, mm).value(), V<S, D>(dx * e1), 10 * tol<S>()).ok);
  }
}

TEMPLATE_TEST_CASE_SIG("refpoints: check::shift_reference_points agrees with the own shift",
                       "[reference-points][toolkit]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(3003);
  const auto c = ellipsoid_pair<S, D>(rng);
  const auto m = random_motion<S, D>(rng);
  const V<S, D> sp = (S(0.3) * rng.template vector<V<S, D>>()).eval();
  const V<S, D> sq = (S(0.3) * rng.template vector<V<S, D>>()).eval();
  const auto [c1, m1] = rt::shift_reference_points(c, m, sp, sq);
  const auto [c2, m2] = shift<S, D>(c, m, sp, sq);
  CHECK(c1.x_p() == c2.x_p());
  CHECK(c1.x_q() == c2.x_q());
  CHECK(c1.x_c() == c.x_c());
  CHECK(c1.n() == c.n());
  CHECK(c1.K_p() == c.K_p());
  CHECK(c1.K_q() == c.K_q());
  CHECK(rt::near(m1.vector(), m2.vector(), tol<S>(), tol<S>()).ok);
  CHECK((m1.vector() - m.vector()).cwiseAbs().maxCoeff() > S(1e-3));  // the motion did change
}

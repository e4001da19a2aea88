// Property file, objectivity: every measure under superposed rigid motions (theory §2, §3, §5).
//
// Each objective measure is checked twice: with the toolkit (check::objectivity_defect, which
// uses rollkin::superpose_rigid) and with a direct loop that superposes the rigid motion with
// this file's own code (theory §2: du^{p,q} += dw + dΩ × x^{p,q}, dθ^{p,q} += dΩ). Each check
// also requires the measure to be non-zero at the test motion, so that it is not vacuous.
// The non-objective measures of theory §3.8 must be flagged, and their change must equal the
// change theory §3.8 predicts, computed here independently.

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

// ---- small independent helpers (not the library's) -------------------------------------

/// Own superposition of a rigid observer motion (theory §2).
template <class S, int D>
rk::PairMotion<S, D> superpose(const rk::Contact<S, D>& c, const rk::PairMotion<S, D>& m,
                               const V<S, D>& dw, const Rv<S, D>& dO) {
  return rk::PairMotion<S, D>{V<S, D>(m.du_p + dw + rot_x<S, D>(dO, c.x_p())),
                              V<S, D>(m.du_q + dw + rot_x<S, D>(dO, c.x_q())),
                              Rv<S, D>(m.dth_p + dO), Rv<S, D>(m.dth_q + dO)};
}

template <class S>
double tol() {
  return rt::default_tolerance<S>();
}

/// The measure is objective: toolkit check + direct loop with this file's superposition + the
/// measure is not identically zero at (c, m).
template <class S, int D, class F>
void require_objective(const std::string& name, F f, const rk::Contact<S, D>& c,
                       const rk::PairMotion<S, D>& m) {
  INFO("measure: " << name);
  const Eigen::VectorXd f0 = rt::flatten(f(c, m));
  const double mscale = m.vector().cwiseAbs().maxCoeff();
  CHECK(f0.cwiseAbs().maxCoeff() > 1e-3 * mscale);  // not vacuous

  const auto rep = rt::objectivity_defect(f, c, m);
  INFO(rep.message());
  CHECK(rep.ok);
  CHECK(rep.trials == rt::CheckOptions{}.trials + 2);

  rt::Random rng(4242);
  const double lever = 1.0 + static_cast<double>(c.r_p().norm() + c.r_q().norm());
  for (int k = 0; k < 12; ++k) {
    V<S, D> dw = rng.template vector<V<S, D>>();
    Rv<S, D> dO = rng.template vector<Rv<S, D>>();
    if (k == 0) {  // pure spin about n (3D) / in-plane rotation (2D)
      dw.setZero();
      if constexpr (D == 3) dO = S(0.7) * c.n();
    }
    if (k == 1) dO.setZero();  // pure translation
    const rk::PairMotion<S, D> m2 = superpose<S, D>(c, m, dw, dO);
    const double scale =
        lever * std::max({f0.cwiseAbs().maxCoeff(), mscale,
                          static_cast<double>((m2.vector() - m.vector()).cwiseAbs().maxCoeff())});
    const auto r = rt::near(f(c, m2), f(c, m), tol<S>(), tol<S>() * scale);
    INFO("direct superposition " << k << ": " << r.message);
    CHECK(r.ok);
  }
}

/// Runs require_objective on every objective measure of the table (support/measures.hpp) at (c, m).
template <class S, int D>
void all_objective_measures(const rk::Contact<S, D>& c, const rk::PairMotion<S, D>& m,
                            rt::Random& rng) {
  // Type 2 along a fixed tangent and along a fixed arbitrary unit direction (theory §3.7).
  const V<S, D> t_tan = rk::tangent_basis(c.n()).t1();
  V<S, D> t_any = random_unit<S, D>(rng);
  {  // keep t_any well away from the branch direction (Type 2 undefined there)
    const V<S, D> e = c.l() / c.l().norm();
    while ((t_any - t_any.dot(e) * e).norm() < S(0.3)) t_any = random_unit<S, D>(rng);
  }
  rollkin_test_measures::for_each_measure<S, D>(t_tan, t_any, [&](auto row, auto f) {
    if constexpr (decltype(row)::objective) require_objective(row.name, f, c, m);
  });
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("objectivity: every objective measure, sphere/disk pairs 1:1, 1:3, 1:10",
                       "[objectivity][spheres]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(1001);
  for (const S ratio : {S(1), S(3), S(10)}) {
    for (int trial = 0; trial < 3; ++trial) {
      CAPTURE(ratio, trial);
      const V<S, D> n = random_unit<S, D>(rng);
      const V<S, D> x0 = rng.template vector<V<S, D>>();
      const S rp = S(0.5) + S(0.25) * S(rng.uniform());
      const auto c = sphere_pair<S, D>(x0, n, rp, ratio * rp);
      all_objective_measures<S, D>(c, random_motion<S, D>(rng), rng);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("objectivity: every objective measure, off-centre reference points",
                       "[objectivity][reference-points]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(1002);
  for (int trial = 0; trial < 4; ++trial) {
    CAPTURE(trial);
    const V<S, D> n = random_unit<S, D>(rng);
    const S rp = S(1), rq = S(1) + S(2) * S(trial);
    const V<S, D> ep = (S(0.4) * rng.template vector<V<S, D>>()).eval();
    const V<S, D> eq = (S(0.4) * rng.template vector<V<S, D>>()).eval();
    const auto c = sphere_pair<S, D>(rng.template vector<V<S, D>>(), n, rp, rq, ep, eq);
    all_objective_measures<S, D>(c, random_motion<S, D>(rng), rng);
  }
}

TEMPLATE_TEST_CASE_SIG("objectivity: every objective measure, ellipsoid/ellipse curvatures",
                       "[objectivity][ellipsoids]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(1003);
  for (int trial = 0; trial < 4; ++trial) {
    CAPTURE(trial);
    const auto c = ellipsoid_pair<S, D>(rng);
    REQUIRE(c.type3_status() == rk::Status::ok);
    all_objective_measures<S, D>(c, random_motion<S, D>(rng), rng);
  }
}

TEMPLATE_TEST_CASE_SIG("objectivity: pure spin about n leaves every objective measure unchanged",
                       "[objectivity][spin]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  // Observer spin about the contact normal through an arbitrary point: dΩ = s n (3D), the
  // in-plane rotation (2D). Compares each measure before/after with a fixed, exact motion.
  rt::Random rng(1004);
  const auto c = ellipsoid_pair<S, D>(rng);
  const auto m = random_motion<S, D>(rng);
  Rv<S, D> dO;
  if constexpr (D == 3) {
    dO = S(0.9) * c.n();
  } else {
    dO(0) = S(0.9);
  }
  const V<S, D> dw = rng.template vector<V<S, D>>();
  const rk::PairMotion<S, D> m2 = superpose<S, D>(c, m, dw, dO);
  const double t = tol<S>();
  const double s = 10.0;  // |m|, |x|, |dΩ| are O(1): an absolute floor of 10·tol
  CHECK(rt::near(rk::deformation(c, m2), rk::deformation(c, m), t, t * s).ok);
  CHECK(rt::near(rk::relative_rotation(c, m2), rk::relative_rotation(c, m), t, t * s).ok);
  CHECK(rt::near(rk::rolling_type1_cross_n(c, m2), rk::rolling_type1_cross_n(c, m), t, t * s).ok);
  CHECK(rt::near(rk::rolling_type3(c, m2), rk::rolling_type3(c, m), t, t * s).ok);
  CHECK(rt::near(rk::rolling_type2_vector(c, m2), rk::rolling_type2_vector(c, m), t, t * s).ok);
  if constexpr (D == 3) CHECK(rt::near(rk::twist(c, m2), rk::twist(c, m), t, t * s).ok);
  // ... while the motion itself did change (the spin is not a no-op)
  CHECK((m2.vector() - m.vector()).cwiseAbs().maxCoeff() > 0.5);
}

// ---- the non-objective measures of theory §3.8 -----------------------------------------

TEMPLATE_TEST_CASE_SIG("objectivity: tangential_average (eq. 7) changes by (dw + dOmega x x^c).t",
                       "[objectivity][non-objective][tangential-average]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(1005);
  for (int trial = 0; trial < 6; ++trial) {
    CAPTURE(trial);
    const auto c = trial % 2 ? ellipsoid_pair<S, D>(rng)
                             : sphere_pair<S, D>(rng.template vector<V<S, D>>(),
                                                 random_unit<S, D>(rng), S(1), S(1 + trial));
    const auto m = random_motion<S, D>(rng);
    const V<S, D> t = trial < 3 ? rk::tangent_basis(c.n()).t1() : random_unit<S, D>(rng);
    const auto f = [t](const rk::Contact<S, D>& cc, const rk::PairMotion<S, D>& mm) {
      return rk::tangential_average(cc, mm, t);
    };
    const auto rep = rt::objectivity_defect(f, c, m);
    INFO(rep.message());
    CHECK_FALSE(rep.ok);
    CHECK(rep.relative_defect > 1e-2);
    // the exact change predicted by theory §3.8, at the report's worst superposed motion
    const double expected = static_cast<double>((rep.dw + rot_x<S, D>(rep.dOmega, c.x_c())).dot(t));
    const Eigen::VectorXd change = rt::rigid_motion_change(f, c, m, rep.dw, rep.dOmega);
    REQUIRE(change.size() == 1);
    const double scale = 1.0 + c.x_c().norm();
    CHECK(rt::near(change(0), expected, tol<S>(), tol<S>() * scale).ok);
    CHECK(rt::near(Eigen::VectorXd(rep.after - rep.before), Eigen::VectorXd::Constant(1, expected),
                   tol<S>(), tol<S>() * scale)
              .ok);
    CHECK(std::abs(expected) > 1e-3);
    // and it is the t-component of the Option C rigid translation (theory §3.8, §5)
    const auto rc = rk::rigid_coordinates(c, m);
    CHECK(rt::near(rk::tangential_average(c, m, t), rc.dw_c.dot(t), tol<S>(), tol<S>() * 10).ok);
  }
}

TEMPLATE_TEST_CASE_SIG("objectivity: iwashita_oda_rolling changes by 1/2 P(dOmega x (r^p + r^q))",
                       "[objectivity][non-objective][iwashita-oda]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  rt::Random rng(1006);
  const auto f = [](const rk::Contact<S, D>& cc, const rk::PairMotion<S, D>& mm) {
    return rk::iwashita_oda_rolling(cc, mm);
  };
  SECTION("spheres with unequal radii: 1/2 (rho_p - rho_q) dOmega x n") {
    for (const S rq : {S(3), S(10), S(0.25)}) {
      CAPTURE(rq);
      const S rp = S(1);
      const V<S, D> n = random_unit<S, D>(rng);
      const auto c = sphere_pair<S, D>(rng.template vector<V<S, D>>(), n, rp, rq);
      const auto m = random_motion<S, D>(rng);
      const auto rep = rt::objectivity_defect(f, c, m);
      INFO(rep.message());
      CHECK_FALSE(rep.ok);
      CHECK(rep.relative_defect > 1e-2);
      const V<S, D> expected = (S(0.5) * (rp - rq) * rot_x<S, D>(rep.dOmega, n)).eval();
      const Eigen::VectorXd change = rt::rigid_motion_change(f, c, m, rep.dw, rep.dOmega);
      const double scale = 1.0 + static_cast<double>(rq);
      INFO("change " << change.transpose() << " expected " << expected.transpose());
      CHECK(rt::near(change, expected, tol<S>(), tol<S>() * scale).ok);
      CHECK(expected.norm() > S(1e-3));
    }
  }
  SECTION("off-centre references and ellipsoids: 1/2 P(dOmega x (r^p + r^q))") {
    for (int trial = 0; trial < 4; ++trial) {
      CAPTURE(trial);
      const auto c = trial % 2 ? ellipsoid_pair<S, D>(rng)
                               : sphere_pair<S, D>(V<S, D>::Zero(), random_unit<S, D>(rng), S(1),
                                                   S(1), (S(0.3) * rng.template vector<V<S, D>>()).eval(),
                                                   (S(0.3) * rng.template vector<V<S, D>>()).eval());
      const auto m = random_motion<S, D>(rng);
      const auto rep = rt::objectivity_defect(f, c, m);
      INFO(rep.message());
      CHECK_FALSE(rep.ok);
      const Mt<S, D> P = Mt<S, D>::Identity() - c.n() * c.n().transpose();
      const V<S, D> expected =
          (S(0.5) * P * rot_x<S, D>(rep.dOmega, V<S, D>(c.r_p() + c.r_q()))).eval();
      const Eigen::VectorXd change = rt::rigid_motion_change(f, c, m, rep.dw, rep.dOmega);
      CHECK(rt::near(change, expected, tol<S>(), tol<S>() * 10).ok);
      CHECK(expected.norm() > S(1e-3));
    }
  }
  SECTION("equal radii, centre references: objective (not flagged)") {
    for (int trial = 0; trial < 3; ++trial) {
      const S rho = S(0.5) + S(trial);
      const auto c = sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng), rho, rho);
      const auto m = random_motion<S, D>(rng);
      const auto rep = rt::objectivity_defect(f, c, m);
      INFO(rep.message());
      CHECK(rep.ok);
      CHECK(rt::flatten(f(c, m)).norm() > 1e-3);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("objectivity: rolling_velocity_luding is objective and = Type 3 - "
                       "1/2 (rho_p-rho_q)/(rho_p+rho_q) sliding",
                       "[objectivity][luding]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  // The issue text calls the Luding/LAMMPS rolling velocity non-objective; theory §3.9 says it is
  // objective (it depends on dθ^rel only). Settled here: objective, and it differs from Type 3
  // exactly by the sliding coupling term.
  rt::Random rng(1007);
  for (const S rq : {S(1), S(3), S(10)}) {
    CAPTURE(rq);
    const S rp = S(1);
    const S Rstar = rp * rq / (rp + rq);
    const auto c = sphere_pair<S, D>(rng.template vector<V<S, D>>(), random_unit<S, D>(rng), rp, rq);
    const auto m = random_motion<S, D>(rng);
    const auto f = [Rstar](const rk::Contact<S, D>& cc, const rk::PairMotion<S, D>& mm) {
      return rk::rolling_velocity_luding(cc, mm, Rstar);
    };
    const auto rep = rt::objectivity_defect(f, c, m);
    INFO(rep.message());
    CHECK(rep.ok);  // objective

    // own Type 3 − Luding difference for spheres: ½(ρp−ρq)/(ρp+ρq) P du^def
    const Mt<S, D> P = Mt<S, D>::Identity() - c.n() * c.n().transpose();
    const V<S, D> dv_p = m.du_p + rot_x<S, D>(m.dth_p, c.r_p());
    const V<S, D> dv_q = m.du_q + rot_x<S, D>(m.dth_q, c.r_q());
    const V<S, D> slide = P * (dv_q - dv_p);
    const V<S, D> diff = (rk::rolling_type3(c, m).value() - f(c, m)).eval();
    const V<S, D> expected = (S(0.5) * (rp - rq) / (rp + rq) * slide).eval();
    INFO("diff " << diff.transpose() << " expected " << expected.transpose());
    CHECK(rt::near(diff, expected, tol<S>(), tol<S>() * 10 * static_cast<double>(rq)).ok);
    if (rq != rp) CHECK(diff.norm() > S(1e-2));  // they really differ when sliding

    // no slip: Luding = Type 3 for any radii (build dū^def = 0, keep a normal part)
    rk::PairMotion<S, D> ns = m;
    ns.du_q = m.du_p + rot_x<S, D>(m.dth_p, c.r_p()) - rot_x<S, D>(m.dth_q, c.r_q()) +
              S(0.3) * c.n();
    CHECK(rt::near(rk::rolling_type3(c, ns).value(), f(c, ns), tol<S>(), tol<S>() * 10 * static_cast<double>(rq)).ok);
    CHECK(f(c, ns).norm() > S(1e-2));
  }
}

TEMPLATE_TEST_CASE_SIG("objectivity: rigid coordinates have weakened objectivity (C and B)",
                       "[objectivity][rigid][weakened]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  // theory §2 and §5: a superposed rigid motion (dw, dΩ) leaves y[0:core) unchanged and
  // adds exactly (dw + dΩ × x^c, dΩ) to the rigid coordinates, for both options.
  rt::Random rng(1008);
  for (int trial = 0; trial < 4; ++trial) {
    const auto c = trial % 2 ? ellipsoid_pair<S, D>(rng)
                             : sphere_pair<S, D>(rng.template vector<V<S, D>>(),
                                                 random_unit<S, D>(rng), S(1), S(2 + trial));
    const auto m = random_motion<S, D>(rng);
    const V<S, D> dw = rng.template vector<V<S, D>>();
    const Rv<S, D> dO = rng.template vector<Rv<S, D>>();
    const auto m2 = superpose<S, D>(c, m, dw, dO);
    const V<S, D> dwc = dw + rot_x<S, D>(dO, c.x_c());
    for (const auto which : {rk::RigidCoordinates::contact_mean, rk::RigidCoordinates::branch}) {
      CAPTURE(trial, static_cast<int>(which));
      const auto r1 = rk::rigid_coordinates(c, m, which);
      const auto r2 = rk::rigid_coordinates(c, m2, which);
      const double s = 10.0 * (1.0 + static_cast<double>(c.x_c().norm()));
      CHECK(rt::near(V<S, D>(r2.dw_c - r1.dw_c), dwc, tol<S>(), tol<S>() * s).ok);
      CHECK(rt::near(Rv<S, D>(r2.dOmega - r1.dOmega), dO, tol<S>(), tol<S>() * s).ok);
      rk::DecompositionOptions o;
      o.rigid = which;
      const auto y1 = rk::decompose(c, m, o).value().y;
      const auto y2 = rk::decompose(c, m2, o).value().y;
      using Mo = rk::Modes<S, D>;
      Eigen::Matrix<S, Mo::size, 1> dy = Eigen::Matrix<S, Mo::size, 1>::Zero();
      dy.template segment<D>(Mo::i_translation) = dwc;
      dy.template segment<rk::rot_dim(D)>(Mo::i_rotation) = dO;
      CHECK(rt::near(Eigen::Matrix<S, Mo::size, 1>(y2 - y1), dy, tol<S>(), tol<S>() * s).ok);
      // and the rigid coordinates themselves are flagged as non-objective
      const auto rep = rt::objectivity_defect(
          [which](const rk::Contact<S, D>& cc, const rk::PairMotion<S, D>& mm) {
            const auto r = rk::rigid_coordinates(cc, mm, which);
            Eigen::Matrix<S, rk::core_dim(D), 1> v;
            v << r.dw_c, r.dOmega;
            return v;
          },
          c, m);
      CHECK_FALSE(rep.ok);
    }
  }
}

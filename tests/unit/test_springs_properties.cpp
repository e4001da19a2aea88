// The contact law of springs.hpp (theory §13): p <-> q relabelling (theory §7), 2D = 3D embedding
// (theory §8), the spheres path against the general path with sphere_curvature, every bad-input
// status with the history unchanged, the unchecked entry against the checked one, float against
// double; along seeded random walks of two overlapping spheres with every mode on and the limits
// reached now and then.
#include <rollkin/rollkin.hpp>
#include <rollkin/springs.hpp>
#include <rollkin/testing.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "support/catch.hpp"

namespace {
namespace springs_props {
namespace rk = rollkin;
using V3 = Eigen::Vector3d;
using rk::HistoryTransport;
using rk::RollingSpringMeasure;
}  // namespace springs_props
}  // namespace

namespace {
namespace springs_props {

/// A law with every mode on and limits that the random steps below reach now and then.
rk::SpringLaw<double> random_law(HistoryTransport t, RollingSpringMeasure measure) {
  rk::SpringLaw<double> l;
  l.kn = 50;
  l.gamma_n = 0.3;
  l.kt = 20;
  l.gamma_t = 0.2;
  l.mu = 0.4;
  l.kr = 10;
  l.gamma_r = 0.1;
  l.mu_r = 0.3;
  l.ktw = 2;
  l.gamma_tw = 0.05;
  l.mu_tw = 0.5;
  l.transport = t;
  l.rolling = measure;
  return l;
}

/// A random step motion of size about `h`.
template <int D>
rk::PairMotion<double, D> random_step(rk::check::Random& r, double h) {
  rk::PairMotion<double, D> m;
  m.du_p = h * r.vector<rk::Vec<double, D>>();
  m.du_q = h * r.vector<rk::Vec<double, D>>();
  m.dth_p = h * r.vector<rk::Rot<double, D>>();
  m.dth_q = h * r.vector<rk::Rot<double, D>>();
  return m;
}

template <int D>
double max_abs(const rk::SpringResponse<double, D>& a) {
  return std::max({a.force.cwiseAbs().maxCoeff(), a.torque_p.cwiseAbs().maxCoeff(), a.torque_q.cwiseAbs().maxCoeff()});
}

/// Runs `steps` random steps of two overlapping spheres along a random walk of their centres,
/// calling f(contact at the end of the step, step motion).
template <int D, class F>
void random_walk(std::uint64_t seed, int steps, F&& f) {
  rk::check::Random r(seed);
  using V = rk::Vec<double, D>;
  V xp = r.vector<V>(), dir = r.vector<V>();
  dir /= dir.norm();
  const double rp = 1.0 + 0.2 * r.uniform(), rq = 0.5 + 0.1 * r.uniform();
  V xq = xp + (rp + rq - 0.02) * dir;
  for (int k = 0; k < steps; ++k) {
    auto m = random_step<D>(r, 0.01);
    xp += m.du_p;
    xq += m.du_q;
    // keep the overlap about 0.02: move q back onto the sphere of radius rp + rq − 0.02 around p
    const V l = xq - xp;
    const V xq_new = xp + (rp + rq - 0.02 - 0.005 * std::sin(0.3 * k)) * l / l.norm();
    m.du_q += xq_new - xq;
    xq = xq_new;
    f(rk::SphereContact<double, D>::unchecked(xp, xq, rp, rq), m, rp, rq);
  }
}

}  // namespace springs_props
}  // namespace

TEMPLATE_TEST_CASE_SIG("springs: p <-> q relabelling negates the force, swaps the torques and keeps the history",
                       "[springs]", ((int D), D), 2, 3) {
  using namespace springs_props;
  // Under p <-> q: n -> −n, the sliding spring (q's displacement relative to p's) changes sign,
  // the rolling spring (Type 3 and R_eff dθ^rel × n are order-free) and the twist (dθ^rel·n) do not.
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
    for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
      const auto law = random_law(t, measure);
      rk::SpringHistory<double, D> h1, h2;
      int sliding = 0;
      random_walk<D>(7, 60, [&](const rk::SphereContact<double, D>& c, const rk::PairMotion<double, D>& m, double rp,
                                double rq) {
        const auto c2 = rk::SphereContact<double, D>::unchecked(c.x_q(), c.x_p(), rq, rp);
        const auto a = rk::spring_update(law, c, m, 0.01, 0.7, h1).value();
        const auto b = rk::spring_update(law, c2, rk::swapped(m), 0.01, 0.7, h2).value();
        const double tol = 1e-12 * std::max(1.0, max_abs<D>(a));
        CHECK((a.force + b.force).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_p - b.torque_q).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_q - b.torque_p).cwiseAbs().maxCoeff() <= tol);
        CHECK(a.sliding == b.sliding);
        CHECK(a.rolling_limited == b.rolling_limited);
        CHECK(a.twisting_limited == b.twisting_limited);
        CHECK((h1.tangential + h2.tangential).norm() <= 1e-12);
        CHECK((h1.rolling - h2.rolling).norm() <= 1e-12);
        CHECK(std::abs(h1.twist - h2.twist) <= 1e-12);
        CHECK((h1.n + h2.n).norm() <= 1e-15);
        sliding += a.sliding;
      });
      CHECK(sliding > 0);
    }
}

TEST_CASE("springs: the 2D law is the 3D law of an in-plane motion", "[springs]") {
  using namespace springs_props;
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
    for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
      const auto law = random_law(t, measure);
      rk::SpringHistory<double, 2> h2;
      rk::SpringHistory<double, 3> h3;
      random_walk<2>(11, 60, [&](const rk::SphereContact<double, 2>& c, const rk::PairMotion<double, 2>& m, double rp,
                                 double rq) {
        const auto c3 = rk::SphereContact<double, 3>::unchecked(rk::detail::embed_vec<double>(c.x_p()), rk::detail::embed_vec<double>(c.x_q()), rp, rq);
        const auto m3 = rk::embed(m);
        const auto a = rk::spring_update(law, c, m, 0.01, 0.7, h2).value();
        const auto b = rk::spring_update(law, c3, m3, 0.01, 0.7, h3).value();
        const double tol = 1e-12 * std::max(1.0, max_abs<2>(a));
        CHECK((a.force - b.force.head<2>()).cwiseAbs().maxCoeff() <= tol);
        CHECK(std::abs(b.force(2)) <= tol);
        CHECK(std::abs(a.torque_p(0) - b.torque_p(2)) <= tol);
        CHECK(std::abs(a.torque_q(0) - b.torque_q(2)) <= tol);
        CHECK(b.torque_p.head<2>().cwiseAbs().maxCoeff() <= tol);
        CHECK(a.sliding == b.sliding);
        CHECK(a.rolling_limited == b.rolling_limited);
        CHECK((h2.tangential - h3.tangential.head<2>()).norm() <= 1e-12);
        CHECK((h2.rolling - h3.rolling.head<2>()).norm() <= 1e-12);
        CHECK(h3.twist == 0);
      });
    }
}

TEMPLATE_TEST_CASE_SIG("springs: the spheres path is the general path with sphere_curvature (project: with the radii)", "[springs]", ((int D), D), 2,
                       3) {
  using namespace springs_props;
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
    for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
      const auto law = random_law(t, measure);
      rk::SpringHistory<double, D> h1, h2;
      random_walk<D>(13, 60, [&](const rk::SphereContact<double, D>& c, const rk::PairMotion<double, D>& m, double,
                                 double) {
        const auto a = rk::spring_update(law, c, m, 0.01, 0.7, h1).value();
        // project's rates take the radii on the spheres path (LAMMPS's vtr), the lever arms on the
        // general one: the spheres path is the general path fed du^q − (δ/2) dθ^q × n and
        // du^p + (δ/2) dθ^p × n (radius − lever arm = δ/2 along n)
        auto mg = m;
        if (t == HistoryTransport::project) {
          const double h = c.overlap() / 2;
          mg.du_q -= h * rk::detail::rot_cross<double, D>(m.dth_q, c.n());
          mg.du_p += h * rk::detail::rot_cross<double, D>(m.dth_p, c.n());
        }
        const auto b = rk::spring_update(law, c.contact(), c.overlap(), c.effective_radius(), mg, 0.01, 0.7, h2).value();
        const double tol = 1e-12 * std::max(1.0, max_abs<D>(a));
        CHECK((a.force - b.force).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_p - b.torque_p).cwiseAbs().maxCoeff() <= tol);
        CHECK((a.torque_q - b.torque_q).cwiseAbs().maxCoeff() <= tol);
        CHECK(a.fn == Catch::Approx(b.fn).epsilon(1e-13));
        CHECK(a.sliding == b.sliding);
        CHECK((h1.rolling - h2.rolling).norm() <= 1e-12);
      });
    }
}

TEMPLATE_TEST_CASE_SIG("springs: spring_update_unchecked is spring_update without the checks, bitwise", "[springs]",
                       ((int D), D), 2, 3) {
  using namespace springs_props;
  using V = rk::Vec<double, D>;
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
    for (const auto measure : {RollingSpringMeasure::type3, RollingSpringMeasure::type1}) {
      const auto law = random_law(t, measure);
      rk::SpringHistory<double, D> h1, h2;
      int limited = 0;
      random_walk<D>(17, 60, [&](const rk::SphereContact<double, D>& c, const rk::PairMotion<double, D>& m, double,
                                 double) {
        const auto a = rk::spring_update(law, c, m, 0.01, 0.7, h1);
        rk::SpringResponse<double, D> b;
        b.fn = -1;  // overwritten
        REQUIRE(rk::spring_update_unchecked(law, c, m, 0.01, 0.7, h2, b) == rk::Status::ok);
        REQUIRE(a.ok());
        const auto& av = a.value();
        CHECK(av.force == b.force);
        CHECK(av.torque_p == b.torque_p);
        CHECK(av.torque_q == b.torque_q);
        CHECK(av.fn == b.fn);
        CHECK(av.sliding == b.sliding);
        CHECK(av.rolling_limited == b.rolling_limited);
        CHECK(av.twisting_limited == b.twisting_limited);
        CHECK(h1.tangential == h2.tangential);
        CHECK(h1.rolling == h2.rolling);
        CHECK(h1.twist == h2.twist);
        CHECK(h1.n == h2.n);
        limited += av.sliding + av.rolling_limited;
      });
      CHECK(limited > 0);
      // what it still refuses: a non-finite step (it reaches the result) and opposite normals,
      // with the zero response and the history unchanged
      const auto c = rk::SphereContact<double, D>::unchecked(V::Zero(), V::Unit(0), 0.6, 0.6);
      rk::PairMotion<double, D> m;
      m.du_q(D - 1) = std::numeric_limits<double>::quiet_NaN();
      rk::SpringHistory<double, D> h4;
      h4.n = V::Unit(0);
      h4.tangential = 1e-3 * V::Unit(1);
      rk::SpringResponse<double, D> r;
      r.fn = 1;
      CHECK(rk::spring_update_unchecked(law, c, m, 0.01, 0.7, h4, r) == rk::Status::non_finite_result);
      CHECK(r.fn == 0);
      CHECK(r.force == V::Zero());
      CHECK(h4.tangential == 1e-3 * V::Unit(1));
      CHECK(h4.n == V::Unit(0));
      if (t != HistoryTransport::project) {
        rk::SpringHistory<double, D> h3;
        h3.n = -V::Unit(0);
        CHECK(rk::spring_update_unchecked(law, c, rk::PairMotion<double, D>{}, 0.01, 0.7, h3, r) ==
              rk::Status::opposite_normals);
        CHECK(h3.n == -V::Unit(0));
      }
    }
}

TEST_CASE("springs: bad input gives its status and leaves the history unchanged", "[springs]") {
  using namespace springs_props;
  const auto law = random_law(HistoryTransport::exact, RollingSpringMeasure::type3);
  const auto c = rk::SphereContact<double, 3>::unchecked(V3::Zero(), V3(1.45, 0, 0), 1.0, 0.5);
  rk::SpringHistory<double, 3> h0;
  h0.tangential = V3(0, 1e-3, 2e-3);
  h0.rolling = V3(0, -1e-3, 0);
  h0.twist = 0.01;
  h0.n = V3::UnitX();
  rk::PairMotion<double, 3> m;
  m.du_q = V3(0, 1e-3, 0);
  m.dth_q = V3(1e-3, 0, 2e-3);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto expect = [&](rk::Status want, const rk::SpringLaw<double>& l, const rk::PairMotion<double, 3>& mm,
                          double dt, double me, rk::SpringHistory<double, 3> h) {
    const auto before = h;
    const auto r = rk::spring_update(l, c, mm, dt, me, h);
    CAPTURE(rk::status_name(want));
    CHECK(r.status() == want);
    CHECK_FALSE(r.ok());
    CHECK(r.value_or_fallback().force == V3::Zero());
    CHECK(h.tangential == before.tangential);
    CHECK(h.rolling == before.rolling);
    CHECK((h.twist == before.twist || (std::isnan(h.twist) && std::isnan(before.twist))));
    CHECK(h.n == before.n);
  };
  {
    auto h = h0;
    REQUIRE(rk::spring_update(law, c, m, 0.01, 1.0, h).ok());
  }
  auto bad_m = m;
  bad_m.dth_p(1) = nan;
  expect(rk::Status::non_finite_input, law, bad_m, 0.01, 1.0, h0);
  auto bad_h = h0;
  bad_h.rolling(2) = inf;
  expect(rk::Status::non_finite_input, law, m, 0.01, 1.0, bad_h);
  bad_h = h0;
  bad_h.twist = nan;
  expect(rk::Status::non_finite_input, law, m, 0.01, 1.0, bad_h);
  for (const double dt : {0.0, -0.01, nan, inf}) expect(rk::Status::invalid_time_step, law, m, dt, 1.0, h0);
  for (const double me : {0.0, -1.0, nan, inf}) expect(rk::Status::invalid_mass, law, m, 0.01, me, h0);
  double rk::SpringLaw<double>::*coefficients[] = {
      &rk::SpringLaw<double>::kn,      &rk::SpringLaw<double>::gamma_n, &rk::SpringLaw<double>::kt,
      &rk::SpringLaw<double>::gamma_t, &rk::SpringLaw<double>::mu,      &rk::SpringLaw<double>::kr,
      &rk::SpringLaw<double>::gamma_r, &rk::SpringLaw<double>::mu_r,    &rk::SpringLaw<double>::ktw,
      &rk::SpringLaw<double>::gamma_tw, &rk::SpringLaw<double>::mu_tw};
  for (auto k : coefficients)
    for (const double v : {-1.0, nan, inf}) {
      auto l = law;
      l.*k = v;
      CHECK(rk::validate(l) == rk::Status::invalid_law_parameter);
      expect(rk::Status::invalid_law_parameter, l, m, 0.01, 1.0, h0);
    }
  CHECK(rk::validate(law) == rk::Status::ok);
  CHECK(rk::validate(rk::SpringLaw<double>{}) == rk::Status::ok);  // all zero: valid (no force)
  // a stored normal that is not unit, or opposite to the new one (exact and classical transports)
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical}) {
    auto l = law;
    l.transport = t;
    bad_h = h0;
    bad_h.n = V3(0.5, 0, 0);
    expect(rk::Status::non_unit_normal, l, m, 0.01, 1.0, bad_h);
    bad_h.n = -V3::UnitX();
    bad_h.tangential = h0.tangential;
    expect(rk::Status::opposite_normals, l, m, 0.01, 1.0, bad_h);
  }
  // finite input whose result overflows
  auto huge = law;
  huge.kt = 1e300;
  huge.mu = 1e300;
  huge.kn = 1e300;
  bad_m = m;
  bad_m.du_q = V3(0, 1e300, 0);
  expect(rk::Status::non_finite_result, huge, bad_m, 0.01, 1.0, h0);
  // the general path: R_eff, the overlap, a singular curvature sum with Type 3 rolling on
  const auto cc = c.contact();
  rk::SpringHistory<double, 3> h = h0;
  for (const double re : {0.0, -1.0, nan}) {
    CHECK(rk::spring_update(law, cc, 0.05, re, m, 0.01, 1.0, h).status() == rk::Status::invalid_size);
    CHECK(h.tangential == h0.tangential);
  }
  CHECK(rk::spring_update(law, cc, nan, 0.3, m, 0.01, 1.0, h).status() == rk::Status::invalid_size);
  const auto flat = rk::make_contact(V3::Zero().eval(), V3(1, 0, 0).eval(), V3(0.5, 0, 0).eval(), V3::UnitX().eval(),
                                     rk::plane_curvature<double, 3>(), rk::plane_curvature<double, 3>())
                        .value();
  CHECK(rk::spring_update(law, flat, 0.05, 1.0, m, 0.01, 1.0, h).status() == rk::Status::singular_curvature_sum);
  CHECK(h.rolling == h0.rolling);
  auto type1 = law;
  type1.rolling = RollingSpringMeasure::type1;  // Type 1 needs no curvature sum
  CHECK(rk::spring_update(type1, flat, 0.05, 1.0, m, 0.01, 1.0, h).ok());
}

TEMPLATE_TEST_CASE_SIG("springs: float follows double", "[springs]", ((int D), D), 2, 3) {
  using namespace springs_props;
  for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project}) {
    const auto law = random_law(t, RollingSpringMeasure::type3);
    rk::SpringLaw<float> lawf;
    lawf.kn = float(law.kn), lawf.gamma_n = float(law.gamma_n), lawf.kt = float(law.kt);
    lawf.gamma_t = float(law.gamma_t), lawf.mu = float(law.mu), lawf.kr = float(law.kr);
    lawf.gamma_r = float(law.gamma_r), lawf.mu_r = float(law.mu_r), lawf.ktw = float(law.ktw);
    lawf.gamma_tw = float(law.gamma_tw), lawf.mu_tw = float(law.mu_tw), lawf.transport = t;
    rk::SpringHistory<double, D> hd;
    rk::SpringHistory<float, D> hf;
    random_walk<D>(17, 30, [&](const rk::SphereContact<double, D>& c, const rk::PairMotion<double, D>& m, double rp,
                               double rq) {
      const auto cf = rk::SphereContact<float, D>::unchecked(c.x_p().template cast<float>().eval(),
                                                             c.x_q().template cast<float>().eval(), float(rp), float(rq));
      const rk::PairMotion<float, D> mf{m.du_p.template cast<float>(), m.du_q.template cast<float>(),
                                        m.dth_p.template cast<float>(), m.dth_q.template cast<float>()};
      const auto a = rk::spring_update(law, c, m, 0.01, 0.7, hd).value();
      const auto b = rk::spring_update(lawf, cf, mf, 0.01f, 0.7f, hf).value();
      // float ε = 6e-8, amplified by the overlap's cancellation δ = ρp + ρq − ℓ (ℓ/δ ≈ 75) and
      // summed by the springs over the walk: 7e-6 of the response measured, 5e-5 allowed
      const double scale = std::max(1.0, max_abs<D>(a));
      CHECK((a.force - b.force.template cast<double>()).cwiseAbs().maxCoeff() <= 5e-5 * scale);
      CHECK((a.torque_q - b.torque_q.template cast<double>()).cwiseAbs().maxCoeff() <= 5e-5 * scale);
      CHECK((a.torque_p - b.torque_p.template cast<double>()).cwiseAbs().maxCoeff() <= 5e-5 * scale);
    });
  }
}

TEST_CASE("springs: raw DEM arrays through Eigen::Map give the same update", "[springs]") {
  using namespace springs_props;
  using Map3 = Eigen::Map<const Eigen::Vector3d>;
  // a LAMMPS-style layout: x[i], v[i], omega[i] rows of double[3]; p = j, q = i
  const double x[2][3] = {{0.1, 0.2, 0.3}, {1.5, 0.25, 0.2}}, v[2][3] = {{0.1, 0.2, -0.1}, {-0.3, 0.1, 0.05}},
               omega[2][3] = {{1.0, -2.0, 0.5}, {0.3, 0.7, -1.1}}, radius[2] = {0.6, 0.85};
  const double dt = 1e-3, m_eff = 0.4;
  const auto law = random_law(HistoryTransport::exact, RollingSpringMeasure::type3);
  const int i = 0, j = 1;
  rk::SpringHistory<double, 3> h1, h2;
  const auto c1 = rk::SphereContact<double, 3>::unchecked(Map3(x[j]), Map3(x[i]), radius[j], radius[i]);
  const rk::PairMotion<double, 3> m1{Map3(v[j]) * dt, Map3(v[i]) * dt, Map3(omega[j]) * dt, Map3(omega[i]) * dt};
  const V3 xj(x[j][0], x[j][1], x[j][2]), xi(x[i][0], x[i][1], x[i][2]);
  const auto c2 = rk::SphereContact<double, 3>::unchecked(xj, xi, radius[j], radius[i]);
  rk::PairMotion<double, 3> m2;
  m2.du_p = V3(v[j][0], v[j][1], v[j][2]) * dt;
  m2.du_q = V3(v[i][0], v[i][1], v[i][2]) * dt;
  m2.dth_p = V3(omega[j][0], omega[j][1], omega[j][2]) * dt;
  m2.dth_q = V3(omega[i][0], omega[i][1], omega[i][2]) * dt;
  for (int k = 0; k < 3; ++k) {
    const auto a = rk::spring_update(law, c1, m1, dt, m_eff, h1);
    const auto b = rk::spring_update(law, c2, m2, dt, m_eff, h2);
    REQUIRE(a.ok());
    CHECK(a.value().force == b.value().force);
    CHECK(a.value().torque_q == b.value().torque_q);
    CHECK(a.value().force.norm() > 0);
  }
}

// The contact law of springs.hpp with the bodies' step rotations given (step_rotation, once per
// body and step; theory §10): every output bit equal to the law that computes them itself, along
// seeded random walks of two overlapping spheres, float and double, every transport, rolling and
// twisting on and off, step angles from DEM size (the series of quat_of) to about π; the
// per-body rotations stored in a raw array of 4 scalars per body and read back through
// Eigen::Map; the checked overload the same (double); 2D (no quaternion) the same. And the
// `sliding_only` overloads (rolling and twisting compiled out; also as `SpringModes<true>`) against
// the untagged ones for a law with both off, every transport, 2D and 3D, with and without the given rotations.
#include <rollkin/rollkin.hpp>
#include <rollkin/springs.hpp>
#include <rollkin/testing.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "support/catch.hpp"
#include "support/configs.hpp"

namespace {
namespace springs_rot {
namespace rk = rollkin;
using rk::HistoryTransport;

/// Every bit of a and b the same (memcmp: −0 ≠ +0, NaN = the same NaN).
template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
template <class S, int D>
bool same_response(const rk::SpringResponse<S, D>& a, const rk::SpringResponse<S, D>& b) {
  return same_bits(a.force, b.force) && same_bits(a.torque_p, b.torque_p) && same_bits(a.torque_q, b.torque_q) &&
         same_bits(a.fn, b.fn) && a.sliding == b.sliding && a.rolling_limited == b.rolling_limited &&
         a.twisting_limited == b.twisting_limited;
}
template <class S, int D>
bool same_history(const rk::SpringHistory<S, D>& a, const rk::SpringHistory<S, D>& b) {
  return same_bits(a.tangential, b.tangential) && same_bits(a.rolling, b.rolling) && same_bits(a.twist, b.twist) &&
         same_bits(a.n, b.n);
}

/// Every mode on with limits the walk reaches, rolling (kr) and twisting (ktw) as asked.
template <class S>
rk::SpringLaw<S> law_of(HistoryTransport t, bool rolling, bool twisting) {
  rk::SpringLaw<S> l;
  l.kn = S(50), l.gamma_n = S(0.3), l.kt = S(20), l.gamma_t = S(0.2), l.mu = S(0.4);
  l.kr = rolling ? S(10) : S(0), l.gamma_r = S(0.1), l.mu_r = S(0.3);
  l.ktw = twisting ? S(2) : S(0), l.gamma_tw = S(0.05), l.mu_tw = S(0.5);
  l.transport = t;
  return l;
}

/// A walk of two overlapping spheres (overlap about 0.02), translations about 0.01 and step
/// rotations about `angle` per step; f(contact at the end of the step, step motion).
template <class S, int D, class F>
void walk(std::uint64_t seed, int steps, double angle, F&& f) {
  rk::check::Random r(seed);
  using V = rk::Vec<double, D>;
  V xp = r.vector<V>(), dir = r.vector<V>();
  dir /= dir.norm();
  const double rp = 1.0 + 0.2 * r.uniform(), rq = 0.5 + 0.1 * r.uniform();
  V xq = xp + (rp + rq - 0.02) * dir;
  for (int k = 0; k < steps; ++k) {
    const V du_p = 0.01 * r.vector<V>(), du_q = 0.01 * r.vector<V>();
    const rk::Rot<double, D> dth_p = angle * r.vector<rk::Rot<double, D>>(),
                             dth_q = angle * r.vector<rk::Rot<double, D>>();
    xp += du_p;
    const V l = xq + du_q - xp;
    const V xq_new = xp + (rp + rq - 0.02 - 0.005 * std::sin(0.3 * k)) * l / l.norm();
    const rk::PairMotion<S, D> m{du_p.template cast<S>(), V(xq_new - xq).template cast<S>(),
                                 dth_p.template cast<S>(), dth_q.template cast<S>()};
    xq = xq_new;
    f(rk::SphereContact<S, D>::unchecked(xp.template cast<S>().eval(), xq.template cast<S>().eval(), S(rp), S(rq)),
      m);
  }
}

/// One step of the law without and with the given step rotations (h1, r1 and h2, r2); true if
/// both are ok and every output bit is the same.
template <class S, int D>
bool both_same(const rk::SpringLaw<S>& law, const rk::SphereContact<S, D>& c, const rk::PairMotion<S, D>& m,
               const rk::StepRotation<S, D>& rot_p, const rk::StepRotation<S, D>& rot_q, rk::SpringHistory<S, D>& h1,
               rk::SpringHistory<S, D>& h2, rk::SpringResponse<S, D>& r1) {
  rk::SpringResponse<S, D> r2;
  r1.fn = S(-1), r2.fn = S(-2);  // overwritten
  const rk::Status s1 = rk::spring_update_unchecked(law, c, m, S(0.01), S(0.7), h1, r1);
  const rk::Status s2 = rk::spring_update_unchecked(law, c, m, rot_p, rot_q, S(0.01), S(0.7), h2, r2);
  return s1 == rk::Status::ok && s2 == s1 && same_response(r1, r2) && same_history(h1, h2);
}

/// The law with and without the given step rotations along one walk, bitwise; returns the
/// number of steps at a limit (sliding or rolling), so that the caps are exercised.
template <class S, int D>
int compare_walk(HistoryTransport t, bool rolling, bool twisting, double angle, std::uint64_t seed) {
  const auto law = law_of<S>(t, rolling, twisting);
  rk::SpringHistory<S, D> h1, h2, h3, h4;
  // the per-body rotations in a raw array of 4 scalars per body (p = body 0, q = body 1)
  std::vector<S> buf(8);
  using Map4 = Eigen::Map<Eigen::Matrix<S, 4, 1>>;
  using CMap4 = Eigen::Map<const Eigen::Matrix<S, 4, 1>>;
  int limited = 0;
  walk<S, D>(seed, 40, angle, [&](const rk::SphereContact<S, D>& c, const rk::PairMotion<S, D>& m) {
    rk::StepRotation<S, D> rot_p = rk::step_rotation(m.dth_p), rot_q = rk::step_rotation(m.dth_q);
    if constexpr (D == 3) {  // through the raw array
      Map4(buf.data()) = rot_p.q;
      Map4(buf.data() + 4) = rot_q.q;
      rot_p = rk::StepRotation<S, 3>{CMap4(buf.data())};
      rot_q = rk::StepRotation<S, 3>{CMap4(buf.data() + 4)};
    }
    rk::SpringResponse<S, D> a;
    CHECK(both_same<S, D>(law, c, m, rot_p, rot_q, h1, h2, a));
    if constexpr (std::is_same<S, double>::value) {  // the checked overloads: the same again
      const auto ca = rk::spring_update(law, c, m, S(0.01), S(0.7), h3);
      const auto cb = rk::spring_update(law, c, m, rot_p, rot_q, S(0.01), S(0.7), h4);
      CHECK(ca.status() == cb.status());
      CHECK(same_response(ca.value_or_fallback(), cb.value_or_fallback()));
      CHECK(same_response(a, ca.value_or_fallback()));
      CHECK(same_history(h3, h4));
    }
    limited += a.sliding + a.rolling_limited;
  });
  return limited;
}

static_assert(std::is_same_v<rk::SpringModes<true>, rk::SlidingOnly>);
static_assert(std::is_same_v<rk::SpringModes<false>, rk::ModesOfLaw>);

/// The tagged (sliding_only, as SpringModes<true> and by name) and untagged calls along one walk
/// with rolling and twisting off,
/// bitwise (with the given step rotations in 3D too); returns the steps at the sliding limit.
template <class S, int D>
int compare_sliding_only(HistoryTransport t, double angle, std::uint64_t seed) {
  const auto law = law_of<S>(t, false, false);
  rk::SpringHistory<S, D> h1, h2, h3, h4;
  int limited = 0;
  walk<S, D>(seed, 40, angle, [&](const rk::SphereContact<S, D>& c, const rk::PairMotion<S, D>& m) {
    rk::SpringResponse<S, D> r1, r2, r3, r4;
    r1.fn = S(-1), r2.fn = S(-2), r3.fn = S(-3), r4.fn = S(-4);  // overwritten
    const rk::Status s1 = rk::spring_update_unchecked(law, c, m, S(0.01), S(0.7), h1, r1);
    const rk::Status s2 = rk::spring_update_unchecked(rk::SpringModes<true>{}, law, c, m, S(0.01), S(0.7), h2, r2);
    CHECK(s1 == rk::Status::ok);
    CHECK(s2 == s1);
    CHECK(same_response(r1, r2));
    CHECK(same_history(h1, h2));
    const auto rot_p = rk::step_rotation(m.dth_p), rot_q = rk::step_rotation(m.dth_q);
    const rk::Status s3 = rk::spring_update_unchecked(law, c, m, rot_p, rot_q, S(0.01), S(0.7), h3, r3);
    const rk::Status s4 =
        rk::spring_update_unchecked(rk::sliding_only, law, c, m, rot_p, rot_q, S(0.01), S(0.7), h4, r4);
    CHECK(s4 == s3);
    CHECK(same_response(r3, r4));
    CHECK(same_history(h3, h4));
    limited += r1.sliding;
  });
  return limited;
}

}  // namespace springs_rot
}  // namespace

TEMPLATE_TEST_CASE("springs: the given step rotations give the law's results bitwise (3D)", "[springs]",
                   ROLLKIN_TEST_SCALARS) {
  using namespace springs_rot;
  using S = TestType;
  // DEM-size angles (|dθ| < 0.01: quat_of's series), just above the series, and up to about π
  for (const double angle : {1e-4, 2e-3, 0.03, 0.4, 1.7})
    for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project})
      for (const bool rolling : {false, true})
        for (const bool twisting : {false, true}) {
          CAPTURE(angle, static_cast<int>(t), rolling, twisting);
          const int limited = compare_walk<S, 3>(t, rolling, twisting, angle, 29);
          if (angle < 0.1) CHECK(limited > 0);
        }
  // the series boundary itself: |dθ|² on either side of quat_of's 1e-4
  const auto law = law_of<S>(HistoryTransport::exact, true, true);
  const auto c = rk::SphereContact<S, 3>::unchecked(rk::Vec<S, 3>::Zero(), rk::Vec<S, 3>(S(1.45), S(0.1), S(0)),
                                                   S(1), S(0.5));
  for (const S a : {S(0.01) * (S(1) - std::numeric_limits<S>::epsilon()), S(0.01),
                    S(0.01) * (S(1) + std::numeric_limits<S>::epsilon())}) {
    const rk::PairMotion<S, 3> m{rk::Vec<S, 3>::Zero(), rk::Vec<S, 3>(S(0), S(1e-3), S(0)),
                                 rk::Vec<S, 3>(a, S(0), S(0)), rk::Vec<S, 3>(S(0), S(0), -a)};
    rk::SpringHistory<S, 3> h1, h2;
    rk::SpringResponse<S, 3> r1;
    CHECK(both_same<S, 3>(law, c, m, rk::step_rotation(m.dth_p), rk::step_rotation(m.dth_q), h1, h2, r1));
  }
}

TEST_CASE("springs: the given step rotations in 2D are empty and change nothing", "[springs]") {
  using namespace springs_rot;
  static_assert(std::is_empty<rk::StepRotation<double, 2>>::value, "2D: no quaternion");
  for (const auto t : {HistoryTransport::exact, HistoryTransport::project})
    CHECK(compare_walk<double, 2>(t, true, false, 0.03, 31) > 0);
}

TEMPLATE_TEST_CASE("springs: sliding_only gives the law's results bitwise (rolling and twisting off)", "[springs]",
                   ROLLKIN_TEST_SCALARS) {
  using namespace springs_rot;
  using S = TestType;
  for (const double angle : {2e-3, 0.03, 0.4})
    for (const auto t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project}) {
      CAPTURE(angle, static_cast<int>(t));
      const int limited3 = compare_sliding_only<S, 3>(t, angle, 37);
      const int limited2 = compare_sliding_only<S, 2>(t, angle, 41);
      if (angle < 0.1) CHECK(limited3 + limited2 > 0);
    }
}

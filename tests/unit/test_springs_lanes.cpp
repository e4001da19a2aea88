// springs_lanes.hpp: the contact law on blocks of sphere (3D) and disk (2D) contacts, two at a
// time in SSE2 lanes, four in AVX2 and eight in AVX-512 lanes (g++) where the CPU has them
// (double, the step rotations given; theory §13): every output (force, torques, fn, the three
// limit flags), every history and every status bitwise the scalar spring_update_unchecked's,
// along seeded random walks of many contacts at once: rolling and twisting on and off (and
// `sliding_only`), every transport, sliding/rolling/twisting at their limits and not, contacts
// that start anew (zero history), lanes that take the rare paths the scalar law re-runs (step
// rotations outside the series of rotvec_of, 2D angles outside that of angle_sin_versine,
// opposite normals, a non-finite motion), and block sizes odd and even (the last contact alone);
// and blocks whose contacts carry laws of their own (SpringLaneContact::law): other coefficients
// per lane (a zero stiffness in some lanes), one other law for every lane, and laws of another
// kind (transport, modes on) that go alone.
#include <rollkin/springs_lanes.hpp>
#include <rollkin/testing.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "support/catch.hpp"

namespace {
namespace springs_lanes {
#if defined(ROLLKIN_TEST_SANITIZED) && ROLLKIN_TEST_SANITIZED
constexpr int kSteps = 8;  // the asan preset: a quarter of the walks' steps (every case still met)
#else
constexpr int kSteps = 30;
#endif
namespace rk = rollkin;
using rk::HistoryTransport;

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
template <int Dim>
bool same_response(const rk::SpringResponse<double, Dim>& a, const rk::SpringResponse<double, Dim>& b) {
  return same_bits(a.force, b.force) && same_bits(a.torque_p, b.torque_p) && same_bits(a.torque_q, b.torque_q) &&
         same_bits(a.fn, b.fn) && a.sliding == b.sliding && a.rolling_limited == b.rolling_limited &&
         a.twisting_limited == b.twisting_limited;
}
template <int Dim>
bool same_history(const rk::SpringHistory<double, Dim>& a, const rk::SpringHistory<double, Dim>& b) {
  return same_bits(a.tangential, b.tangential) && same_bits(a.rolling, b.rolling) && same_bits(a.twist, b.twist) &&
         same_bits(a.n, b.n);
}

/// Limits the walks reach (some contacts slide, roll or twist at their limit, others stick).
rk::SpringLaw<double> law_of(HistoryTransport t, bool on, rk::TwistCap cap) {
  rk::SpringLaw<double> l;
  l.kn = 50, l.gamma_n = 0.3, l.kt = 20, l.gamma_t = 0.2, l.mu = 0.4;
  l.kr = on ? 10 : 0, l.gamma_r = 0.1, l.mu_r = 0.3;
  l.ktw = on ? 2 : 0, l.gamma_tw = 0.05, l.mu_tw = 0.5;
  l.transport = t;
  l.twist_cap = cap;
  return l;
}

/// One contact's walk: two overlapping spheres (disks), translations about 0.01 and step
/// rotations about `angle` per step.
template <int Dim>
struct Walk {
  rk::Vec<double, Dim> xp, xq;
  double rp, rq, angle, m_eff;
  rk::SpringHistory<double, Dim> h_scalar, h_lanes;
};

struct Stats {
  long evaluations = 0, not_ok = 0, capped = 0, rare_angle = 0, own_law = 0, other_kind = 0, zero_kt_capped = 0;
};

/// What the contacts' own laws are (SpringLaneContact::law); `block`: the block's law itself (by
/// pointer, whose kind the lanes do not test), none for every fifth.
enum class OwnLaws { none, per_contact, shared, block };

/// Contact i's own law at a step: the block's with every coefficient scaled (the modes on and
/// off kept, unless `kinds`: then some contacts change their transport or rolling/twisting on
/// and off, which the block sends to the scalar call), some with kt = 0; nullptr for every sixth.
const rk::SpringLaw<double>* own_law(OwnLaws own, const rk::SpringLaw<double>& law, std::size_t i, bool kinds,
                                     rk::check::Random& r, rk::SpringLaw<double>& l) {
  if (own == OwnLaws::block) return i % 5 == 1 ? nullptr : &law;
  if (own == OwnLaws::none || (own == OwnLaws::per_contact && i % 6 == 0)) return nullptr;
  l = law;
  for (double* c : {&l.kn, &l.gamma_n, &l.kt, &l.gamma_t, &l.mu, &l.kr, &l.gamma_r, &l.mu_r, &l.ktw, &l.gamma_tw,
                    &l.mu_tw})
    *c *= 1.0 + 0.5 * r.uniform();  // uniform() is in [-1, 1]
  if (own == OwnLaws::shared) return &l;
  if (i % 13 == 5) l.kt = 0;
  if (kinds && i % 10 == 7) l.transport = law.transport == HistoryTransport::exact ? HistoryTransport::classical
                                                                                  : HistoryTransport::exact;
  if (kinds && i % 9 == 4) l.kr = law.kr > 0 ? 0.0 : 3.0;
  if (kinds && i % 8 == 3) l.ktw = law.ktw > 0 ? 0.0 : 1.0;
  return &l;
}

/// `steps` steps of `walks.size()` contacts: every contact evaluated by the scalar call and by
/// spring_update_lanes on the block, compared bit by bit.
template <int Dim, class Modes>
void run(Modes modes, const rk::SpringLaw<double>& law, std::size_t count, std::uint64_t seed, int steps, Stats& st,
         rk::SimdPath path, OwnLaws own = OwnLaws::none) {
  using V3 = rk::Vec<double, Dim>;  // (2D: a 2-vector)
  using R = rk::Rot<double, Dim>;
  rk::check::Random r(seed);
  std::vector<Walk<Dim>> walks(count);
  for (std::size_t i = 0; i < count; ++i) {
    Walk<Dim>& w = walks[i];
    w.xp = r.vector<V3>();
    V3 dir = r.vector<V3>();
    dir /= dir.norm();
    w.rp = 1.0 + 0.2 * r.uniform();
    w.rq = 0.5 + 0.1 * r.uniform();
    w.xq = w.xp + (w.rp + w.rq - 0.02) * dir;
    w.angle = i % 5 == 3 ? 0.05 : 0.002;  // every fifth outside the series (3D: rotvec_of, 2D: mostly)
    w.m_eff = 0.2 + 0.1 * r.uniform();
  }
  const double dt = 0.01;
  std::vector<rk::SpringLaneContact<double, Dim>> block(count);
  std::vector<rk::StepRotation<double, Dim>> rot_p(count), rot_q(count);
  std::vector<rk::SpringResponse<double, Dim>> out_lanes(count);
  std::vector<rk::Status> status(count);
  std::vector<rk::SpringLaw<double>> laws(count);
  rk::SpringLaw<double> shared;
  for (int k = 0; k < steps; ++k) {
    if (own == OwnLaws::shared) own_law(own, law, 0, false, r, shared);
    for (std::size_t i = 0; i < count; ++i) {
      Walk<Dim>& w = walks[i];
      const V3 du_p = 0.01 * r.vector<V3>(), du_q = 0.01 * r.vector<V3>();
      const R dth_p = w.angle * r.vector<R>(), dth_q = w.angle * r.vector<R>();
      w.xp += du_p;
      const V3 l = w.xq + du_q - w.xp;
      const V3 xq_new = w.xp + (w.rp + w.rq - 0.02 - 0.01 * std::sin(0.3 * k + double(i))) * l / l.norm();
      rk::SpringLaneContact<double, Dim>& b = block[i];
      b.x_p = w.xp;
      b.x_q = xq_new;
      b.rho_p = w.rp;
      b.rho_q = w.rq;
      const auto c = rk::SphereContact<double, Dim>::unchecked(w.xp, xq_new, w.rp, w.rq);
      b.step = rk::PairMotion<double, Dim>{du_p, V3(xq_new - w.xq), dth_p, dth_q};
      w.xq = xq_new;
      if ((k + int(i)) % 17 == 0) w.h_scalar = w.h_lanes = rk::SpringHistory<double, Dim>{};  // anew
      if (k == 5 && i % 7 == 2) w.h_scalar.n = w.h_lanes.n = -c.n();  // opposite normals
      if (k == 6 && i % 11 == 4) b.step.du_q(1) = std::numeric_limits<double>::quiet_NaN();
      rot_p[i] = rk::step_rotation(b.step.dth_p);
      rot_q[i] = rk::step_rotation(b.step.dth_q);
      b.rot_p = Dim == 3 ? &rot_p[i] : nullptr;  // 2D: unused (the law takes none)
      b.rot_q = Dim == 3 ? &rot_q[i] : nullptr;
      b.m_eff = w.m_eff;
      b.h = &w.h_lanes;
      b.out = &out_lanes[i];
      out_lanes[i] = rk::SpringResponse<double, Dim>{};
      b.law = own == OwnLaws::shared ? &shared
                                     : own_law(own, law, i, std::is_same_v<Modes, rk::ModesOfLaw>, r, laws[i]);
    }
    rk::spring_update_lanes(modes, law, block.data(), count, dt, status.data(), path);
    for (std::size_t i = 0; i < count; ++i) {
      Walk<Dim>& w = walks[i];
      const rk::SpringLaneContact<double, Dim>& b = block[i];
      rk::SpringResponse<double, Dim> o;
      const rk::SpringLaw<double>& lc = b.law ? *b.law : law;
      const rk::Status s = rk::spring_update_unchecked(
          modes, lc, rk::SphereContact<double, Dim>::unchecked(b.x_p, b.x_q, b.rho_p, b.rho_q), b.step, rot_p[i],
          rot_q[i], dt, w.m_eff, w.h_scalar, o);
      INFO("contact " << i << " of " << count << ", step " << k << ", status " << rk::status_name(s));
      REQUIRE(status[i] == s);
      REQUIRE(same_response(out_lanes[i], o));
      REQUIRE(same_history(w.h_lanes, w.h_scalar));
      ++st.evaluations;
      st.not_ok += s != rk::Status::ok;
      st.capped += o.sliding || o.rolling_limited || o.twisting_limited;
      st.rare_angle += std::abs(b.step.dth_p(0)) > 0.01;
      st.own_law += b.law != nullptr;
      st.other_kind += lc.transport != law.transport || (lc.kr > 0) != (law.kr > 0) || (lc.ktw > 0) != (law.ktw > 0);
      st.zero_kt_capped += lc.kt == 0 && o.sliding;
      if (s != rk::Status::ok) w.h_scalar = w.h_lanes = rk::SpringHistory<double, Dim>{};  // as a driver would
    }
  }
}

TEMPLATE_TEST_CASE_SIG("the law in lanes: bitwise the scalar call, every output, history and status",
                       "[springs][lanes]", ((int Dim), Dim), 3, 2) {
  // the blocks gather and scatter as rows of four doubles (the layout of Eigen's default alignment)
  STATIC_REQUIRE(rk::detail::kLaneRows<Dim>);
  Stats st;
  std::uint64_t seed = 20261225;
  // generic: two lanes (SSE2); avx2: four where the CPU has AVX2; avx512: eight (g++) where it has
  // AVX-512 (else the widest below)
  for (const rk::SimdPath path : {rk::SimdPath::generic, rk::SimdPath::avx2, rk::SimdPath::avx512}) {
    for (const HistoryTransport t : {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project}) {
      for (const rk::TwistCap cap : {rk::TwistCap::moment, rk::TwistCap::rate_sign}) {
        if (Dim == 2 && cap == rk::TwistCap::rate_sign) continue;  // no twist in 2D
        for (const std::size_t count : {std::size_t{2}, std::size_t{4}, std::size_t{39}, std::size_t{64}}) {
          INFO("path " << int(path) << ", transport " << int(t) << ", twist cap " << int(cap) << ", " << count
                       << " contacts");
          run<Dim>(rk::modes_of_law, law_of(t, true, cap), count, ++seed, kSteps, st, path);
          run<Dim>(rk::modes_of_law, law_of(t, false, cap), count, ++seed, kSteps, st, path);
          run<Dim>(rk::sliding_only, law_of(t, false, cap), count, ++seed, kSteps, st, path);
        }
      }
    }
  }
  // the walks reached what the lanes must get right
  CHECK(st.capped > st.evaluations / 20);
  CHECK(st.capped < st.evaluations - st.evaluations / 20);
  CHECK(st.not_ok > 0);
  CHECK(st.rare_angle > st.evaluations / 10);
}

TEMPLATE_TEST_CASE_SIG("the law in lanes: each contact with a law of its own, bitwise its scalar call", "[springs][lanes]",
                       ((int Dim), Dim), 3, 2) {
  Stats st;
  std::uint64_t seed = 20261226;
  for (const rk::SimdPath path : {rk::SimdPath::generic, rk::SimdPath::avx2, rk::SimdPath::avx512}) {
    for (const HistoryTransport t : {HistoryTransport::exact, HistoryTransport::project}) {
      for (const rk::TwistCap cap : {rk::TwistCap::moment, rk::TwistCap::rate_sign}) {
        for (const std::size_t count : {std::size_t{4}, std::size_t{39}, std::size_t{64}}) {
          for (const OwnLaws own : {OwnLaws::per_contact, OwnLaws::shared, OwnLaws::block}) {
            INFO("path " << int(path) << ", transport " << int(t) << ", twist cap " << int(cap) << ", " << count
                         << " contacts, own laws " << int(own));
            run<Dim>(rk::modes_of_law, law_of(t, true, cap), count, ++seed, kSteps, st, path, own);
            run<Dim>(rk::modes_of_law, law_of(t, false, cap), count, ++seed, kSteps, st, path, own);
            run<Dim>(rk::sliding_only, law_of(t, false, cap), count, ++seed, kSteps, st, path, own);
          }
        }
      }
    }
  }
  CHECK(st.own_law > st.evaluations / 2);
  CHECK(st.other_kind > st.evaluations / 20);
  CHECK(st.zero_kt_capped > 0);
  CHECK(st.capped > st.evaluations / 20);
  CHECK(st.not_ok > 0);
}

TEMPLATE_TEST_CASE_SIG("the law in lanes: an empty block and one contact", "[springs][lanes]", ((int Dim), Dim), 3,
                       2) {
  rk::Status s = rk::Status::ok;
  for (const rk::SimdPath path : {rk::SimdPath::generic, rk::SimdPath::avx2}) {
    const rk::SpringLaneContact<double, Dim>* none = nullptr;
    rk::spring_update_lanes(rk::modes_of_law, law_of(HistoryTransport::exact, true, rk::TwistCap::moment), none, 0,
                            0.01, &s, path);
    CHECK(s == rk::Status::ok);
    Stats st;
    run<Dim>(rk::modes_of_law, law_of(HistoryTransport::exact, true, rk::TwistCap::moment), 1, 7, 20, st, path);
    CHECK(st.evaluations == 20);
  }
}

}  // namespace springs_lanes
}  // namespace

#pragma once
/// @file springs_lanes.hpp
/// @brief springs.hpp's contact law on a block of sphere (3D) or disk (2D) contacts at once
/// (double, the step rotations given; theory §13): `spring_update_lanes` evaluates the contacts eight at a time in
/// AVX-512 lanes (g++), four in AVX2 lanes or two in SSE2 lanes, as the CPU and ROLLKIN_SIMD
/// allow, each lane bitwise `spring_update_unchecked(modes, law, c, step, rot_p, rot_q, dt,
/// m_eff, h, out)`. The lanes run the same templates as the scalar call (`sphere_spring_kernel`
/// instantiated for `detail::DoubleLanes`, detail/lanes.hpp); a lane whose contact takes a rare
/// path of the law (a rotation outside the series of `quat_of` / `rotvec_of`, 2D
/// `angle_sin_versine`, opposite normals, a non-finite result) is evaluated again by the scalar call, whose status it returns.
/// Without lanes (`ROLLKIN_HAVE_LANES` 0: not GCC/Clang on x86-64) every contact is the scalar
/// call.

#include <array>
#include <cstddef>

#include "config.hpp"
#include "springs.hpp"
#include "detail/batch_simd.hpp"
#include "detail/lanes.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief One contact of a block for `spring_update_lanes`: the arguments of the scalar
/// `spring_update_unchecked` with the step rotations given, the contact as the arguments of
/// `SphereContact::unchecked` (computed in the lanes), the history and the response by pointer
/// (the law updates `*h` and writes `*out`). `Dim` 3 (spheres) or 2 (disks).
template <class Scalar, int Dim = 3>
struct SpringLaneContact {
  Vec<Scalar, Dim> x_p = Vec<Scalar, Dim>::Zero();  ///< centre of p at the end of the step
  Vec<Scalar, Dim> x_q = Vec<Scalar, Dim>::UnitX(); ///< centre of q at the end of the step
  Scalar rho_p = Scalar(0.5), rho_q = Scalar(0.5);  ///< radii
  /// `SphereContact<Scalar, Dim>::unchecked(x_p, x_q, rho_p, rho_q)`
  SphereContact<Scalar, Dim> contact() const { return SphereContact<Scalar, Dim>::unchecked(x_p, x_q, rho_p, rho_q); }
  PairMotion<Scalar, Dim> step;         ///< the step's motion
  /// 3D: `step_rotation(step.dth_p)`, `step_rotation(step.dth_q)`; 2D: unused (may be null: the
  /// 2D law takes none)
  const StepRotation<Scalar, Dim>* rot_p = nullptr;
  const StepRotation<Scalar, Dim>* rot_q = nullptr;
  Scalar m_eff = Scalar(1);           ///< m_p m_q / (m_p + m_q)
  SpringHistory<Scalar, Dim>* h = nullptr;   ///< the contact's springs, updated
  SpringResponse<Scalar, Dim>* out = nullptr;  ///< the response
  /// This contact's law (nullptr: the block's): its coefficients go to its lane. A law whose
  /// transport, rolling measure, twist arm, twist cap or modes on (kr > 0, ktw > 0) differ from
  /// the block law's is evaluated by the scalar call alone (the same results, more slowly).
  /// Contacts that point at one law object (e.g. a type pair's, where no coefficient depends on
  /// the contact) share it: broadcast to their lanes, not gathered; the block law itself (this
  /// pointer equal to `&law`, or null) is not tested for its kind. Laws that vary per contact
  /// (Hertz's kn, dampings per m_eff) each go to their own lane.
  const SpringLaw<Scalar>* law = nullptr;
};

namespace detail {

/// The scalar call on one contact of a block (with its own law, if it has one; 2D: with the
/// empty step rotations).
template <class Modes, int D>
ROLLKIN_INLINE Status spring_lane_scalar(Modes modes, const SpringLaw<double>& block_law,
                                         const SpringLaneContact<double, D>& k, double dt) {
  const SpringLaw<double>& law = k.law ? *k.law : block_law;
  if constexpr (D == 2) {
    const StepRotation<double, 2> none;
    return spring_update_unchecked<double, 2>(modes, law, k.contact(), k.step, none, none, dt, k.m_eff, *k.h, *k.out);
  } else {
    return spring_update_unchecked<double, 3>(modes, law, k.contact(), k.step, *k.rot_p, *k.rot_q, dt, k.m_eff,
                                              *k.h, *k.out);
  }
}

/// Whether a contact's law can share the block law's lanes: the same transport, rolling measure,
/// twist arm, twist cap and modes on.
template <class Modes>
ROLLKIN_INLINE bool spring_lane_kind(const SpringLaw<double>& a, const SpringLaw<double>& b) {
  return a.transport == b.transport && a.rolling == b.rolling && a.twist_arm == b.twist_arm &&
         a.twist_cap == b.twist_cap && Modes::rolling(a) == Modes::rolling(b) &&
         Modes::twisting(a) == Modes::twisting(b);
}

/// Whether the block entry, history, response and step rotation lay their doubles out as with
/// Eigen's default alignment, so that `spring_lanes` gathers and scatters them four at a time:
/// x_p, x_q, rho_p, rho_q and step (du_p, du_q, dth_p, dth_q) contiguous (2D 12 doubles, 3D 20);
/// the history's tangential, rolling, twist contiguous from 0, n after twist (2D at 48, after
/// the padding; 3D at 56); the response's force, torque_p, torque_q (3D, and fn) contiguous from 0.
template <int D>
constexpr bool lane_rows() {
  using K = SpringLaneContact<double, D>;
  using M = PairMotion<double, D>;
  using H = SpringHistory<double, D>;
  using R = SpringResponse<double, D>;
  constexpr std::size_t v = 8 * D, r = 8 * rot_dim(D);  // the bytes of a vector, of a rotation
  const bool common = offsetof(K, x_p) == 0 && offsetof(K, x_q) == v && offsetof(K, rho_p) == 2 * v &&
                      offsetof(K, rho_q) == 2 * v + 8 && offsetof(K, step) == 2 * v + 16 && offsetof(M, du_p) == 0 &&
                      offsetof(M, du_q) == v && offsetof(M, dth_p) == 2 * v && offsetof(M, dth_q) == 2 * v + r &&
                      sizeof(M) == 2 * v + 2 * r && offsetof(H, tangential) == 0 && offsetof(H, rolling) == v &&
                      offsetof(H, twist) == 2 * v && offsetof(R, force) == 0 && offsetof(R, torque_p) == v &&
                      offsetof(R, torque_q) == v + r;
  if constexpr (D == 2) {
    return common && offsetof(H, n) == 48 && sizeof(H) == 64;
  } else {
    using Q = StepRotation<double, 3>;
    return common && offsetof(H, n) == 56 && offsetof(R, fn) == 72 && offsetof(Q, q) == 0 && sizeof(Q) == 32;
  }
}
template <int D>
constexpr bool kLaneRows = lane_rows<D>();

#if ROLLKIN_HAVE_LANES
/// Contacts b[0 .. N) in N lanes: gathered, `sphere_spring_kernel` on the lanes, the
/// lanes whose result is finite scattered (bitwise the scalar call's), the others given to the
/// scalar call (their history still the stored one).
template <int N, int D, class Modes>
ROLLKIN_INLINE void spring_lanes(Modes, const SpringLaw<double>& law, const SpringLaneContact<double, D>* b,
                                 double dt, Status* status) {
  using L = DoubleLanes<N>;
  using K = SpringLaneContact<double, D>;
  using Law = SpringLaw<double>;
  const auto lanes = [&](auto get) { return gather_lanes<N>([&](int u) { return get(b[u]); }); };
  // each lane's coefficients: its contact's law, or the block's (none, or another kind: then the
  // scalar call below); broadcast when every lane has the same law, whose kind is not tested if
  // it is the block's (the same pointer)
  const Law* laws[std::size_t(N)];
  bool alone[std::size_t(N)], same = true;
  for (int u = 0; u < N; ++u) {
    laws[u] = b[u].law ? b[u].law : &law;
    same = same && laws[u] == laws[0];
  }
  const bool block = same && laws[0] == &law;
  for (int u = 0; u < N; ++u) {
    alone[u] = !block && !spring_lane_kind<Modes>(*laws[u], law);
    if (alone[u]) laws[u] = &law;
  }
  SpringLaw<L> lw;
  const auto coeff = [&](L& to, double Law::*c) {
    to = same ? L(laws[0]->*c) : gather_lanes<N>([&](int u) { return laws[u]->*c; });
  };
  coeff(lw.kn, &Law::kn), coeff(lw.gamma_n, &Law::gamma_n), coeff(lw.kt, &Law::kt), coeff(lw.gamma_t, &Law::gamma_t);
  coeff(lw.mu, &Law::mu), coeff(lw.kr, &Law::kr), coeff(lw.gamma_r, &Law::gamma_r), coeff(lw.mu_r, &Law::mu_r);
  coeff(lw.ktw, &Law::ktw), coeff(lw.gamma_tw, &Law::gamma_tw), coeff(lw.mu_tw, &Law::mu_tw);
  lw.transport = law.transport, lw.rolling = law.rolling, lw.twist_arm = law.twist_arm, lw.twist_cap = law.twist_cap;
  const auto lanes3 = [&](auto get) {  // a vector (or 2D rotation) of the contacts: its entries in lanes
    Eigen::Matrix<L, std::decay_t<decltype(get(b[0]))>::RowsAtCompileTime, 1> v;
    for (int d = 0; d < v.rows(); ++d) v(d) = lanes([&](const K& k) { return get(k)(d); });
    return v;
  };
  Arr<L, D> xp, xq;  // the geometry in the lanes: SphereContact::unchecked's arithmetic
  L rho_p, rho_q;
  PairMotion<L, D> m;
  SpringHistory<L, D> h;
  StepRotation<L, D> rp, rq;  // (2D: none)
  [[maybe_unused]] L pad;  // (2D rows: the history's padding after twist, stored back as read)
  const auto at = [](const auto* p, std::size_t offset) { return reinterpret_cast<const char*>(p) + offset; };
  [[maybe_unused]] L c[4];  // a row of four doubles of each contact, in lanes (lanes_of_rows)
  if constexpr (kLaneRows<D> && D == 2) {
    lanes_of_rows<N>([&](int u) { return at(b + u, 0); }, c);
    xp[0] = c[0], xp[1] = c[1], xq[0] = c[2], xq[1] = c[3];
    lanes_of_rows<N>([&](int u) { return at(b + u, 32); }, c);
    rho_p = c[0], rho_q = c[1], m.du_p(0) = c[2], m.du_p(1) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b + u, 64); }, c);
    m.du_q(0) = c[0], m.du_q(1) = c[1], m.dth_p(0) = c[2], m.dth_q(0) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b[u].h, 0); }, c);
    h.tangential(0) = c[0], h.tangential(1) = c[1], h.rolling(0) = c[2], h.rolling(1) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b[u].h, 32); }, c);
    h.twist = c[0], pad = c[1], h.n(0) = c[2], h.n(1) = c[3];
  } else if constexpr (kLaneRows<D>) {
    lanes_of_rows<N>([&](int u) { return at(b + u, 0); }, c);
    xp[0] = c[0], xp[1] = c[1], xp[2] = c[2], xq[0] = c[3];
    lanes_of_rows<N>([&](int u) { return at(b + u, 32); }, c);
    xq[1] = c[0], xq[2] = c[1], rho_p = c[2], rho_q = c[3];
    lanes_of_rows<N>([&](int u) { return at(b + u, 64); }, c);
    m.du_p(0) = c[0], m.du_p(1) = c[1], m.du_p(2) = c[2], m.du_q(0) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b + u, 96); }, c);
    m.du_q(1) = c[0], m.du_q(2) = c[1], m.dth_p(0) = c[2], m.dth_p(1) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b + u, 128); }, c);
    m.dth_p(2) = c[0], m.dth_q(0) = c[1], m.dth_q(1) = c[2], m.dth_q(2) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b[u].rot_p, 0); }, c);
    rp.q(0) = c[0], rp.q(1) = c[1], rp.q(2) = c[2], rp.q(3) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b[u].rot_q, 0); }, c);
    rq.q(0) = c[0], rq.q(1) = c[1], rq.q(2) = c[2], rq.q(3) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b[u].h, 0); }, c);
    h.tangential(0) = c[0], h.tangential(1) = c[1], h.tangential(2) = c[2], h.rolling(0) = c[3];
    lanes_of_rows<N>([&](int u) { return at(b[u].h, 32); }, c);
    h.rolling(1) = c[0], h.rolling(2) = c[1], h.twist = c[2], h.n(0) = c[3];
    h.n(1) = lanes([](const auto& k) { return k.h->n(1); });
    h.n(2) = lanes([](const auto& k) { return k.h->n(2); });
  } else {
    for (std::size_t d = 0; d < std::size_t(D); ++d) {
      xp[d] = lanes([&](const auto& k) { return k.x_p(Eigen::Index(d)); });
      xq[d] = lanes([&](const auto& k) { return k.x_q(Eigen::Index(d)); });
    }
    rho_p = lanes([](const auto& k) { return k.rho_p; });
    rho_q = lanes([](const auto& k) { return k.rho_q; });
    m.du_p = lanes3([](const auto& k) -> const auto& { return k.step.du_p; });
    m.du_q = lanes3([](const auto& k) -> const auto& { return k.step.du_q; });
    m.dth_p = lanes3([](const auto& k) -> const auto& { return k.step.dth_p; });
    m.dth_q = lanes3([](const auto& k) -> const auto& { return k.step.dth_q; });
    h.tangential = lanes3([](const auto& k) -> const auto& { return k.h->tangential; });
    h.rolling = lanes3([](const auto& k) -> const auto& { return k.h->rolling; });
    h.twist = lanes([](const auto& k) { return k.h->twist; });
    h.n = lanes3([](const auto& k) -> const auto& { return k.h->n; });
    if constexpr (D == 3) {
      for (int i = 0; i < 4; ++i) {
        rp.q(i) = lanes([&](const auto& k) { return k.rot_p->q(i); });
        rq.q(i) = lanes([&](const auto& k) { return k.rot_q->q(i); });
      }
    }
  }
  const SphereGeometry<L, D> g = sphere_geometry<L, D>(xp, xq, rho_p, rho_q);
  SpringResponse<L, D> o;
  sphere_spring_kernel<L, D, GivenRotations<L, D>, Modes>(lw, SphereContact<L, D>::from_geometry(g), m,
                                                           GivenRotations<L, D>{rp, rq}, L(dt),
                                                           lanes([](const auto& k) { return k.m_eff; }), h, o);
  const LaneMask<N> ok = spring_result_finite<L, D>(o.force, h.tangential, h.rolling, o.torque_p, o.torque_q, h.twist);
  // the results as rows of four doubles (LaneRows): 2D the response's force and torques, the
  // history's springs, its twist, padding and n; 3D the response's and the history's first eight
  [[maybe_unused]] const auto rows = [&] {
    if constexpr (kLaneRows<D> && D == 2) {
      return std::array<LaneRows<N>, 3>{LaneRows<N>(o.force(0), o.force(1), o.torque_p(0), o.torque_q(0)),
                                        LaneRows<N>(h.tangential(0), h.tangential(1), h.rolling(0), h.rolling(1)),
                                        LaneRows<N>(h.twist, pad, h.n(0), h.n(1))};
    } else if constexpr (kLaneRows<D>) {
      return std::array<LaneRows<N>, 4>{LaneRows<N>(o.force(0), o.force(1), o.force(2), o.torque_p(0)),
                                        LaneRows<N>(o.torque_p(1), o.torque_p(2), o.torque_q(0), o.torque_q(1)),
                                        LaneRows<N>(h.tangential(0), h.tangential(1), h.tangential(2), h.rolling(0)),
                                        LaneRows<N>(h.rolling(1), h.rolling(2), h.twist, h.n(0))};
    } else {
      return 0;
    }
  }();
  for (int u = 0; u < N; ++u) {
    const K& k = b[u];
    if (alone[u] || !ok.lane(u)) {
      status[u] = spring_lane_scalar(Modes{}, law, k, dt);
      continue;
    }
    const auto to = [](auto* p, std::size_t offset) { return reinterpret_cast<char*>(p) + offset; };
    if constexpr (kLaneRows<D> && D == 2) {
      rows[0].store(u, k.out);
      rows[1].store(u, k.h);
      rows[2].store(u, to(k.h, 32));
    } else if constexpr (kLaneRows<D>) {
      rows[0].store(u, k.out);
      rows[1].store(u, to(k.out, 32));
      k.out->torque_q(2) = o.torque_q(2).lane(u);
      rows[2].store(u, k.h);
      rows[3].store(u, to(k.h, 32));
      k.h->n(1) = h.n(1).lane(u);
      k.h->n(2) = h.n(2).lane(u);
    } else {
      for (int d = 0; d < D; ++d) {
        k.out->force(d) = o.force(d).lane(u);
        k.h->tangential(d) = h.tangential(d).lane(u);
        k.h->rolling(d) = h.rolling(d).lane(u);
        k.h->n(d) = h.n(d).lane(u);
      }
      for (int d = 0; d < rot_dim(D); ++d) {
        k.out->torque_p(d) = o.torque_p(d).lane(u);
        k.out->torque_q(d) = o.torque_q(d).lane(u);
      }
      k.h->twist = h.twist.lane(u);
    }
    k.out->fn = o.fn.lane(u);
    k.out->sliding = o.sliding.lane(u);
    k.out->rolling_limited = o.rolling_limited.lane(u);
    k.out->twisting_limited = o.twisting_limited.lane(u);
    status[u] = Status::ok;
  }
}

/// The block two contacts at a time (SSE2).
template <class Modes, int D>
ROLLKIN_INLINE void spring_block_sse2(Modes modes, const SpringLaw<double>& law, const SpringLaneContact<double, D>* b,
                                      std::size_t count, double dt, Status* status) {
  std::size_t i = 0;
  for (; i + 2 <= count; i += 2) spring_lanes<2>(modes, law, b + i, dt, status + i);
  for (; i < count; ++i) status[i] = spring_lane_scalar(modes, law, b[i], dt);
}

#if ROLLKIN_SIMD_DISPATCH
/// The block four contacts at a time, in one function compiled for AVX2 without FMA (nothing to
/// contract into: the lanes' bits stay the scalar call's); the rest two at a time and alone.
/// Not ROLLKIN_INLINE: Clang rejects an always-inline function with target features called from
/// one without them.
template <class Modes, int D>
__attribute__((target("avx2"), flatten)) inline void spring_block_avx2(Modes modes, const SpringLaw<double>& law,
                                                                const SpringLaneContact<double, D>* b,
                                                                std::size_t count, double dt, Status* status) {
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) spring_lanes<4>(modes, law, b + i, dt, status + i);
  for (; i + 2 <= count; i += 2) spring_lanes<2>(modes, law, b + i, dt, status + i);
  for (; i < count; ++i) status[i] = spring_lane_scalar(modes, law, b[i], dt);
}
#if defined(__GNUC__) && !defined(__clang__)
#define ROLLKIN_LANES_AVX512 1
/// The block eight contacts at a time (g++ only), compiled for AVX-512 with contraction off:
/// AVX-512F brings FMA, and g++ decides contraction per function after inlining (Clang
/// contracts in its front end); the rest four, two at a time and alone.
template <class Modes, int D>
__attribute__((target("avx512f,avx512vl,avx512dq,avx2"), flatten, optimize("fp-contract=off"))) inline void
spring_block_avx512(Modes modes, const SpringLaw<double>& law, const SpringLaneContact<double, D>* b, std::size_t count,
                    double dt, Status* status) {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) spring_lanes<8>(modes, law, b + i, dt, status + i);
  for (; i + 4 <= count; i += 4) spring_lanes<4>(modes, law, b + i, dt, status + i);
  for (; i + 2 <= count; i += 2) spring_lanes<2>(modes, law, b + i, dt, status + i);
  for (; i < count; ++i) status[i] = spring_lane_scalar(modes, law, b[i], dt);
}
#else
#define ROLLKIN_LANES_AVX512 0
#endif
#endif
#endif

}  // namespace detail

/// @brief `spring_update_unchecked(modes, b[i].law ? *b[i].law : law, b[i].contact(), b[i].step, *b[i].rot_p,
/// *b[i].rot_q, dt, b[i].m_eff, *b[i].h, *b[i].out)` for i < count, several contacts at a time in lanes (8 with
/// AVX-512 built by g++, 4 with AVX2, else 2 with SSE2; `path` or ROLLKIN_SIMD narrows it): every
/// output and history bitwise the scalar call's, `status[i]` its status (theory §13; the law's
/// equations as springs.hpp cites them). The contacts' histories must be distinct objects.
/// The preconditions of `spring_update_unchecked` (debug builds assert them per contact).
/// Spheres (`SpringLaneContact<double>`, 3D) or disks (`SpringLaneContact<double, 2>`, 2D).
template <class Modes, int D, std::enable_if_t<detail::is_spring_modes<Modes>, int> = 0>
ROLLKIN_INLINE void spring_update_lanes(Modes modes, const SpringLaw<double>& law, const SpringLaneContact<double, D>* b,
                                        std::size_t count, double dt, Status* status,
                                        SimdPath path = SimdPath::automatic) {
#if ROLLKIN_HAVE_LANES
  for (std::size_t i = 0; i < count; ++i) {
    [[maybe_unused]] const SpringLaw<double>& l = b[i].law ? *b[i].law : law;
    ROLLKIN_ASSERT((detail::spring_unchecked_precondition(l, dt, b[i].m_eff, *b[i].h)),
                   "rollkin::spring_update_lanes: invalid law, dt, m_eff or stored normal");
    ROLLKIN_ASSERT((std::is_same_v<Modes, ModesOfLaw> || (!(l.kr > 0) && !(l.ktw > 0))),
                   "rollkin::spring_update_lanes(sliding_only, ...): a law's rolling or twisting is on");
  }
#if ROLLKIN_SIMD_DISPATCH
  const SimdPath p = detail::resolve_simd_path(path);
#if ROLLKIN_LANES_AVX512
  if (p == SimdPath::avx512) {
    detail::spring_block_avx512(modes, law, b, count, dt, status);
    return;
  }
#endif
  if (p != SimdPath::generic) {
    detail::spring_block_avx2(modes, law, b, count, dt, status);
    return;
  }
#endif
  (void)path;
  detail::spring_block_sse2(modes, law, b, count, dt, status);
#else
  (void)path;
  for (std::size_t i = 0; i < count; ++i) status[i] = detail::spring_lane_scalar(modes, law, b[i], dt);
#endif
}

ROLLKIN_END_NAMESPACE

#pragma once
/// @file springs.hpp
/// @brief An objective contact law on rollkin's measures (theory §13): normal Hooke
/// spring-dashpot, and tangential, rolling and twisting spring-dashpots with Coulomb-type
/// limits, whose stored springs are carried from step to step by transport.hpp and incremented
/// by the objective increments of the step: sliding (eq. (1)), rolling (Type 3, eq. (11), or
/// `R_eff (dθ^rel × n)`, eqs. (2), (5)) and twist (eq. (6)).
///
/// With `HistoryTransport::exact` (the default) the law is exactly objective at any time step:
/// a superposed rigid motion of the pair, spin about n included, leaves its forces and torques
/// unchanged up to the rotation (tests/unit/test_trajectory_springs.cpp checks it with the trajectory
/// checker). `classical` is objective to second order in dt, `project` is LAMMPS `pair
/// granular`'s update (not objective under a spin about n; docs/objectivity-audit.md).
///
/// ```cpp
/// rollkin::SpringLaw<double> law{1e5, 200, 1e5, 100, 0.5};  // kn, γn, kt, γt, μ
/// law.kr = 2e4; law.mu_r = 0.1;                             // rolling resistance on
/// rollkin::SpringHistory<double, 3> h;                      // per contact; zero = new contact
/// const auto c = rollkin::SphereContact<double, 3>::unchecked(x_p, x_q, rho_p, rho_q);
/// const rollkin::PairMotion<double, 3> step{v_p * dt, v_q * dt, w_p * dt, w_q * dt};
/// const auto r = rollkin::spring_update(law, c, step, dt, m_eff, h);  // updates h
/// // r.value_or_fallback().force on q (−force on p), .torque_p, .torque_q
/// // or, in a hot loop with the law validated once, the same arithmetic without the input checks:
/// rollkin::SpringResponse<double, 3> out;
/// const rollkin::Status s = rollkin::spring_update_unchecked(law, c, step, dt, m_eff, h, out);
/// // and with each body's step rotation computed once per step for all of its contacts (the
/// // same results bitwise; theory §10): rot_p = rollkin::step_rotation(w_p * dt), rot_q likewise
/// rollkin::spring_update_unchecked(law, c, step, rot_p, rot_q, dt, m_eff, h, out);
/// ```

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "config.hpp"
#include "contact.hpp"
#include "motion.hpp"
#include "spheres.hpp"
#include "spring_law.hpp"
#include "detail/checks.hpp"
#include "detail/spring_kernels.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// The input check of `spring_update`: one quick test, the specific status only when it fails.
/// A stored normal must be zero (a new contact) or unit as `make_contact` wants it,
/// |‖n‖ − 1| ≤ Tolerance::unit(), here tested on ‖n‖² without the root.
template <class S, int D>
ROLLKIN_INLINE Status spring_input_status(const SpringLaw<S>& law, const PairMotion<S, D>& m, S dt, S m_eff,
                                          const SpringHistory<S, D>& h) {
  const S nn = h.n.squaredNorm();
  // x − x is 0 for finite x, NaN otherwise: summed as vectors first, one reduction per kind
  const S sum =
      ((m.du_p - m.du_p) + (m.du_q - m.du_q) + (h.tangential - h.tangential) + (h.rolling - h.rolling)).sum() +
      ((m.dth_p - m.dth_p) + (m.dth_q - m.dth_q)).sum() + (h.twist - h.twist) + (nn - nn) + (dt - dt) +
      (m_eff - m_eff);
  const S lo = S(1) - S(Tolerance<S>::unit()), hi = S(1) + S(Tolerance<S>::unit());
  const bool n_ok = nn == S(0) || (nn >= lo * lo && nn <= hi * hi);
  if (sum == S(0) && dt > S(0) && m_eff > S(0) && n_ok && law_ok(law)) return Status::ok;
  const bool hist_finite = all_finite(h.tangential) && all_finite(h.rolling) && is_finite(h.twist) && all_finite(h.n);
  if (!m.finite() || !hist_finite) return Status::non_finite_input;
  if (!(dt > S(0)) || !is_finite(dt)) return Status::invalid_time_step;
  if (!(m_eff > S(0)) || !is_finite(m_eff)) return Status::invalid_mass;
  if (!law_ok(law)) return Status::invalid_law_parameter;
  return unit_vector_status(h.n);  // zero_normal cannot occur (zero is a new contact)
}

/// What `spring_update_unchecked` requires of its caller (asserted in debug builds): a valid law,
/// positive finite dt and m_eff, and a stored normal that is unit or zero. A non-finite step or
/// history is not a precondition: it comes back as `non_finite_result`.
template <class S, int D>
bool spring_unchecked_precondition(const SpringLaw<S>& law, S dt, S m_eff, const SpringHistory<S, D>& h) {
  const S nn = h.n.squaredNorm();
  const S lo = S(1) - S(Tolerance<S>::unit()), hi = S(1) + S(Tolerance<S>::unit());
  const bool n_ok = !is_finite(nn) || nn == S(0) || (nn >= lo * lo && nn <= hi * hi);
  return law_ok(law) && dt > S(0) && is_finite(dt) && m_eff > S(0) && is_finite(m_eff) && n_ok;
}

/// Whether the law's results are finite: x − x is 0 for finite x, NaN otherwise (lanes: per lane).
template <class S, int D>
ROLLKIN_INLINE lane_mask_t<S> spring_result_finite(const Vec<S, D>& f, const Vec<S, D>& tangential,
                                                   const Vec<S, D>& rolling, const Rot<S, D>& t_p,
                                                   const Rot<S, D>& t_q, S twist) {
  return ((f - f) + (tangential - tangential) + (rolling - rolling)).sum() + ((t_p - t_p) + (t_q - t_q)).sum() +
             (twist - twist) ==
         S(0);
}

/// The law's arithmetic (theory §13) on the end-of-step geometry: normal n, lever arms r_p, r_q,
/// overlap δ, R_eff, and the rolling measure `roll` of the path. `a_p`, `a_q` are the arms of the
/// `project` transport's rates (the spheres path: the radii ρp n, −ρq n, as LAMMPS's `vtr`).
/// `rotations` gives the step quaternions (`spring_carry`), `Modes` the modes on (`ModesOfLaw`, or
/// `SlidingOnly` at compile time: the same expressions with their branches known). The law's
/// coefficients C are scalars, or lanes (each lane its contact's, springs_lanes.hpp; the modes on
/// the same in every lane). No input checks
/// (`spring_input_status`: the checked entries make them first). @return ok (`out` and `h`
/// updated), or `opposite_normals` / `non_finite_result` (`out` the zero response, `h` unchanged).
template <class S, int D, class Rolling, class Rotations, class Modes = ModesOfLaw, class C = lane_base_t<S>>
ROLLKIN_INLINE Status spring_kernel(const SpringLaw<C>& law, const Vec<S, D>& n, const Vec<S, D>& r_p,
                                    const Vec<S, D>& r_q, S delta, S r_eff, const Rolling& roll,
                                    const PairMotion<S, D>& m, const Rotations& rotations, S dt, S m_eff,
                                    SpringHistory<S, D>& h, const Vec<S, D>& a_p, const Vec<S, D>& a_q,
                                    SpringResponse<S, D>& out) {
  using V = Vec<S, D>;
  using std::abs;
  using std::max;
  using std::sqrt;
  const bool rolling_on = Modes::rolling(law), twisting_on = D == 3 && Modes::twisting(law);
  SpringFrame<S, D> fr;
  const bool project = law.transport == HistoryTransport::project;
  const Status s = spring_carry<S, D>(law.transport, n, project ? a_p : r_p, project ? a_q : r_q, m, rotations,
                                      h, rolling_on, rolling_on || twisting_on, fr);
  if (s != Status::ok) {
    out = SpringResponse<S, D>{};
    return s;
  }

  V tangential, rolling = V::Zero();
  S twist = S(0);
  const S rate = m_eff / dt;  // γ m_eff v = γ (m_eff / dt) × increment
  // normal: Hooke spring and dashpot on the normal increment, no cohesion
  const S dn = dot_of<S, D>(n, fr.d);
  const S fn = max(S(0), law.kn * delta - law.gamma_n * rate * dn);
  // 3D: every mode's spring and force first, then their caps. Whether a mode is at its limit is
  // known only at the end of the contact's arithmetic and changes unpredictably from contact to
  // contact, so no mode's arithmetic waits behind another's cap (3D on: 0.87 x the time; 2D, whose
  // modes are short, is faster with each cap after its mode; docs/performance-history.md, contact-law-speed.md before the law in lanes)
  constexpr bool caps_last = D == 3;
  // sliding: the tangential part of eq. (1), added to the carried spring
  const V slide = fr.d - dn * n;
  V ft, damp_t;
  tangent_spring<S, D>(n, fr.xi, slide, law.kt, law.gamma_t * rate, tangential, damp_t, ft);
  lane_mask_t<S> sliding = false, rolling_limited = false, twisting_limited = false;
  if constexpr (!caps_last) sliding = coulomb_cap(ft, tangential, law.kt, damp_t, law.mu * fn);
  V f_r = V::Zero(), damp_r = V::Zero();
  if (rolling_on) {
    tangent_spring<S, D>(n, fr.rho, roll.increment(n, fr.d, dn, fr.w), law.kr, law.gamma_r * rate, rolling,
                         damp_r, f_r);
    if constexpr (!caps_last) rolling_limited = coulomb_cap(f_r, rolling, law.kr, damp_r, law.mu_r * fn);
  }
  [[maybe_unused]] S dtw = S(0), tw = S(0), damp_w = S(0), mt = S(0);
  if constexpr (D == 3) {
    if (twisting_on) {
      dtw = dot_of<S, 3>(fr.w, n);  // eq. (6)
      tw = h.twist + dtw;
      damp_w = law.gamma_tw * rate * dtw;
      mt = -law.ktw * tw - damp_w;
    }
  }
  if constexpr (caps_last) sliding = coulomb_cap(ft, tangential, law.kt, damp_t, law.mu * fn);
  Rot<S, D> couple = Rot<S, D>::Zero();  // on q (−couple on p)
  if (rolling_on) {
    if constexpr (caps_last) rolling_limited = coulomb_cap(f_r, rolling, law.kr, damp_r, law.mu_r * fn);
    couple += vec_cross<S, D>(n, roll.arm(f_r));
  }
  if constexpr (D == 3) {
    if (twisting_on) {
      const S a = law.twist_arm == TwistArm::effective_radius ? r_eff : sqrt(max(S(0), r_eff * delta));
      const S mt_max = law.mu_tw * fn * a;
      if (law.twist_cap == TwistCap::rate_sign) {
        twisting_limited = abs(mt) > mt_max;
        if (any(twisting_limited)) {
          mt = select(twisting_limited, S(-mt_max * sign_of(dtw)), mt);
          S held;  // the spring that gives the capped moment (0 when ktw = 0)
          if constexpr (is_lanes<C>) held = select(law.ktw > C(0), S(-(mt + damp_w) / law.ktw), S(0));
          else held = law.ktw > C(0) ? S(-(mt + damp_w) / law.ktw) : S(0);
          tw = select(twisting_limited, held, tw);
        }
      } else {
        twisting_limited = coulomb_cap(mt, tw, law.ktw, damp_w, mt_max);
      }
      twist = tw;
      couple += mt * n;
    }
  }
  const V f = fn * n + ft;
  const Rot<S, D> t_q = vec_cross<S, D>(r_q, f) + couple;
  const Rot<S, D> t_p = vec_cross<S, D>(f, r_p) - couple;  // r_p × (−f)
  // (lanes: those that fail go to the scalar law, springs_lanes.hpp, which tests them likewise)
  if (rare_exit(!spring_result_finite<S, D>(f, tangential, rolling, t_p, t_q, twist))) {
    out = SpringResponse<S, D>{};
    return Status::non_finite_result;
  }
  out.force = f;
  out.torque_p = t_p;
  out.torque_q = t_q;
  out.fn = fn;
  out.sliding = sliding;
  out.rolling_limited = rolling_limited;
  out.twisting_limited = twisting_limited;
  h.tangential = tangential;
  h.rolling = rolling;
  h.twist = twist;
  h.n = n;
  return Status::ok;
}

/// The checked law: `spring_input_status`, then `spring_kernel`, the response written in place.
template <class S, int D, class Rolling>
ROLLKIN_INLINE Checked<SpringResponse<S, D>> spring_law(const SpringLaw<S>& law, const Vec<S, D>& n,
                                                        const Vec<S, D>& r_p, const Vec<S, D>& r_q, S delta,
                                                        S r_eff, const Rolling& roll,
                                                        const PairMotion<S, D>& m, S dt, S m_eff,
                                                        SpringHistory<S, D>& h, const Vec<S, D>& a_p,
                                                        const Vec<S, D>& a_q) {
  Checked<SpringResponse<S, D>> r = CheckedAccess::make<SpringResponse<S, D>>();
  Status s = spring_input_status(law, m, dt, m_eff, h);
  if (s == Status::ok)
    s = spring_kernel<S, D>(law, n, r_p, r_q, delta, r_eff, roll, m, RotationsOfMotion{}, dt, m_eff, h, a_p, a_q,
                            CheckedAccess::value(r));
  CheckedAccess::set_status(r, s);
  return r;
}

/// The spheres path of `spring_update_unchecked`, the step quaternions from `rotations`, the modes
/// from `Modes`, the coefficients C as `spring_kernel`'s.
template <class S, int D, class Rotations, class Modes = ModesOfLaw, class C = lane_base_t<S>>
ROLLKIN_INLINE Status sphere_spring_kernel(const SpringLaw<C>& law, const SphereContact<S, D>& c,
                                           const PairMotion<S, D>& step, const Rotations& rotations, S dt,
                                           S m_eff, SpringHistory<S, D>& h, SpringResponse<S, D>& out) {
  if constexpr (!is_lanes<S>) {  // (lanes: the block entry asserts it of each contact)
    ROLLKIN_ASSERT(spring_unchecked_precondition(law, dt, m_eff, h),
                   "rollkin::spring_update_unchecked: invalid law, dt, m_eff or stored normal");
    ROLLKIN_ASSERT((std::is_same_v<Modes, ModesOfLaw> || (!(law.kr > S(0)) && !(law.ktw > S(0)))),
                   "rollkin::spring_update_unchecked(sliding_only, ...): the law's rolling or twisting is on");
  }
  const SphereRolling<S, D> roll{c.effective_radius(), c.sliding_coupling(), law.rolling};
  const Vec<S, D> n = c.n();
  return spring_kernel<S, D, SphereRolling<S, D>, Rotations, Modes, C>(
      law, n, c.r_p(), c.r_q(), c.overlap(), c.effective_radius(), roll, step, rotations, dt, m_eff, h,
      Vec<S, D>(c.rho_p() * n), Vec<S, D>(-c.rho_q() * n), out);
}

/// The checked spheres path: `spring_input_status`, then `sphere_spring_kernel`.
template <class S, int D, class Rotations>
ROLLKIN_INLINE Checked<SpringResponse<S, D>> sphere_spring_law(const SpringLaw<S>& law, const SphereContact<S, D>& c,
                                                               const PairMotion<S, D>& step,
                                                               const Rotations& rotations, S dt, S m_eff,
                                                               SpringHistory<S, D>& h) {
  Checked<SpringResponse<S, D>> r = CheckedAccess::make<SpringResponse<S, D>>();
  Status s = spring_input_status(law, step, dt, m_eff, h);
  if (s == Status::ok) s = sphere_spring_kernel<S, D>(law, c, step, rotations, dt, m_eff, h, CheckedAccess::value(r));
  CheckedAccess::set_status(r, s);
  return r;
}

/// Whether rot_p, rot_q are the step rotations of the step's dθ^p, dθ^q to a few ulps, or unused
/// (project, 2D): the debug assertion of the overloads that take them (another TU may have
/// computed them with other contractions; a non-finite one is not tested).
template <class S, int D>
bool given_rotations_match(const SpringLaw<S>& law, const PairMotion<S, D>& step, const StepRotation<S, D>& rot_p,
                           const StepRotation<S, D>& rot_q) {
  if constexpr (D == 2) {
    (void)law, (void)step, (void)rot_p, (void)rot_q;
    return true;
  } else {
    const S tol = S(64) * std::numeric_limits<S>::epsilon() * std::numeric_limits<S>::epsilon();
    const auto near = [&](const StepRotation<S, 3>& r, const Vec<S, 3>& dth) {
      return !(norm2<S, 4>(Eigen::Matrix<S, 4, 1>(r.q - quat_of<S>(dth))) > tol);  // NaN: not tested
    };
    return law.transport == HistoryTransport::project || (near(rot_p, step.dth_p) && near(rot_q, step.dth_q));
  }
}

}  // namespace detail

/// @brief `spring_update` (below) for hot loops: the same arithmetic without the input checks, the
/// response written to `out` (no `Checked`). For a law checked once by `validate`, a positive
/// `dt` and `m_eff`, and a history this law wrote (or a zero one); debug builds assert them
/// (`detail::spring_unchecked_precondition`). A non-finite step or history comes back as
/// `non_finite_result`. `modes`: `modes_of_law` (the call without it), or `sliding_only` for a
/// law with rolling and twisting off (`law.kr = 0`, `law.ktw = 0`; debug builds assert it), their
/// arithmetic compiled out with the same results bitwise; `SpringModes<Off>{}` picks either.
/// @return ok; or `opposite_normals` / `non_finite_result` with `out` zero and `h` unchanged.
template <class S, int D, class Modes, std::enable_if_t<detail::is_spring_modes<Modes>, int> = 0>
ROLLKIN_INLINE Status spring_update_unchecked(Modes, const SpringLaw<S>& law, const SphereContact<S, D>& c,
                                              const PairMotion<S, D>& step, S dt, S m_eff,
                                              SpringHistory<S, D>& h, SpringResponse<S, D>& out) {
  return detail::sphere_spring_kernel<S, D, detail::RotationsOfMotion, Modes>(
      law, c, step, detail::RotationsOfMotion{}, dt, m_eff, h, out);
}

/// @brief The same with the two bodies' step rotations given: `rot_p = step_rotation(step.dth_p)`,
/// `rot_q = step_rotation(step.dth_q)`, computed once per body and step for all of its contacts
/// (the exact and classical transports turn by them, theory §10; `project` and 2D do not use
/// them). The results are bitwise those of the call without them when they were computed with
/// the same floating-point contractions (debug builds assert that they match dθ to a few ulps).
template <class S, int D, class Modes, std::enable_if_t<detail::is_spring_modes<Modes>, int> = 0>
ROLLKIN_INLINE Status spring_update_unchecked(Modes, const SpringLaw<S>& law, const SphereContact<S, D>& c,
                                              const PairMotion<S, D>& step, const StepRotation<S, D>& rot_p,
                                              const StepRotation<S, D>& rot_q, S dt, S m_eff,
                                              SpringHistory<S, D>& h, SpringResponse<S, D>& out) {
  ROLLKIN_ASSERT((detail::given_rotations_match<S, D>(law, step, rot_p, rot_q)),
                 "rollkin::spring_update_unchecked: rot_p, rot_q are not the step rotations of step.dth_p, dth_q");
  return detail::sphere_spring_kernel<S, D, detail::GivenRotations<S, D>, Modes>(
      law, c, step, detail::GivenRotations<S, D>{rot_p, rot_q}, dt, m_eff, h, out);
}

/// @brief The call without a tag: `spring_update_unchecked(modes_of_law, ...)`.
template <class S, int D>
ROLLKIN_INLINE Status spring_update_unchecked(const SpringLaw<S>& law, const SphereContact<S, D>& c,
                                              const PairMotion<S, D>& step, S dt, S m_eff,
                                              SpringHistory<S, D>& h, SpringResponse<S, D>& out) {
  return spring_update_unchecked<S, D>(modes_of_law, law, c, step, dt, m_eff, h, out);
}

/// @brief The call without a tag, the step rotations given: `spring_update_unchecked(modes_of_law, ...)`.
template <class S, int D>
ROLLKIN_INLINE Status spring_update_unchecked(const SpringLaw<S>& law, const SphereContact<S, D>& c,
                                              const PairMotion<S, D>& step, const StepRotation<S, D>& rot_p,
                                              const StepRotation<S, D>& rot_q, S dt, S m_eff,
                                              SpringHistory<S, D>& h, SpringResponse<S, D>& out) {
  return spring_update_unchecked<S, D>(modes_of_law, law, c, step, rot_p, rot_q, dt, m_eff, h, out);
}

/// @brief One step of the law for two spheres (3D) or disks (2D) (theory §13).
///
/// `c` is the contact at the **end** of the step; `step` the step's motion: translations
/// `x_{k+1} − x_k` of the centres (including any cell or image velocity) and rotation increments
/// (ω dt, or the log maps of the orientation increments); `dt > 0`; `m_eff = m_p m_q/(m_p + m_q)`.
/// The stored springs of `h` are carried from `h.n` to `c.n()` by `law.transport`, incremented by
/// the step's sliding, rolling and twist, capped (μ F_n, μ_r F_n, μ_tw F_n a, with LAMMPS's
/// rescale of the spring), and `h` is updated in place. The forces act at the contact point:
/// the torques use the lever arms x^c − x (not the radii) and add the rolling couple
/// `R* n × f_r` and the twisting couple `M_tw n` on q (their negatives on p).
/// @return the response and `ok`; or a zero response with `h` unchanged and
/// `non_finite_input` (motion or history), `invalid_time_step`, `invalid_mass`,
/// `invalid_law_parameter`, `non_unit_normal` (a stored `h.n` that is neither unit nor zero),
/// `opposite_normals` (h.n ≈ −c.n()), or `non_finite_result` (overflow).
template <class S, int D>
ROLLKIN_INLINE Checked<SpringResponse<S, D>> spring_update(const SpringLaw<S>& law, const SphereContact<S, D>& c,
                                                           const PairMotion<S, D>& step, S dt, S m_eff,
                                                           SpringHistory<S, D>& h) {
  return detail::sphere_spring_law<S, D>(law, c, step, detail::RotationsOfMotion{}, dt, m_eff, h);
}

/// @brief `spring_update` with the two bodies' step rotations given (`step_rotation`, once per
/// body and step; as `spring_update_unchecked` with them): the same checks, statuses and
/// results.
template <class S, int D>
ROLLKIN_INLINE Checked<SpringResponse<S, D>> spring_update(const SpringLaw<S>& law, const SphereContact<S, D>& c,
                                                           const PairMotion<S, D>& step,
                                                           const StepRotation<S, D>& rot_p,
                                                           const StepRotation<S, D>& rot_q, S dt, S m_eff,
                                                           SpringHistory<S, D>& h) {
  ROLLKIN_ASSERT((detail::given_rotations_match<S, D>(law, step, rot_p, rot_q)),
                 "rollkin::spring_update: rot_p, rot_q are not the step rotations of step.dth_p, dth_q");
  return detail::sphere_spring_law<S, D>(law, c, step, detail::GivenRotations<S, D>{rot_p, rot_q}, dt, m_eff, h);
}

/// @brief One step of the law for any curved bodies (theory §13): as the spheres overload, with
/// the overlap δ and the effective radius R_eff given (the spheres' R* = ρpρq/(ρp+ρq); a sphere
/// on a plane: ρ). Type 3 rolling uses the curvatures of `c` (eq. (11)) and its couple is
/// `n × (A f_r)`, `A = −(K^p + K^q)⁺`; Type 1 uses R_eff.
/// @return as the spheres overload, and `invalid_size` for R_eff ≤ 0 or a non-finite overlap,
/// `singular_curvature_sum` / `non_finite_result` when rolling is on with Type 3 and
/// `c.type3_status()` is not ok (use Type 1 there); `h` is then unchanged.
template <class S, int D>
ROLLKIN_INLINE Checked<SpringResponse<S, D>> spring_update(const SpringLaw<S>& law, const Contact<S, D>& c,
                                                           S overlap, S r_eff, const PairMotion<S, D>& step,
                                                           S dt, S m_eff, SpringHistory<S, D>& h) {
  using R = SpringResponse<S, D>;
  if (!(r_eff > S(0)) || !detail::is_finite(r_eff + overlap)) return {R{}, Status::invalid_size};
  if (law.kr > S(0) && law.rolling == RollingSpringMeasure::type3 && c.type3_status() != Status::ok)
    return {R{}, c.type3_status()};
  const detail::ContactRolling<S, D> roll{c, r_eff, law.rolling};
  return detail::spring_law<S, D>(law, c.n(), c.r_p(), c.r_q(), overlap, r_eff, roll, step, dt, m_eff, h,
                                  c.r_p(), c.r_q());
}

ROLLKIN_END_NAMESPACE

#pragma once
/// @file spring_law.hpp
/// @brief The parameters of springs.hpp's contact law (`SpringLaw`, `validate`), what it returns
/// for a contact (`SpringResponse`), and the tags of its entry point's modes (`sliding_only` for
/// laws with rolling and twisting off, `modes_of_law`; theory §13). Include springs.hpp for the law itself.

#include <algorithm>
#include <type_traits>

#include "config.hpp"
#include "status.hpp"
#include "types.hpp"
#include "detail/spring_kernels.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief The sign of a twisting moment at its limit μ_tw F_n a.
enum class TwistCap {
  moment,     ///< the sign of the spring-dashpot moment (the cap of the other modes; default)
  rate_sign,  ///< `−sign(twist rate)`, as LAMMPS `pair granular` (Marshall's eq. 34; the compatible mode)
};

/// @brief The law's parameters. Forces are `F = −(k x + γ m_eff v)` per mode (damping as LAMMPS:
/// γ in 1/time); the twisting spring and dashpot give moments (ktw per radian; γ_tw m_eff θ̇ a
/// moment, so γ_tw in length²/time). A mode is off when its stiffness is 0 (rolling: kr,
/// twisting: ktw; twisting exists in 3D only). Every coefficient must be finite and ≥ 0
/// (`validate`).
template <class Scalar>
struct SpringLaw {
  Scalar kn = 0, gamma_n = 0;              ///< normal spring and dashpot (no cohesion: F_n ≥ 0)
  Scalar kt = 0, gamma_t = 0, mu = 0;      ///< tangential spring, dashpot, Coulomb limit μ F_n
  Scalar kr = 0, gamma_r = 0, mu_r = 0;    ///< rolling spring, dashpot, limit μ_r F_n R_eff
  Scalar ktw = 0, gamma_tw = 0, mu_tw = 0; ///< twisting spring, dashpot, limit μ_tw F_n a
  HistoryTransport transport = HistoryTransport::exact;
  RollingSpringMeasure rolling = RollingSpringMeasure::type3;
  TwistArm twist_arm = TwistArm::contact_radius;
  TwistCap twist_cap = TwistCap::moment;
};

namespace detail {
/// Every coefficient ≥ 0 and finite: the smallest is ≥ 0 and the sum is finite (one test each).
template <class S>
ROLLKIN_INLINE bool law_ok(const SpringLaw<S>& l) {
  using std::min;
  const S lo = min(min(min(min(l.kn, l.gamma_n), min(l.kt, l.gamma_t)), min(min(l.mu, l.kr), min(l.gamma_r, l.mu_r))),
                   min(min(l.ktw, l.gamma_tw), l.mu_tw));
  const S sum = l.kn + l.gamma_n + l.kt + l.gamma_t + l.mu + l.kr + l.gamma_r + l.mu_r + l.ktw + l.gamma_tw + l.mu_tw;
  return lo >= S(0) && (sum - sum) == S(0);
}
}  // namespace detail

/// @brief `invalid_law_parameter` when a coefficient is negative or not finite, else `ok`.
template <class Scalar>
Status validate(const SpringLaw<Scalar>& law) {
  return detail::law_ok(law) ? Status::ok : Status::invalid_law_parameter;
}

/// @brief What `spring_update` returns for one contact and step.
template <class Scalar, int Dim>
struct SpringResponse {
  Vec<Scalar, Dim> force = Vec<Scalar, Dim>::Zero();     ///< on q from p (p gets −force)
  Rot<Scalar, Dim> torque_p = Rot<Scalar, Dim>::Zero();  ///< on p, about its reference point
  Rot<Scalar, Dim> torque_q = Rot<Scalar, Dim>::Zero();  ///< on q, about its reference point
  Scalar fn = Scalar(0);                                 ///< normal force magnitude
  // (bool for a scalar; the lanes' mask inside the block entry, springs_lanes.hpp)
  detail::lane_mask_t<Scalar> sliding = false;           ///< the tangential force is at μ F_n
  detail::lane_mask_t<Scalar> rolling_limited = false;   ///< the rolling force is at μ_r F_n
  detail::lane_mask_t<Scalar> twisting_limited = false;  ///< the twisting moment is at μ_tw F_n a
};

/// @brief `spring_update_unchecked`'s tag for a law with rolling and twisting off (`kr = 0`,
/// `ktw = 0`; debug builds assert it): the law's rolling and twisting arithmetic compiled out, the
/// same results bitwise as the call without the tag. A DEM loop tests the law once and runs a loop
/// of its own with the tag (docs/api.md).
struct SlidingOnly {
  template <class S>
  static constexpr bool rolling(const SpringLaw<S>&) { return false; }
  template <class S>
  static constexpr bool twisting(const SpringLaw<S>&) { return false; }
};
inline constexpr SlidingOnly sliding_only{};

/// @brief `spring_update_unchecked`'s tag for the law's modes as its stiffnesses set them at run
/// time (rolling: kr > 0, twisting: ktw > 0): the call without a tag. (A law of lanes,
/// springs_lanes.hpp: on in any lane; the block entry gives every lane the same modes.)
struct ModesOfLaw {
  template <class S>
  static ROLLKIN_INLINE bool rolling(const SpringLaw<S>& l) {
    using detail::any;
    return any(l.kr > S(0));
  }
  template <class S>
  static ROLLKIN_INLINE bool twisting(const SpringLaw<S>& l) {
    using detail::any;
    return any(l.ktw > S(0));
  }
};
inline constexpr ModesOfLaw modes_of_law{};

/// @brief The tag of a loop compiled for either case: `SlidingOnly` when `Sliding`, else
/// `ModesOfLaw` (`spring_update_unchecked(SpringModes<Off>{}, law, ...)`).
template <bool Sliding>
using SpringModes = std::conditional_t<Sliding, SlidingOnly, ModesOfLaw>;

namespace detail {
template <class M>
inline constexpr bool is_spring_modes = std::is_same_v<M, SlidingOnly> || std::is_same_v<M, ModesOfLaw>;
}  // namespace detail

ROLLKIN_END_NAMESPACE

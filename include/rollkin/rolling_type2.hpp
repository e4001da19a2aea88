#pragma once
/// @file rolling_type2.hpp
/// @brief Type 2 rolling of Bagi & Kuhn (eqs. 8–10, theory §3.7) along a direction and as a
/// tangent-plane vector in the geometric basis.
///
/// Type 2 is objective and invariant under p ↔ q, but — unlike Types 1 and 3 — depends on the
/// choice of reference points. For disks/spheres with the centres as reference points it equals
/// minus Type 3 for every motion (theory §4).

#include "detail/checks.hpp"
#include "contact.hpp"
#include "deformation.hpp"
#include "motion.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {
template <class S, int D>
ROLLKIN_INLINE Checked<S> type2_from_core(const Contact<S, D>& c, const ObjectiveCore<S, D>& core,
                           const Vec<S, D>& t) {
  using std::sqrt;
  const Vec<S, D> l = c.l();
  const Vec<S, D> l_perp = l - l.dot(t) * t;  // eq. (10)
  const S ell_perp2 = l_perp.squaredNorm();
  const S tol = S(Tolerance<S>::parallel());
  if (ell_perp2 <= tol * tol * l.squaredNorm()) return {S(0), Status::direction_parallel_to_branch};
  const S ell_perp = sqrt(ell_perp2);
  const Vec<S, D> lambda = l_perp / ell_perp;                   // eq. (9)
  const Rot<S, D> z = vec_cross<S, D>(lambda, t);               // eq. (9)
  const S a = c.r_p().dot(lambda), b = c.r_q().dot(lambda);     // a − b = ℓ^{⊥t}
  S value = a * b / ell_perp * core.dth_rel.dot(z) - (a + b) / (S(2) * ell_perp) * core.du_def.dot(t);
  if constexpr (D == 3) {
    const S h = c.r_p().dot(z);  // = r^q·z
    value -= (a + b) * h / (S(2) * ell_perp) * core.dth_rel.dot(lambda);
  }
  if (!is_finite(value)) return {S(0), Status::non_finite_result};
  return {value, Status::ok};
}
}  // namespace detail

/// @brief Type 2 rolling along a unit direction t (eq. 8 with the seed's typo `r^q·dλ^t`
/// corrected to `r^q·λ^t`), evaluated in its objective reduced form (theory §3.7):
/// `(ab/ℓ⊥)(dθ^rel·z) − (a+b)/(2ℓ⊥)(du^def·t) − (a+b)h/(2ℓ⊥)(dθ^rel·λ)`,
/// `a = r^p·λ`, `b = r^q·λ`, `h = r^p·z`, `λ = unit(l − (l·t)t)`, `z = λ × t`.
/// Odd in t. Length units. t may be any unit vector (tangent, or n — see
/// `rolling_type2_normal`).
/// @return `ok`; `non_finite_input`, `zero_normal`, `non_unit_normal` (bad t or motion,
/// value 0); `direction_parallel_to_branch` when `ℓ^{⊥t} ≤ Tolerance::parallel()·ℓ`
/// (value 0); or `non_finite_result` when finite inputs overflow (value 0).
template <class S, int D, class Derived>
Checked<S> rolling_type2(const Contact<S, D>& c, const PairMotion<S, D>& m,
                         const Eigen::MatrixBase<Derived>& t) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, D);
  const Vec<S, D> tv = t;
  const Status s = detail::unit_vector_status(tv);
  if (s != Status::ok) return {S(0), s};
  if (!m.finite()) return {S(0), Status::non_finite_input};
  return detail::type2_from_core(c, objective_core(c, m), tv);
}

/// @brief The Type 2 rolling vector `Σ T2(t_i) t_i` over the geometric tangent basis
/// (`geometric_tangent_basis`: t1 = unit(P l), t2 = n × t1; 2D t1 = perp(n)), which makes it
/// frame-indifferent (theory §3.7). For spheres with centre reference points it is basis
/// independent and equals −Type 3; for other shapes T2 is not linear in t and the vector
/// depends on the basis (theory §3.7).
/// @return status and fallback as `rolling_type2`: the first failing direction's status, and
/// its term is 0; `non_finite_result` (finite inputs overflowed) takes precedence, and if the
/// sum itself overflows the value is 0.
template <class S, int D>
Checked<Vec<S, D>> rolling_type2_vector(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  // The motion is checked only when a direction failed or the sum is not finite: a non-finite
  // motion makes every direction that uses it non-finite (detail::non_finite_status)
  const ObjectiveCore<S, D> core = detail::objective_core_of(c, m);
  const TangentBasis<S, D> basis = geometric_tangent_basis(c);
  Vec<S, D> v = Vec<S, D>::Zero();
  Status status = Status::ok;
  for (int i = 0; i < D - 1; ++i) {
    const Vec<S, D> t = basis.matrix.col(i);
    const Checked<S> ti = detail::type2_from_core(c, core, t);
    if (!ti.ok() && (status == Status::ok || ti.status() == Status::non_finite_result))
      status = ti.status();
    v += ti.value_or_fallback() * t;  // a failed direction's term is 0
  }
  if (status != Status::ok || !detail::all_finite(v)) {
    if (!m.finite()) return {Vec<S, D>::Zero(), Status::non_finite_input};
    if (!detail::all_finite(v)) return {Vec<S, D>::Zero(), Status::non_finite_result};
  }
  return {v, status};
}

/// @brief The "similar measure associated with the normal" of the seed: Type 2 along t = n.
/// Undefined for spheres with centre reference points (l ∥ n: `direction_parallel_to_branch`)
/// and ill-conditioned near sphericity (theory §3.7): report it, never use it as a coordinate.
template <class S, int D>
Checked<S> rolling_type2_normal(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  return rolling_type2(c, m, c.n());
}

ROLLKIN_END_NAMESPACE

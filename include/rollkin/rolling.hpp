#pragma once
/// @file rolling.hpp
/// @brief Type 1 rolling and twist (eqs. 3–6, theory §3.3), Type 3 rolling (eq. 11) and the
/// travel of the contact point over each surface (theory §3.6), also for overlapping bodies
/// (theory §3.6.1).

#include "contact.hpp"
#include "deformation.hpp"
#include "motion.hpp"
#include "tangent_basis.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief Type 1 rolling `dθ^roll,1 = P dθ^rel` (eq. 3), in rotation units. 2D: the scalar
/// dθ^rel (every planar rotation is a rolling rotation). Changes sign under p ↔ q.
template <class S, int D>
Rot<S, D> rolling_type1(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  if constexpr (D == 2) {
    return relative_rotation(c, m);
  } else {
    return c.projector() * relative_rotation(c, m);
  }
}

/// @brief Order-free Type 1 rolling `dθ^rel × n` (eq. 5), a tangent vector (rotation units);
/// unchanged under p ↔ q. 2D: `dθ^rel perp(n)`.
template <class S, int D>
Vec<S, D> rolling_type1_cross_n(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  return detail::rot_cross<S, D>(relative_rotation(c, m), c.n());
}

/// @brief Order-free twist `dθ^rel · n` (eq. 6); unchanged under p ↔ q. 3D only: there is no
/// twist in 2D (a compile-time error).
template <class S, int D>
S twist(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  static_assert(D == 3, "rollkin::twist: there is no twist mode in 2D");
  return relative_rotation(c, m).dot(c.n());
}

/// @brief Twist vector `(dθ^rel · n) n` (eq. 4); changes sign under p ↔ q. 3D only.
template <class S, int D>
Vec<S, D> twist_vector(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  static_assert(D == 3, "rollkin::twist_vector: there is no twist mode in 2D");
  return twist(c, m) * c.n();
}

namespace detail {
/// Type 3 rolling (eq. 11) from the objective core with the 3×3 (2×2) formulas: the contacts
/// whose normal is unit only to Tolerance::unit() (see `Contact`); unchecked.
template <class S, int D>
Vec<S, D> type3_general(const Contact<S, D>& c, const ObjectiveCore<S, D>& core) {
  const Mat<S, D> Ai = detail::curvature_sum_inverse(c.n(), c.K_p(), c.K_q()).first;
  const Vec<S, D> wxn = rot_cross<S, D>(core.dth_rel, c.n());
  const Vec<S, D> slide = c.projector() * core.du_def;
  return -Ai * (wxn + (c.K_p() - c.K_q()) * slide / S(2));
}

/// The rotation part of Type 3 on the contact's basis T for a unit n: Tᵀ(dθ × n) = J Tᵀdθ in
/// 3D, J(a, b) = (b, −a) (t_i·(dθ × n) = dθ·(n × t_i), n × t1 = t2, n × t2 = −t1), with J held
/// in `Contact`'s R_w, so this returns Tᵀdθ; 2D: Tᵀ(dθ × n) = dθ (t1 = perp(n)).
template <class S, int D>
ROLLKIN_INLINE Eigen::Matrix<S, D - 1, 1> tangent_rotation(const Contact<S, D>& c,
                                                           const Rot<S, D>& dth) {
  if constexpr (D == 2) {
    (void)c;
    return dth;
  } else {
    return ContactAccess::basis_transpose(c) * dth;
  }
}

/// Type 3 rolling on the contact's own basis T = tangent_basis(n), `Tᵀ du^roll,3`, given
/// `y_t = Tᵀ du^def` (theory §3.6; `Contact`'s tangent blocks); unchecked.
template <class S, int D>
ROLLKIN_INLINE Eigen::Matrix<S, D - 1, 1> type3_tangent(const Contact<S, D>& c,
                                                        const ObjectiveCore<S, D>& core,
                                                        const Eigen::Matrix<S, D - 1, 1>& y_t) {
  using A = ContactAccess;
  if (A::tangent_form(c))
    return A::R_w(c) * tangent_rotation(c, core.dth_rel) + A::R_u(c) * y_t;
  return A::basis_transpose(c) * type3_general(c, core);
}

/// Type 3 rolling (eq. 11) from the objective core; unchecked.
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> type3_from_core(const Contact<S, D>& c, const ObjectiveCore<S, D>& core) {
  using A = ContactAccess;
  if (A::tangent_form(c)) {
    const auto& Tt = A::basis_transpose(c);
    const Eigen::Matrix<S, D - 1, 1> y_t = Tt * core.du_def;
    return Tt.transpose() *
           Eigen::Matrix<S, D - 1, 1>(A::R_w(c) * tangent_rotation(c, core.dth_rel) + A::R_u(c) * y_t);
  }
  return type3_general(c, core);
}

}  // namespace detail

/// @brief Type 3 rolling (eq. 11): the mean travel of the contact point over the two surfaces,
/// `du^roll,3 = −(K^p+K^q)⁺ [dθ^rel × n + ½(K^p − K^q) dū^def]`, a tangent vector in length
/// units; objective, independent of the reference points, unchanged under p ↔ q (theory §3.6).
///
/// Spheres: `R*(dθ^rel × n) + ½(ρp−ρq)/(ρp+ρq) dū^def`. Uses the curvature sign convention of
/// theory §1 (negative for convex).
/// @return `ok`; `non_finite_input` (value 0); `singular_curvature_sum` (flat on flat,
/// parallel cylinders, conforming surfaces) with the pseudo-inverse value as fallback — the
/// minimum-norm solution, zero along the null direction of K^p + K^q (theory §9); or
/// `non_finite_result` (value 0) when finite inputs overflow, or when the contact's
/// `type3_status()` is `non_finite_result`.
template <class S, int D>
Checked<Vec<S, D>> rolling_type3(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  const Vec<S, D> u = detail::type3_from_core(c, detail::objective_core_of(c, m));
  if (!detail::all_finite(u)) return {Vec<S, D>::Zero(), detail::non_finite_status(m)};
  return {u, c.type3_status()};
}

/// @brief Movement of the contact point relative to the material of each body (theory §3.6),
/// expressed in current spatial axes: `dx^c = dv^p + dr_p = dv^q + dr_q`.
template <class Scalar, int Dim>
struct ContactTravel {
  Vec<Scalar, Dim> dr_p;  ///< over p: Type 3 + ½ du^def (tangential part Type 3 + ½ dū^def)
  Vec<Scalar, Dim> dr_q;  ///< over q: Type 3 − ½ du^def
};

/// @brief Contact-point travel over each surface (theory §3.6): tangential parts
/// `δr^p_t = du^roll,3 + ½ dū^def`, `δr^q_t = du^roll,3 − ½ dū^def`; normal parts
/// `±½ (n·du^def) n` (the contact point stays mid-way in the overlap). The status and
/// fallback are those of `rolling_type3` (both travels 0 for `non_finite_input` and
/// `non_finite_result`).
template <class S, int D>
Checked<ContactTravel<S, D>> contact_travel(const Contact<S, D>& c, const PairMotion<S, D>& m) {
  const ContactTravel<S, D> zero{Vec<S, D>::Zero(), Vec<S, D>::Zero()};
  const ObjectiveCore<S, D> core = detail::objective_core_of(c, m);
  const Vec<S, D> u = detail::type3_from_core(c, core);
  const Vec<S, D> half = core.du_def / S(2);
  const ContactTravel<S, D> travel{u + half, u - half};
  if (!detail::all_finite(travel.dr_p) || !detail::all_finite(travel.dr_q))
    return {zero, detail::non_finite_status(m)};
  return {travel, c.type3_status()};
}

namespace detail {
/// `(I + ½δk)⁻¹` of a symmetric tangent block k (1×1 or 2×2), and whether `I + ½δk` is positive
/// definite (false when the offset ½δ reaches a centre of curvature: theory §3.6.1).
template <class S, int N>
std::pair<Eigen::Matrix<S, N, N>, bool> offset_inverse(const Eigen::Matrix<S, N, N>& k, S delta) {
  using B = Eigen::Matrix<S, N, N>;
  const B a = B::Identity() + (delta / S(2)) * k;
  if constexpr (N == 1) {
    if (!(a(0, 0) > S(0))) return {B::Zero(), false};
    return {B::Constant(S(1) / a(0, 0)), true};
  } else {
    const S det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    if (!(a(0, 0) > S(0) && det > S(0))) return {B::Zero(), false};
    B inv;
    inv << a(1, 1), -a(0, 1), -a(1, 0), a(0, 0);
    return {inv / det, true};
  }
}
}  // namespace detail

/// @brief Travel of the two surface points of bodies that overlap by `overlap` = δ along n
/// (theory §3.6.1): the points `x^p = x^c + ½δ n` on p and `x^q = x^c − ½δ n` on q (x^c the
/// contact point, mid-way in the overlap), each relative to its body's material, in current
/// spatial axes; tangent vectors. They solve
/// `(I + ½δK^p) δr^p − (I + ½δK^q) δr^q = dū^def`, `K^p δr^p + K^q δr^q = −dθ^rel × n`:
/// §3.6's travel on the surfaces offset through x^c (curvatures `K (I + ½δK)⁻¹`), mapped back
/// by `(I + ½δK)⁻¹`. At δ = 0 the tangential parts of `contact_travel`; objective; under p ↔ q
/// the two travels swap. Spheres: `δr^p = ρp (dū^def + (ρq − ½δ) w)/ℓ`,
/// `δr^q = ρq ((ρp − ½δ) w − dū^def)/ℓ`, w = dθ^rel × n, ℓ = ρp + ρq − δ. A negative δ (a gap
/// between bodies on a common normal) is allowed.
/// @return `ok`; `non_finite_input` (value 0) for a NaN/Inf overlap or motion;
/// `overlap_too_large` (value 0) when ½δ reaches a centre of curvature of either surface
/// (`1 + ½δκ ≤ 0` for a principal curvature κ); `non_finite_result` (value 0) when the offset
/// curvatures or the travels overflow; otherwise the status and fallback of `contact_travel` on
/// the offset surfaces (`singular_curvature_sum`: pseudo-inverse).
template <class S, int D>
Checked<ContactTravel<S, D>> overlap_travel(const Contact<S, D>& c, const PairMotion<S, D>& m,
                                            S overlap) {
  using Tan = Eigen::Matrix<S, D - 1, D - 1>;
  const ContactTravel<S, D> zero{Vec<S, D>::Zero(), Vec<S, D>::Zero()};
  if (!((overlap - overlap) == S(0))) return {zero, Status::non_finite_input};
  const Eigen::Matrix<S, D, D - 1> T = tangent_basis(c.n()).matrix;
  const Tan kp = T.transpose() * c.K_p() * T, kq = T.transpose() * c.K_q() * T;
  const auto ip = detail::offset_inverse<S, D - 1>(kp, overlap);
  const auto iq = detail::offset_inverse<S, D - 1>(kq, overlap);
  if (!ip.second || !iq.second) return {zero, Status::overlap_too_large};
  // the offset surfaces' curvatures k (I + ½δk)⁻¹: symmetric (the factors commute), made so exactly
  const Tan op = kp * ip.first, oq = kq * iq.first;
  const Mat<S, D> Kp = T * Tan((op + op.transpose()) / S(2)) * T.transpose();
  const Mat<S, D> Kq = T * Tan((oq + oq.transpose()) / S(2)) * T.transpose();
  if (!detail::all_finite(Kp) || !detail::all_finite(Kq)) return {zero, Status::non_finite_result};
  const auto offset = Contact<S, D>::unchecked(c.x_p(), c.x_q(), c.x_c(), c.n(), Kp, Kq);
  const auto t = contact_travel(offset, m);
  if (t.status() == Status::non_finite_input || t.status() == Status::non_finite_result)
    return {zero, t.status()};
  const ContactTravel<S, D> travel{
      T * (ip.first * (T.transpose() * t.value_or_fallback().dr_p)),
      T * (iq.first * (T.transpose() * t.value_or_fallback().dr_q))};
  if (!detail::all_finite(travel.dr_p) || !detail::all_finite(travel.dr_q))
    return {zero, detail::non_finite_status(m)};
  return {travel, t.status()};
}

ROLLKIN_END_NAMESPACE

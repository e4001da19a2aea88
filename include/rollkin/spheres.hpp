#pragma once
/// @file spheres.hpp
/// @brief The spheres/disks fast path (theory §3.6, §4, §8): `SphereContact`, built from the
/// centres and radii alone, and every measure of the general path in its closed form for
/// `K = −P/ρ`, with no curvature tensor, projector or pseudo-inverse.
///
/// Closed forms used (theory §3.6): `(K^p+K^q)⁺ = −R* P`, `R* = ρpρq/(ρp+ρq)`, so
/// Type 3 = `R* (dθ^rel × n) + ½ (ρp−ρq)/(ρp+ρq) P du^def`; Type 2 (theory §3.7 reduced form with
/// λ = n): `(ab/ℓ)(dθ^rel × n) − (a+b)/(2ℓ) P du^def − (a+b)/(2ℓ)(dθ^rel·n)(r^p × n)`, a = r^p·n,
/// b = r^q·n. The results equal those of the general path on
/// `make_contact(x_p, x_q, x_c, n, sphere_curvature(ρp, n), sphere_curvature(ρq, n))` to rounding
/// (tests/unit/test_spheres.cpp); `SphereContact::contact()` builds that general contact for
/// anything this header does not cover (matrices, `reconstruct`).
///
/// Geometry (the DEM-standard rule, as in LAMMPS/LIGGGHTS and the example driver): the reference
/// points are the centres, `n = (x_q − x_p)/ℓ` points out of p into q, the overlap is
/// `δ = ρp + ρq − ℓ`, and the contact point is mid-way in the overlap,
/// `x^c = x_p + (ρp − δ/2) n` (so `r^p = (ρp − δ/2) n`, `r^q = −(ρq − δ/2) n`). `*_at` factories
/// take a contact point of your own instead. Separated spheres (δ < 0) are not an error: the point
/// is then mid-way in the gap.
///
/// Cost: every function here is a few dozen flops, inlined; the arithmetic is written per
/// component (no Eigen expression inside), so the batched kernels of `batch.hpp` run exactly the
/// same operations vectorised across contacts and give bitwise the same results.


#include <Eigen/Core>
#include <cstddef>

#include "config.hpp"
#include "contact.hpp"
#include "curvature.hpp"
#include "deformation.hpp"
#include "modes.hpp"
#include "motion.hpp"
#include "rigid.hpp"
#include "rolling.hpp"
#include "detail/sphere_checks.hpp"
#include "detail/sphere_kernels.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief A contact of two spheres (3D) or disks (2D) with the centres as reference points.
///
/// Holds the centres, radii, normal, lever arms, ℓ, R* and the Type 3 sliding coupling; nothing
/// else is needed by any measure (no curvature tensor). Build it with `make_sphere_contact`
/// (checked) or `SphereContact::unchecked` (hot loops; debug builds assert validity), from
/// `Eigen::Map`s of a DEM code's arrays. Class invariant (when made by the checked factories):
/// every member finite, ρp, ρq > 0, ℓ > Tolerance::coincident()·(ρp + ρq).
template <class Scalar_, int Dim_>
class SphereContact {
 public:
  using Scalar = Scalar_;
  static constexpr int Dim = Dim_;
  static_assert(Dim == 2 || Dim == 3, "rollkin: Dim must be 2 (disks) or 3 (spheres)");
  using VecT = Vec<Scalar, Dim>;
  using Geometry = detail::SphereGeometry<Scalar, Dim>;

  /// A finite placeholder: p at 0 and q at e1, radii ½, touching at e1/2 (n = e1).
  SphereContact() {
    detail::Arr<Scalar, Dim> xq{};
    xq[0] = Scalar(1);
    g_ = detail::sphere_geometry<Scalar, Dim>(detail::Arr<Scalar, Dim>{}, xq, Scalar(0.5), Scalar(0.5));
  }

  /// @brief Mid-overlap contact of the spheres centred at x_p, x_q with radii ρp, ρq, without
  /// validation (debug builds assert `validate(...) == ok`). Accepts `Eigen::Map`s.
  template <class E1, class E2>
  [[nodiscard]] static ROLLKIN_INLINE SphereContact unchecked(const Eigen::MatrixBase<E1>& x_p,
                                                const Eigen::MatrixBase<E2>& x_q,
                                                const Scalar& rho_p, const Scalar& rho_q) {
    const auto xp = detail::to_arr<Scalar, Dim>(x_p), xq = detail::to_arr<Scalar, Dim>(x_q);
    ROLLKIN_ASSERT((detail::sphere_input_status<Scalar, Dim>(xp, xq, rho_p, rho_q, nullptr) == Status::ok),
                   "rollkin::SphereContact::unchecked: invalid sphere contact");
    return SphereContact(InPlace{}, [&] { return detail::sphere_geometry<Scalar, Dim>(xp, xq, rho_p, rho_q); });
  }
  /// @brief As `unchecked`, with the contact point x_c of your choice (lever arms x_c − x_p,
  /// x_c − x_q; n is still the unit centre line).
  template <class E1, class E2, class E3>
  [[nodiscard]] static ROLLKIN_INLINE SphereContact unchecked_at(const Eigen::MatrixBase<E1>& x_p,
                                                   const Eigen::MatrixBase<E2>& x_q,
                                                   const Scalar& rho_p, const Scalar& rho_q,
                                                   const Eigen::MatrixBase<E3>& x_c) {
    const auto xp = detail::to_arr<Scalar, Dim>(x_p), xq = detail::to_arr<Scalar, Dim>(x_q),
               xc = detail::to_arr<Scalar, Dim>(x_c);
    ROLLKIN_ASSERT((detail::sphere_input_status<Scalar, Dim>(xp, xq, rho_p, rho_q, &xc) == Status::ok),
                   "rollkin::SphereContact::unchecked_at: invalid sphere contact");
    return SphereContact(InPlace{}, [&] { return detail::sphere_geometry_at<Scalar, Dim>(xp, xq, rho_p, rho_q, xc); });
  }
  /// @brief Wraps precomputed geometry (the batched kernels); no check.
  static ROLLKIN_INLINE SphereContact from_geometry(const Geometry& g) { return SphereContact(g); }

  VecT x_p() const { return detail::to_vec<Scalar, Dim>(g_.x_p); }  ///< centre of p
  VecT x_q() const { return detail::to_vec<Scalar, Dim>(g_.x_q); }  ///< centre of q
  VecT n() const { return detail::to_vec<Scalar, Dim>(g_.n); }      ///< unit normal, out of p
  VecT r_p() const { return detail::to_vec<Scalar, Dim>(g_.r_p); }  ///< lever arm x^c − x_p
  VecT r_q() const { return detail::to_vec<Scalar, Dim>(g_.r_q); }  ///< lever arm x^c − x_q
  VecT x_c() const { return x_p() + r_p(); }                        ///< contact point
  VecT l() const { return x_q() - x_p(); }                          ///< branch vector
  Scalar rho_p() const { return g_.rho_p; }                         ///< radius of p
  Scalar rho_q() const { return g_.rho_q; }                         ///< radius of q
  Scalar ell() const { return g_.ell; }                             ///< |x_q − x_p|
  Scalar overlap() const { return g_.rho_p + g_.rho_q - g_.ell; }   ///< δ (> 0: overlapping)
  /// R* = ρpρq/(ρp+ρq), so that (K^p+K^q)⁺ = −R* P (theory §3.6).
  Scalar effective_radius() const { return g_.reff; }
  /// ½(ρp−ρq)/(ρp+ρq), the coefficient of P du^def in Type 3 (theory §3.6).
  Scalar sliding_coupling() const { return g_.coupling; }
  /// The same contact for the general path: `Contact::unchecked` with `sphere_curvature`.
  Contact<Scalar, Dim> contact() const {
    const VecT nn = n();
    return Contact<Scalar, Dim>::unchecked(x_p(), x_q(), x_c(), nn, sphere_curvature(g_.rho_p, nn),
                                           sphere_curvature(g_.rho_q, nn));
  }
  /// The scalar data (used by the kernels of this header and of batch.hpp).
  const Geometry& geometry() const { return g_; }

 private:
  explicit SphereContact(const Geometry& g) : g_(g) {}
  /// Builds g_ from make()'s prvalue without a copy (guaranteed elision).
  struct InPlace {};
  template <class F>
  ROLLKIN_INLINE SphereContact(InPlace, F&& make) : g_(make()) {}
  Geometry g_;
};

namespace detail {
template <class S, int D>
Checked<SphereContact<S, D>> make_sphere_contact(const Arr<S, D>& xp, const Arr<S, D>& xq, S rho_p,
                                                 S rho_q, const Arr<S, D>* xc) {
  using C = SphereContact<S, D>;
  const Status s = sphere_input_status<S, D>(xp, xq, rho_p, rho_q, xc);
  if (s != Status::ok) return {C(), s};
  const SphereGeometry<S, D> g =
      xc ? sphere_geometry_at<S, D>(xp, xq, rho_p, rho_q, *xc) : sphere_geometry<S, D>(xp, xq, rho_p, rho_q);
  if (!geometry_finite(g)) return {C(), Status::non_finite_result};
  return {C::from_geometry(g), Status::ok};
}
}  // namespace detail

/// @brief Validates and builds the mid-overlap contact of two spheres or disks (see the file
/// comment). Accepts any Eigen vectors or `Map`s.
/// @return the contact and `ok`, or the finite placeholder `SphereContact()` and the first failed
/// check: `non_finite_input`, `invalid_size` (a radius ≤ 0), `coincident_reference_points`
/// (ℓ ≤ Tolerance::coincident()·(ρp + ρq)), or `non_finite_result` (finite input overflowed).
template <class E1, class E2>
Checked<SphereContact<typename E1::Scalar, E1::RowsAtCompileTime>> make_sphere_contact(
    const Eigen::MatrixBase<E1>& x_p, const Eigen::MatrixBase<E2>& x_q,
    const typename E1::Scalar& rho_p, const typename E1::Scalar& rho_q) {
  using S = typename E1::Scalar;
  constexpr int D = E1::RowsAtCompileTime;
  detail::check_dim<D>();
  return detail::make_sphere_contact<S, D>(detail::to_arr<S, D>(x_p), detail::to_arr<S, D>(x_q), rho_p,
                                           rho_q, nullptr);
}

/// @brief As `make_sphere_contact`, with a contact point of your own (x_c must be finite).
template <class E1, class E2, class E3>
Checked<SphereContact<typename E1::Scalar, E1::RowsAtCompileTime>> make_sphere_contact_at(
    const Eigen::MatrixBase<E1>& x_p, const Eigen::MatrixBase<E2>& x_q,
    const typename E1::Scalar& rho_p, const typename E1::Scalar& rho_q,
    const Eigen::MatrixBase<E3>& x_c) {
  using S = typename E1::Scalar;
  constexpr int D = E1::RowsAtCompileTime;
  detail::check_dim<D>();
  const auto xc = detail::to_arr<S, D>(x_c);
  return detail::make_sphere_contact<S, D>(detail::to_arr<S, D>(x_p), detail::to_arr<S, D>(x_q), rho_p,
                                           rho_q, &xc);
}

// ---- the measures on a SphereContact: same names, meaning and statuses as the general ones ----

/// @brief `dv^p = du^p + dθ^p × r^p` (theory §1).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> contact_velocity_p(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return detail::to_vec<S, D>(detail::sphere_core(c.geometry(), detail::motion_arrays(m)).dv_p);
}
/// @brief `dv^q = du^q + dθ^q × r^q` (theory §1).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> contact_velocity_q(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return detail::to_vec<S, D>(detail::sphere_core(c.geometry(), detail::motion_arrays(m)).dv_q);
}
/// @brief `du^def = dv^q − dv^p` (eq. 1).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> deformation(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return detail::to_vec<S, D>(detail::sphere_core(c.geometry(), detail::motion_arrays(m)).d);
}
/// @brief `dθ^rel = dθ^q − dθ^p` (eq. 2).
template <class S, int D>
ROLLKIN_INLINE Rot<S, D> relative_rotation(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  (void)c;
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  return m.dth_q - m.dth_p;
}
/// @brief `{du^def, dθ^rel}` (theory §2).
template <class S, int D>
ROLLKIN_INLINE ObjectiveCore<S, D> objective_core(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  const detail::SphereCore<S, D> k = detail::sphere_core(c.geometry(), detail::motion_arrays(m));
  return {detail::to_vec<S, D>(k.d), detail::to_vec<S, rot_dim(D)>(k.w)};
}
/// @brief `n·du^def` (theory §3.1).
template <class S, int D>
ROLLKIN_INLINE S normal_deformation(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  const auto& g = c.geometry();
  return detail::dot<S, D>(g.n, detail::sphere_core(g, detail::motion_arrays(m)).d);
}
/// @brief Sliding `P du^def` (theory §3.1).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> tangential_deformation(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  const auto& g = c.geometry();
  const auto k = detail::sphere_core(g, detail::motion_arrays(m));
  return detail::to_vec<S, D>(detail::tangential<S, D>(g.n, k.d, detail::dot<S, D>(g.n, k.d)));
}
/// @brief Type 1 rolling `P dθ^rel` (eq. 3; 2D: dθ^rel).
template <class S, int D>
ROLLKIN_INLINE Rot<S, D> rolling_type1(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  if constexpr (D == 2) {
    (void)c;
    return m.dth_q - m.dth_p;
  } else {
    const auto& g = c.geometry();
    const auto w = detail::to_arr<S, 3>(Rot<S, 3>(m.dth_q - m.dth_p));
    return detail::to_vec<S, 3>(detail::tangential<S, 3>(g.n, w, detail::dot<S, 3>(g.n, w)));
  }
}
/// @brief Order-free Type 1 rolling `dθ^rel × n` (eq. 5).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> rolling_type1_cross_n(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  const auto w = detail::to_arr<S, rot_dim(D)>(Rot<S, D>(m.dth_q - m.dth_p));
  return detail::to_vec<S, D>(detail::cross_rv<S, D>(w, c.geometry().n));
}
/// @brief Order-free twist `dθ^rel·n` (eq. 6), 3D only.
template <class S, int D>
ROLLKIN_INLINE S twist(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  static_assert(D == 3, "rollkin::twist: there is no twist mode in 2D");
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  const auto w = detail::to_arr<S, 3>(Rot<S, 3>(m.dth_q - m.dth_p));
  return detail::dot<S, 3>(w, c.geometry().n);
}
/// @brief Twist vector `(dθ^rel·n) n` (eq. 4), 3D only.
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> twist_vector(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  return twist(c, m) * c.n();
}

namespace detail {
/// The checked-measure pattern: compute `count` values into out, then the status of the result
/// (one quick sum; the exact checks only when it fails), zeroing out on failure.
template <class S, int D>
ROLLKIN_INLINE Status finish_checked(const PairMotion<S, D>& m, S* out, int count, Status ok_status) {
  if (sum_finite(out, count)) return ok_status;
  const Status s = result_status(m, out, count);
  if (s == Status::ok) return ok_status;
  for (int i = 0; i < count; ++i) out[i] = S(0);
  return s;
}
}  // namespace detail

/// @brief Type 3 rolling (eq. 11) for spheres: `R*(dθ^rel × n) + ½(ρp−ρq)/(ρp+ρq) P du^def`.
/// @return `ok` (never singular for two spheres); `non_finite_input` (value 0) for a non-finite
/// motion; `non_finite_result` (value 0) when finite inputs overflow.
template <class S, int D>
ROLLKIN_INLINE Checked<Vec<S, D>> rolling_type3(const SphereContact<S, D>& c, const PairMotion<S, D>& m) {
  const auto& g = c.geometry();
  const auto k = detail::sphere_core(g, detail::motion_arrays(m));
  detail::Arr<S, D> u = detail::sphere_type3(g, k, detail::dot<S, D>(g.n, k.d));
  const Status s = detail::finish_checked(m, u.data(), D, Status::ok);
  return {detail::to_vec<S, D>(u), s};
}

/// @brief Contact-point travel over each surface (theory §3.6): Type 3 ± ½ du^def; statuses as
/// `rolling_type3`.
template <class S, int D>
ROLLKIN_INLINE Checked<ContactTravel<S, D>> contact_travel(const SphereContact<S, D>& c,
                                                           const PairMotion<S, D>& m) {
  const auto& g = c.geometry();
  const auto k = detail::sphere_core(g, detail::motion_arrays(m));
  const detail::Arr<S, D> u = detail::sphere_type3(g, k, detail::dot<S, D>(g.n, k.d));
  detail::Arr<S, 2 * D> t;
  detail::sphere_travel(u, k, t.data());
  const Status s = detail::finish_checked(m, t.data(), 2 * D, Status::ok);
  ContactTravel<S, D> out;
  for (int i = 0; i < D; ++i) {
    out.dr_p(i) = t[static_cast<std::size_t>(i)];
    out.dr_q(i) = t[static_cast<std::size_t>(D + i)];
  }
  return {out, s};
}

/// @brief The Type 2 rolling vector (eqs. 8–10, theory §3.7) for spheres with centre references:
/// `(ab/ℓ)(dθ^rel × n) − (a+b)/(2ℓ) P du^def − (a+b)/(2ℓ)(dθ^rel·n)(r^p × n)`, a = r^p·n, b = r^q·n
/// (basis-independent: l ∥ n). For the mid-overlap point it differs from −Type 3 by O(δ/ρ)
/// (theory §4). @return `ok`, `non_finite_input` or `non_finite_result` (value 0).
template <class S, int D>
ROLLKIN_INLINE Checked<Vec<S, D>> rolling_type2_vector(const SphereContact<S, D>& c,
                                                       const PairMotion<S, D>& m) {
  const auto& g = c.geometry();
  const auto k = detail::sphere_core(g, detail::motion_arrays(m));
  detail::Arr<S, D> v = detail::sphere_type2(g, k, detail::dot<S, D>(g.n, k.d));
  const Status s = detail::finish_checked(m, v.data(), D, Status::ok);
  return {detail::to_vec<S, D>(v), s};
}

/// @brief The rigid coordinates (theory §5), Option C (default) or B.
template <class S, int D>
ROLLKIN_INLINE RigidMotion<S, D> rigid_coordinates(const SphereContact<S, D>& c, const PairMotion<S, D>& m,
                                                   RigidCoordinates which = RigidCoordinates::contact_mean) {
  ROLLKIN_ASSERT(m.finite(), "rollkin: non-finite motion");
  using M = Modes<S, D>;
  S y[static_cast<std::size_t>(M::size)];
  const auto mo = detail::motion_arrays(m);
  const detail::SphereBasis<S, D> b{};  // not used by the rigid coordinates
  if (which == RigidCoordinates::branch)
    detail::sphere_decompose<RollingCoordinates::type1, RigidCoordinates::branch>(c.geometry(), mo, b, y);
  else
    detail::sphere_decompose<RollingCoordinates::type1, RigidCoordinates::contact_mean>(c.geometry(), mo, b, y);
  RigidMotion<S, D> r;
  for (int i = 0; i < D; ++i) r.dw_c(i) = y[M::i_translation + i];
  for (int i = 0; i < rot_dim(D); ++i) r.dOmega(i) = y[M::i_rotation + i];
  return r;
}

/// @brief The robust tangent basis of theory §6.1 for a sphere contact (`tangent_basis(c.n())`,
/// computed per component).
template <class S, int D>
ROLLKIN_INLINE TangentBasis<S, D> tangent_basis(const SphereContact<S, D>& c) {
  return detail::tangent_basis_of(detail::sphere_basis<S, D>(c.geometry().n));
}

namespace detail {
template <class S, int D>
ROLLKIN_INLINE Checked<Modes<S, D>> sphere_decompose_checked(const SphereContact<S, D>& c,
                                                             const PairMotion<S, D>& m,
                                                             const SphereBasis<S, D>& b,
                                                             const DecompositionOptions& options) {
  using M = Modes<S, D>;
  Checked<M> out = CheckedAccess::make<M>();  // filled in place: no copy of the 12 + basis values
  M& modes = CheckedAccess::value(out);
  modes.basis = tangent_basis_of(b);
  modes.options = options;
  S* y = modes.y.data();
  sphere_decompose(options, c.geometry(), motion_arrays(m), b, y);
  CheckedAccess::set_status(out, finish_checked(m, y, M::size, Status::ok));
  return out;
}
}  // namespace detail

/// @brief The 12-mode (6 in 2D) decomposition (theory §6) of a sphere contact on a given basis;
/// the same coordinates as the general `decompose` on `c.contact()`.
/// @return `ok` (Type 3 is never singular for two spheres); `non_finite_input` (y = 0) for a
/// non-finite motion; `non_finite_result` (y = 0) when finite inputs overflow.
template <class S, int D>
ROLLKIN_INLINE Checked<Modes<S, D>> decompose(const SphereContact<S, D>& c, const PairMotion<S, D>& m,
                                              const TangentBasis<S, D>& basis,
                                              const DecompositionOptions& options = {}) {
  return detail::sphere_decompose_checked(c, m, detail::sphere_basis(basis), options);
}

/// @brief `decompose` on the robust basis `tangent_basis(c.n())` (theory §6.1).
template <class S, int D>
ROLLKIN_INLINE Checked<Modes<S, D>> decompose(const SphereContact<S, D>& c, const PairMotion<S, D>& m,
                                              const DecompositionOptions& options = {}) {
  return detail::sphere_decompose_checked(c, m, detail::sphere_basis<S, D>(c.geometry().n), options);
}

ROLLKIN_END_NAMESPACE

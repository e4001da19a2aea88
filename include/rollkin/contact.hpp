#pragma once
/// @file contact.hpp
/// @brief The contact geometry of a pair (theory §1): reference points, contact point, normal,
/// curvature tensors, the derived lever arms and tangent-plane inverse of K^p + K^q, and the
/// tangent bases (theory §6.1).
///
/// Conventions (theory §1): `n` is the unit normal **outward from p** (it points into q);
/// `r^p = x^c − x^p`, `r^q = x^c − x^q`, `l = x^q − x^p = r^p − r^q`; each curvature tensor
/// `K = −S` is minus the shape operator of that body's surface with respect to its own outward
/// normal (p: n, q: −n), so K is **negative semidefinite for convex bodies**: a sphere or disk
/// of radius ρ has `K = −P/ρ`, a plane `K = 0`, a concave cup `K = +P/ρ` (see curvature.hpp).
/// The reference points are any material points of the two bodies (centres are usual).

#include <Eigen/Core>
#include <initializer_list>
#include <utility>

#include "checks.hpp"
#include "config.hpp"
#include "status.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief An orthonormal basis of the tangent plane: the columns of `matrix()` (one column
/// `t1` in 2D, two columns `t1, t2` with `t1 × t2 = n` in 3D).
template <class Scalar, int Dim>
struct TangentBasis {
  Eigen::Matrix<Scalar, Dim, Dim - 1> matrix;
  Vec<Scalar, Dim> t1() const { return matrix.col(0); }
  /// @pre Dim == 3
  Vec<Scalar, Dim> t2() const {
    static_assert(Dim == 3, "rollkin: a 2D tangent plane has only t1");
    return matrix.col(1);
  }
};

/// @brief The robust tangent basis of theory §6.1 for a unit normal: 2D `t1 = perp(n) = e3 × n`;
/// 3D `t1 = unit(a − (a·n)n)` with `a` the coordinate axis of smallest |n_i|, `t2 = n × t1`.
template <class Derived>
ROLLKIN_INLINE TangentBasis<typename Derived::Scalar, Derived::RowsAtCompileTime> tangent_basis(
    const Eigen::MatrixBase<Derived>& n_in) {
  using Scalar = typename Derived::Scalar;
  constexpr int Dim = Derived::RowsAtCompileTime;
  detail::check_dim<Dim>();
  EIGEN_STATIC_ASSERT_VECTOR_ONLY(Derived);
  const Vec<Scalar, Dim> n = n_in;
  TangentBasis<Scalar, Dim> b;
  if constexpr (Dim == 2) {
    b.matrix.col(0) = detail::perp<Scalar>(n);
  } else {
    using std::abs;
    using std::sqrt;
    // Axis e_k of smallest |n_k| (ties: lowest k), selected without run-time indexing, which
    // would force the vectors through memory (docs/performance.md).
    const Scalar a0 = abs(n(0)), a1 = abs(n(1)), a2 = abs(n(2));
    const bool k0 = a0 <= a1 && a0 <= a2, k1 = !k0 && a1 <= a2, k2 = !k0 && !k1;
    const Vec<Scalar, 3> e(k0 ? Scalar(1) : Scalar(0), k1 ? Scalar(1) : Scalar(0),
                           k2 ? Scalar(1) : Scalar(0));
    Vec<Scalar, 3> t = e - n.dot(e) * n;
    t /= sqrt(t.squaredNorm());
    b.matrix.col(0) = t;
    b.matrix.col(1) = n.cross(t);
  }
  return b;
}

/// @brief A checked tangent basis from the unit normal and a unit tangent t1 (3D: t2 = n × t1,
/// so `t1 × t2 = n`; 2D: t1 must be ±perp(n)) (theory §6.1). Use it instead of filling
/// `TangentBasis` by hand: `decompose`/`reconstruct` trust their basis.
/// @return `ok`; `non_finite_input` (n or t1), `zero_normal`, `non_unit_normal` (n, then t1),
/// `not_tangent` when |t1·n| > Tolerance::unit(), or `non_finite_result` (an overflowed basis;
/// it cannot happen for unit inputs, but the result is checked like every other). The fallback
/// is `tangent_basis(e1)` (t1 = e2 in 3D, perp(e1) = e2 in 2D), finite.
template <class D1, class D2>
Checked<TangentBasis<typename D1::Scalar, D1::RowsAtCompileTime>> make_tangent_basis(
    const Eigen::MatrixBase<D1>& n_in, const Eigen::MatrixBase<D2>& t1_in) {
  using Scalar = typename D1::Scalar;
  constexpr int Dim = D1::RowsAtCompileTime;
  detail::check_dim<Dim>();
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(D2, Dim);
  using std::abs;
  const Vec<Scalar, Dim> n = n_in, t1 = t1_in;
  const TangentBasis<Scalar, Dim> fallback = tangent_basis(Vec<Scalar, Dim>(Vec<Scalar, Dim>::Unit(0)));
  if (!detail::all_finite(n) || !detail::all_finite(t1)) return {fallback, Status::non_finite_input};
  for (const Vec<Scalar, Dim>* v : {&n, &t1}) {
    const Status s = detail::unit_vector_status(*v);
    if (s != Status::ok) return {fallback, s};
  }
  if (abs(n.dot(t1)) > Scalar(Tolerance<Scalar>::unit())) return {fallback, Status::not_tangent};
  TangentBasis<Scalar, Dim> b;
  b.matrix.col(0) = t1;
  if constexpr (Dim == 3) b.matrix.col(1) = n.cross(t1);
  if (!detail::all_finite(b.matrix)) return {fallback, Status::non_finite_result};
  return {b, Status::ok};
}

/// @brief Contact geometry of a pair p, q at the current instant.
///
/// Class invariant (when made by `make_contact`): all members finite, `|‖n‖ − 1| ≤
/// Tolerance::unit()`, K^p and K^q symmetric with `K n ≈ 0`, `ℓ > 0`. The inverse of
/// `A = K^p + K^q` on the tangent plane is computed once here (theory §9): `type3_status()` is
/// `singular_curvature_sum` when A is singular there (flat on flat, parallel cylinders,
/// conforming surfaces), and `curvature_sum_inverse()` is then the Moore–Penrose
/// pseudo-inverse on the tangent plane (zero on the null direction) — the documented fallback.
/// When finite curvatures overflow on the way to the inverse (|K| near the limits of Scalar:
/// ‖A‖², det A or the inverse itself out of range), `type3_status()` is `non_finite_result` and
/// `curvature_sum_inverse()` is zero: the stored inverse is finite in every case.
template <class Scalar_, int Dim_>
class Contact {
 public:
  using Scalar = Scalar_;
  static constexpr int Dim = Dim_;
  static_assert(Dim == 2 || Dim == 3, "rollkin: Dim must be 2 (disks, planar curves) or 3");
  using VecT = Vec<Scalar, Dim>;
  using MatT = Mat<Scalar, Dim>;

  /// A finite placeholder (p at 0, q at e1·1, n = e1, flat surfaces); not a valid contact.
  Contact()
      : x_p_(VecT::Zero()),
        x_q_(VecT::Unit(0)),
        x_c_(VecT::Unit(0) / Scalar(2)),
        n_(VecT::Unit(0)),
        K_p_(MatT::Zero()),
        K_q_(MatT::Zero()),
        A_inv_(MatT::Zero()),
        type3_status_(Status::singular_curvature_sum) {}

  /// @brief Builds a contact without validating it (hot loops); debug builds assert validity.
  static Contact unchecked(const VecT& x_p, const VecT& x_q, const VecT& x_c, const VecT& n,
                           const MatT& K_p, const MatT& K_q) {
    ROLLKIN_ASSERT(validate(x_p, x_q, x_c, n, K_p, K_q) == Status::ok,
                   "rollkin::Contact::unchecked: invalid contact geometry");
    return Contact(x_p, x_q, x_c, n, K_p, K_q);
  }

  /// @brief The status `make_contact` would report for these inputs.
  static Status validate(const VecT& x_p, const VecT& x_q, const VecT& x_c, const VecT& n,
                         const MatT& K_p, const MatT& K_q) {
    using Tol = Tolerance<Scalar>;
    if (!detail::all_finite(x_p) || !detail::all_finite(x_q) || !detail::all_finite(x_c) ||
        !detail::all_finite(n) || !detail::all_finite(K_p) || !detail::all_finite(K_q))
      return Status::non_finite_input;
    const Status unit = detail::unit_vector_status(n);
    if (unit != Status::ok) return unit;
    for (const MatT* K : {&K_p, &K_q}) {
      const Scalar k = K->norm();
      if (k == Scalar(0)) continue;
      if ((*K - K->transpose()).norm() > Scalar(Tol::tangent()) * k) return Status::curvature_not_tangent;
      if ((*K * n).norm() > Scalar(Tol::tangent()) * k) return Status::curvature_not_tangent;
    }
    const Scalar ell = (x_q - x_p).norm();
    const Scalar lever = (x_c - x_p).norm() + (x_c - x_q).norm();
    if (ell <= Scalar(Tol::coincident()) * lever) return Status::coincident_reference_points;
    return Status::ok;
  }

  const VecT& x_p() const { return x_p_; }  ///< reference point of p
  const VecT& x_q() const { return x_q_; }  ///< reference point of q
  const VecT& x_c() const { return x_c_; }  ///< contact point
  const VecT& n() const { return n_; }      ///< unit normal, outward from p
  const MatT& K_p() const { return K_p_; }  ///< curvature tensor of p (theory §1 signs)
  const MatT& K_q() const { return K_q_; }  ///< curvature tensor of q (theory §1 signs)
  VecT r_p() const { return x_c_ - x_p_; }  ///< lever arm of p, x^c − x^p
  VecT r_q() const { return x_c_ - x_q_; }  ///< lever arm of q, x^c − x^q
  VecT l() const { return x_q_ - x_p_; }    ///< branch vector x^q − x^p = r^p − r^q
  /// Tangent projector P = I − n nᵀ.
  MatT projector() const { return MatT::Identity() - n_ * n_.transpose(); }
  /// (K^p + K^q)⁺ on the tangent plane (zero on n); pseudo-inverse if singular, zero if it
  /// overflowed (theory §3.6, §9). Always finite.
  const MatT& curvature_sum_inverse() const { return A_inv_; }
  /// `ok`; `singular_curvature_sum` when Type 3 rolling is undefined for this geometry; or
  /// `non_finite_result` when finite curvatures overflowed on the way to the inverse.
  Status type3_status() const { return type3_status_; }

 private:
  Contact(const VecT& x_p, const VecT& x_q, const VecT& x_c, const VecT& n, const MatT& K_p,
          const MatT& K_q)
      : x_p_(x_p), x_q_(x_q), x_c_(x_c), n_(n), K_p_(K_p), K_q_(K_q) {
    compute_curvature_sum_inverse();
  }

  void compute_curvature_sum_inverse() {
    using std::abs;
    using Tol = Tolerance<Scalar>;
    const MatT P = projector();
    const MatT A = P * (K_p_ + K_q_) * P;
    const Scalar eps = Scalar(Tol::singular());
    const Scalar scale = K_p_.norm() + K_q_.norm();
    const Scalar f2 = A.squaredNorm();
    if (!detail::is_finite(f2)) return overflowed();  // finite K, but K^p + K^q or ‖A‖² overflowed
    type3_status_ = Status::singular_curvature_sum;
    if (f2 <= (eps * scale) * (eps * scale)) {  // A ≈ 0: flat on flat, conforming
      A_inv_.setZero();
      return;
    }
    if constexpr (Dim == 2) {
      A_inv_ = A * (Scalar(1) / f2);  // rank 1: (λ t tᵀ)⁺ = t tᵀ/λ = A/λ²
      type3_status_ = Status::ok;
    } else {
      const Scalar tr = A.trace();
      const Scalar det = (tr * tr - f2) / Scalar(2);  // det of the tangent block (eigenvalue product)
      if (!detail::is_finite(det)) return overflowed();
      if (abs(det) <= eps * f2) {
        A_inv_ = A / f2;  // rank 1 (parallel cylinders): pseudo-inverse
      } else {
        A_inv_ = (tr * P - A) * (Scalar(1) / det);  // Cayley–Hamilton on the tangent plane
        type3_status_ = Status::ok;
      }
    }
    if (!detail::all_finite(A_inv_)) overflowed();  // 1/‖A‖² or 1/det overflowed
  }

  /// The fallback when finite curvatures overflow on the way to (K^p + K^q)⁺: zero.
  void overflowed() {
    A_inv_.setZero();
    type3_status_ = Status::non_finite_result;
  }

  VecT x_p_, x_q_, x_c_, n_;
  MatT K_p_, K_q_, A_inv_;
  Status type3_status_ = Status::ok;

  template <class S, int D>
  friend Contact<S, D> swapped(const Contact<S, D>& c);
};

/// @brief Validates and builds a contact (theory §1). Accepts any Eigen expressions or `Map`s.
/// @param x_p,x_q reference points of p and q
/// @param x_c contact point
/// @param n unit normal, outward from p
/// @param K_p,K_q curvature tensors (negative semidefinite for convex, theory §1)
/// @return the contact and `Status::ok`, or the finite placeholder `Contact()` and the first
/// failed check: `non_finite_input`, `zero_normal`, `non_unit_normal`, `curvature_not_tangent`,
/// `coincident_reference_points`. Every member of the returned contact is finite: a curvature
/// sum whose inverse overflows is reported by `type3_status()` (`non_finite_result`).
template <class D1, class D2, class D3, class D4, class D5, class D6>
Checked<Contact<typename D4::Scalar, D4::RowsAtCompileTime>> make_contact(
    const Eigen::MatrixBase<D1>& x_p, const Eigen::MatrixBase<D2>& x_q,
    const Eigen::MatrixBase<D3>& x_c, const Eigen::MatrixBase<D4>& n,
    const Eigen::MatrixBase<D5>& K_p, const Eigen::MatrixBase<D6>& K_q) {
  using Scalar = typename D4::Scalar;
  constexpr int Dim = D4::RowsAtCompileTime;
  detail::check_dim<Dim>();
  using C = Contact<Scalar, Dim>;
  const typename C::VecT xp = x_p, xq = x_q, xc = x_c, nn = n;
  const typename C::MatT Kp = K_p, Kq = K_q;
  const Status s = C::validate(xp, xq, xc, nn, Kp, Kq);
  if (s != Status::ok) return {C(), s};
  return {C::unchecked(xp, xq, xc, nn, Kp, Kq), Status::ok};
}

/// @brief The same contact with p and q relabelled (theory §7): x^p ↔ x^q, n → −n, K^p ↔ K^q.
template <class S, int D>
Contact<S, D> swapped(const Contact<S, D>& c) {
  Contact<S, D> s = c;
  std::swap(s.x_p_, s.x_q_);
  std::swap(s.K_p_, s.K_q_);
  s.n_ = -c.n_;
  return s;
}

/// @brief The geometric tangent basis of theory §6.1 used for the Type 2 vector (theory §3.7): 3D
/// `t1 = unit(P l)`, `t2 = n × t1` (fallback `tangent_basis(n)` when `‖P l‖ ≤
/// Tolerance::parallel()·ℓ`, e.g. spheres with centre reference points); 2D `t1 = perp(n)`.
template <class S, int D>
TangentBasis<S, D> geometric_tangent_basis(const Contact<S, D>& c) {
  if constexpr (D == 2) {
    return tangent_basis(c.n());
  } else {
    using std::sqrt;
    const Vec<S, 3> l = c.l();
    const Vec<S, 3> pl = c.projector() * l;
    const S pl2 = pl.squaredNorm();
    const S tol = S(Tolerance<S>::parallel());
    if (pl2 <= tol * tol * l.squaredNorm()) return tangent_basis(c.n());
    TangentBasis<S, 3> b;
    b.matrix.col(0) = pl / sqrt(pl2);
    b.matrix.col(1) = c.n().cross(Vec<S, 3>(b.matrix.col(0)));
    return b;
  }
}

ROLLKIN_END_NAMESPACE

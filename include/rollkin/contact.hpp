#pragma once
/// @file contact.hpp
/// @brief The contact geometry of a pair (theory §1): reference points, contact point, normal,
/// curvature tensors, the derived lever arms and tangent-plane inverse of K^p + K^q (the
/// tangent bases of theory §6.1 are in tangent_basis.hpp).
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

#include "config.hpp"
#include "detail/checks.hpp"
#include "status.hpp"
#include "tangent_basis.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {
struct ContactAccess;

/// (K^p + K^q)⁺ on the tangent plane from the 3×3 (2×2) matrices, and its status: the
/// definition of `Contact::curvature_sum_inverse()` for every valid contact (theory §3.6, §9).
/// `Contact` evaluates the same formulas on its tangent basis when n is a unit vector to
/// rounding (see `Contact`), and uses this one otherwise.
template <class Scalar, int Dim>
std::pair<Mat<Scalar, Dim>, Status> curvature_sum_inverse(const Vec<Scalar, Dim>& n,
                                                          const Mat<Scalar, Dim>& K_p,
                                                          const Mat<Scalar, Dim>& K_q) {
  using std::abs;
  using MatT = Mat<Scalar, Dim>;
  const std::pair<MatT, Status> overflowed{MatT::Zero(), Status::non_finite_result};
  const MatT P = MatT::Identity() - n * n.transpose();
  const MatT A = P * (K_p + K_q) * P;
  const Scalar eps = Scalar(Tolerance<Scalar>::singular());
  const Scalar scale = K_p.norm() + K_q.norm();
  const Scalar f2 = A.squaredNorm();
  if (!is_finite(f2)) return overflowed;  // finite K, but K^p + K^q or ‖A‖² overflowed
  if (f2 <= (eps * scale) * (eps * scale)) return {MatT::Zero(), Status::singular_curvature_sum};
  std::pair<MatT, Status> r{MatT::Zero(), Status::singular_curvature_sum};
  if constexpr (Dim == 2) {
    r = {A * (Scalar(1) / f2), Status::ok};  // rank 1: (λ t tᵀ)⁺ = t tᵀ/λ = A/λ²
  } else {
    const Scalar tr = A.trace();
    const Scalar det = (tr * tr - f2) / Scalar(2);  // det of the tangent block (eigenvalue product)
    if (!is_finite(det)) return overflowed;
    if (abs(det) <= eps * f2)
      r.first = A / f2;  // rank 1 (parallel cylinders): pseudo-inverse
    else
      r = {(tr * P - A) * (Scalar(1) / det), Status::ok};  // Cayley–Hamilton on the tangent plane
  }
  if (!all_finite(r.first)) return overflowed;  // 1/‖A‖² or 1/det overflowed
  return r;
}
}  // namespace detail

namespace detail {
/// The tangent block `Tᵀ K T` from `Tᵀ` (rows t_i), as sums of columns of Tᵀ: 2-vectors in 3D,
/// one SSE2 packet each in double.
template <class Scalar, int Dim>
ROLLKIN_INLINE Eigen::Matrix<Scalar, Dim - 1, Dim - 1> tangent_block(
    const Mat<Scalar, Dim>& K, const Eigen::Matrix<Scalar, Dim - 1, Dim>& Tt) {
  using Col = Eigen::Matrix<Scalar, Dim - 1, 1>;
  Eigen::Matrix<Scalar, Dim - 1, Dim> X;  // Tᵀ K, column by column
  for (int j = 0; j < Dim; ++j) {
    Col x = Tt.col(0) * K(0, j);
    for (int k = 1; k < Dim; ++k) x += Tt.col(k) * K(k, j);
    X.col(j) = x;
  }
  Eigen::Matrix<Scalar, Dim - 1, Dim - 1> B;
  for (int b = 0; b < Dim - 1; ++b) {
    Col s = X.col(0) * Tt(b, 0);
    for (int j = 1; j < Dim; ++j) s += X.col(j) * Tt(b, j);
    B.col(b) = s;
  }
  return B;
}
}  // namespace detail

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
/// `curvature_sum_inverse()` is zero: the inverse is finite in every case.
///
/// Representation (internal): the constructor also computes the robust tangent basis
/// `T = tangent_basis(n)` (theory §6.1) and, when n is a unit vector to rounding
/// (|n·n − 1| ≤ 16 ε), Type 3 rolling on it, `Tᵀu = R_w Tᵀ(dθ^rel × n) + R_u Tᵀdu^def` with
/// the (D−1)×(D−1) tangent blocks `R_w = −(TᵀAT)⁺`, `R_u = −(TᵀAT)⁺ ½Tᵀ(K^p − K^q)T` (theory
/// §3.6): with `T Tᵀ = P` this is eq. (11) exactly, for any K accepted by `make_contact` (K n
/// ≠ 0 included: the blocks project K). For a normal that is unit only to Tolerance::unit(),
/// `T Tᵀ = P` holds only to that tolerance, so Type 3 then uses the 3×3 formulas of
/// `detail::curvature_sum_inverse` (same results, slower).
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
      : Contact(VecT::Zero(), VecT::Unit(0), VecT::Unit(0) / Scalar(2), VecT::Unit(0), MatT::Zero(),
                MatT::Zero()) {}

  /// @brief Builds a contact without validating it (hot loops); debug builds assert validity.
  /// Accepts any Eigen expressions or `Map`s of the right size.
  template <class E1, class E2, class E3, class E4, class E5, class E6>
  [[nodiscard]] static ROLLKIN_INLINE Contact unchecked(const Eigen::MatrixBase<E1>& x_p,
                                          const Eigen::MatrixBase<E2>& x_q,
                                          const Eigen::MatrixBase<E3>& x_c,
                                          const Eigen::MatrixBase<E4>& n,
                                          const Eigen::MatrixBase<E5>& K_p,
                                          const Eigen::MatrixBase<E6>& K_q) {
    Contact c(x_p, x_q, x_c, n, K_p, K_q);
    ROLLKIN_ASSERT(validate(c.x_p_, c.x_q_, c.x_c_, c.n_, c.K_p_, c.K_q_) == Status::ok,
                   "rollkin::Contact::unchecked: invalid contact geometry");
    return c;
  }

  /// @brief The status `make_contact` would report for these inputs.
  static Status validate(const VecT& x_p, const VecT& x_q, const VecT& x_c, const VecT& n,
                         const MatT& K_p, const MatT& K_q) {
    using Tol = Tolerance<Scalar>;
    // x − x is 0 for finite x and NaN otherwise: one sum decides (types.hpp, all_finite)
    if (!((x_p - x_p).sum() + (x_q - x_q).sum() + (x_c - x_c).sum() + (n - n).sum() +
              (K_p - K_p).sum() + (K_q - K_q).sum() ==
          Scalar(0)))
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
  /// overflowed (theory §3.6, §9). Always finite. Assembled from the stored tangent blocks
  /// (`T (TᵀAT)⁺ Tᵀ`), so it costs a few products: keep it if you need it often.
  MatT curvature_sum_inverse() const {
    if (!tangent_form_) return detail::curvature_sum_inverse(n_, K_p_, K_q_).first;
    return Tt_.transpose() * tangent_inverse() * Tt_;
  }
  /// `ok`; `singular_curvature_sum` when Type 3 rolling is undefined for this geometry; or
  /// `non_finite_result` when finite curvatures overflowed on the way to the inverse.
  Status type3_status() const { return type3_status_; }

 private:
  using TanT = Eigen::Matrix<Scalar, Dim - 1, Dim>;        // Tᵀ: rows t_i
  using TanMat = Eigen::Matrix<Scalar, Dim - 1, Dim - 1>;  // a tangent-plane block

  template <class E1, class E2, class E3, class E4, class E5, class E6>
  ROLLKIN_INLINE Contact(const Eigen::MatrixBase<E1>& x_p, const Eigen::MatrixBase<E2>& x_q,
                         const Eigen::MatrixBase<E3>& x_c, const Eigen::MatrixBase<E4>& n,
                         const Eigen::MatrixBase<E5>& K_p, const Eigen::MatrixBase<E6>& K_q)
      : x_p_(x_p), x_q_(x_q), x_c_(x_c), n_(n), K_p_(K_p), K_q_(K_q) {
    compute_tangent_form();
  }

  /// (TᵀAT)⁺ from R_w (3D: R_w = −(TᵀAT)⁺ J, J(a, b) = (b, −a); 2D: R_w = −(TᵀAT)⁺).
  TanMat tangent_inverse() const {
    if constexpr (Dim == 2) {
      return -R_w_;
    } else {
      TanMat B;
      B.col(0) = -R_w_.col(1);
      B.col(1) = R_w_.col(0);
      return B;
    }
  }

  ROLLKIN_INLINE void compute_tangent_form() {
    using std::abs;
    using Tol = Tolerance<Scalar>;
    Tt_ = tangent_basis(n_).matrix.transpose();
    tangent_form_ = abs(n_.squaredNorm() - Scalar(1)) <= Scalar(16 * Tol::epsilon());
    if (!tangent_form_) {
      R_w_.setZero();  // unused
      R_u_.setZero();
      type3_status_ = detail::curvature_sum_inverse(n_, K_p_, K_q_).second;
      return;
    }
    // tangent blocks TᵀKT of K^p and K^q: A = P(K^p + K^q)P = T (TᵀAT) Tᵀ for T Tᵀ = P
    const TanMat Bp = detail::tangent_block(K_p_, Tt_), Bq = detail::tangent_block(K_q_, Tt_);
    const TanMat B = Bp + Bq;
    const Scalar eps = Scalar(Tol::singular());
    // ‖TᵀKT‖ = ‖K‖ to rounding for a valid K: ‖K‖² − ‖TᵀKT‖² ≤ ‖K n‖² + ‖Kᵀn‖² ≤ 5ε‖K‖²
    const Scalar scale = Bp.norm() + Bq.norm();
    const Scalar f2 = B.squaredNorm();  // = ‖A‖²
    if (!detail::is_finite(f2)) return overflowed();  // finite K, but a block or ‖A‖² overflowed
    type3_status_ = Status::singular_curvature_sum;
    if (f2 <= (eps * scale) * (eps * scale)) {  // A ≈ 0: flat on flat, conforming
      R_w_.setZero();
      R_u_.setZero();
      return;
    }
    TanMat Bi;  // (TᵀAT)⁺
    if constexpr (Dim == 2) {
      Bi = B * (Scalar(1) / f2);  // rank 1: A/‖A‖²
      type3_status_ = Status::ok;
    } else {
      const Scalar tr = B.trace();
      const Scalar det = (tr * tr - f2) / Scalar(2);  // as detail::curvature_sum_inverse
      if (!detail::is_finite(det)) return overflowed();
      if (abs(det) <= eps * f2) {
        Bi = B * (Scalar(1) / f2);  // rank 1 (parallel cylinders): pseudo-inverse
      } else {
        Bi = (tr * TanMat::Identity() - B) * (Scalar(1) / det);  // Cayley–Hamilton
        type3_status_ = Status::ok;
      }
    }
    if constexpr (Dim == 2) {
      R_w_ = -Bi;
    } else {
      R_w_.col(0) = Bi.col(1);
      R_w_.col(1) = -Bi.col(0);
    }
    R_u_ = Bi * ((Bq - Bp) / Scalar(2));
    if (!detail::all_finite(R_w_) || !detail::all_finite(R_u_)) overflowed();  // 1/‖A‖², 1/det
  }

  /// The fallback when finite curvatures overflow on the way to (K^p + K^q)⁺: zero.
  void overflowed() {
    R_w_.setZero();
    R_u_.setZero();
    type3_status_ = Status::non_finite_result;
  }

  VecT x_p_, x_q_, x_c_, n_;
  MatT K_p_, K_q_;
  TanT Tt_;                 // tangent_basis(n)ᵀ
  TanMat R_w_, R_u_;        // Type 3 on T (tangent_form_ only)
  Status type3_status_ = Status::ok;
  bool tangent_form_ = true;  // n unit to rounding: R_w, R_u hold Type 3

  friend struct detail::ContactAccess;
  template <class S, int D>
  friend Contact<S, D> swapped(const Contact<S, D>& c);
};

namespace detail {
/// The internal representation of a `Contact`, for the kernels of this library.
struct ContactAccess {
  template <class S, int D>
  static ROLLKIN_INLINE const Eigen::Matrix<S, D - 1, D>& basis_transpose(const Contact<S, D>& c) {
    return c.Tt_;
  }
  template <class S, int D>
  static ROLLKIN_INLINE bool tangent_form(const Contact<S, D>& c) {
    return c.tangent_form_;
  }
  template <class S, int D>
  static ROLLKIN_INLINE const Eigen::Matrix<S, D - 1, D - 1>& R_w(const Contact<S, D>& c) {
    return c.R_w_;
  }
  template <class S, int D>
  static ROLLKIN_INLINE const Eigen::Matrix<S, D - 1, D - 1>& R_u(const Contact<S, D>& c) {
    return c.R_u_;
  }
};
}  // namespace detail

/// @brief Validates and builds a contact (theory §1). Accepts any Eigen expressions or `Map`s.
/// @param x_p,x_q reference points of p and q
/// @param x_c contact point
/// @param n unit normal, outward from p
/// @param K_p,K_q curvature tensors (negative semidefinite for convex, theory §1)
/// @return the contact and `Status::ok`, or the finite placeholder `Contact()` and the first
/// failed check: `non_finite_input`, `zero_normal`, `non_unit_normal`, `curvature_not_tangent`,
/// `coincident_reference_points`. Every member of the returned contact is finite: a curvature
/// sum whose inverse overflows is reported by `type3_status()` (`non_finite_result`).
template <class E1, class E2, class E3, class E4, class E5, class E6>
Checked<Contact<typename E4::Scalar, E4::RowsAtCompileTime>> make_contact(
    const Eigen::MatrixBase<E1>& x_p, const Eigen::MatrixBase<E2>& x_q,
    const Eigen::MatrixBase<E3>& x_c, const Eigen::MatrixBase<E4>& n,
    const Eigen::MatrixBase<E5>& K_p, const Eigen::MatrixBase<E6>& K_q) {
  using Scalar = typename E4::Scalar;
  constexpr int Dim = E4::RowsAtCompileTime;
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
  return Contact<S, D>(c.x_q_, c.x_p_, c.x_c_, Vec<S, D>(-c.n_), c.K_q_, c.K_p_);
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
    const Vec<S, 3> pl = l - c.n() * c.n().dot(l);  // P l
    const S pl2 = pl.squaredNorm();
    const S tol = S(Tolerance<S>::parallel());
    if (pl2 <= tol * tol * l.squaredNorm())  // tangent_basis(n), which the contact holds
      return TangentBasis<S, 3>{detail::ContactAccess::basis_transpose(c).transpose()};
    TangentBasis<S, 3> b;
    b.matrix.col(0) = pl / sqrt(pl2);
    b.matrix.col(1) = c.n().cross(Vec<S, 3>(b.matrix.col(0)));
    return b;
  }
}

ROLLKIN_END_NAMESPACE

#pragma once
/// @file tangent_basis.hpp
/// @brief Orthonormal bases of the tangent plane of a unit normal (theory §6.1): the robust
/// `tangent_basis(n)` that `Contact` and `decompose` use, and `make_tangent_basis(n, t1)` for a
/// basis of your own.

#include <Eigen/Core>
#include <initializer_list>

#include "config.hpp"
#include "detail/checks.hpp"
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
    // would force the vectors through memory.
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
template <class E1, class E2>
Checked<TangentBasis<typename E1::Scalar, E1::RowsAtCompileTime>> make_tangent_basis(
    const Eigen::MatrixBase<E1>& n_in, const Eigen::MatrixBase<E2>& t1_in) {
  using Scalar = typename E1::Scalar;
  constexpr int Dim = E1::RowsAtCompileTime;
  detail::check_dim<Dim>();
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(E2, Dim);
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

ROLLKIN_END_NAMESPACE

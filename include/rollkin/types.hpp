#pragma once
/// @file types.hpp
/// @brief Fixed-size vector aliases for `Scalar` × `Dim` and the planar/spatial cross products.
///
/// In 2D (plane x–y) a rotation is a scalar about e3, counter-clockwise positive, held in a
/// 1-vector `Rot`; `perp(a) = e3 × a = (−a2, a1)`. In 3D `Rot` is a 3-vector.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <type_traits>

#include "config.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// Number of rotational degrees of freedom of one body: 1 in 2D, 3 in 3D.
constexpr int rot_dim(int dim) { return dim == 2 ? 1 : 3; }
/// Number of motion components of a pair: 6 in 2D, 12 in 3D (theory §1, §8).
constexpr int motion_dim(int dim) { return 2 * dim + 2 * rot_dim(dim); }
/// Number of objective components (du^def, dθ^rel): 3 in 2D, 6 in 3D (theory §2).
constexpr int core_dim(int dim) { return dim + rot_dim(dim); }

template <class Scalar, int Dim>
using Vec = Eigen::Matrix<Scalar, Dim, 1>;
template <class Scalar, int Dim>
using Mat = Eigen::Matrix<Scalar, Dim, Dim>;
template <class Scalar, int Dim>
using Rot = Eigen::Matrix<Scalar, rot_dim(Dim), 1>;

namespace detail {

template <int Dim>
constexpr void check_dim() {
  static_assert(Dim == 2 || Dim == 3, "rollkin: Dim must be 2 (disks, planar curves) or 3");
}

/// The scalar of each lane of S and what its comparisons give: S itself and bool for a scalar;
/// for N contacts side by side (`DoubleLanes`, detail/lanes.hpp) double and its `LaneMask`. The
/// contact law's templates (springs.hpp) are written once for both: where the scalar code
/// branches on data it uses the forms below (`select`, `any`, `rare_exit`, `in_range`), which
/// for a scalar are the plain branch.
template <class S, class = void>
struct LaneTraits {
  using base = S;
  using mask = bool;
};
template <class S>
struct LaneTraits<S, std::void_t<typename S::LaneBase>> {
  using base = typename S::LaneBase;
  using mask = typename S::Mask;
};
template <class S>
using lane_base_t = typename LaneTraits<S>::base;
template <class S>
using lane_mask_t = typename LaneTraits<S>::mask;
template <class S>
inline constexpr bool is_lanes = !std::is_same_v<lane_base_t<S>, S>;

/// Whether c holds in any lane (a scalar: c).
ROLLKIN_INLINE bool any(bool c) { return c; }
/// `c ? a : b` (lanes: per lane, lanes.hpp).
template <class T>
ROLLKIN_INLINE T select(bool c, const T& a, const T& b) {
  return c ? a : b;
}
/// x = v in the lanes where c holds, after the caller has left where c holds in no lane
/// (`if (!any(c)) return;`): for a scalar c then holds, and x = v.
template <class M, class X, class E>
ROLLKIN_INLINE void assign_where(M c, X& x, const E& v) {
  if constexpr (std::is_same_v<M, bool>) {
    (void)c;
    x = v;
  } else {
    x = select(c, X(v), x);
  }
}
/// x set to NaN in the lanes where c holds (a scalar or an Eigen vector of lanes).
template <class M, class X>
ROLLKIN_INLINE void poison_where(M c, X& x) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<X>, X>) {
    x = select(c, X(X::Constant(std::numeric_limits<lane_base_t<typename X::Scalar>>::quiet_NaN())), x);
  } else {
    x = select(c, X(std::numeric_limits<lane_base_t<X>>::quiet_NaN()), x);
  }
}
/// A rare condition c on which the scalar code returns early with a status
/// (`if (rare_exit(c, x...)) return status;`): for a scalar, c. Lanes go on (false), with every
/// x set to NaN in the lanes where c holds: the NaN reaches the law's finite test, and the block
/// entry gives the lanes that fail it to the scalar law (springs_lanes.hpp).
template <class M, class... X>
ROLLKIN_INLINE bool rare_exit(M c, X&... x) {
  if constexpr (std::is_same_v<M, bool>) {
    ((void)x, ...);
    return c;
  } else {
    (poison_where(c, x), ...);
    return false;
  }
}
/// A series' range `if (in_range(c, x...)) { series } else { ... }`: for a scalar, c. Lanes all
/// take the series (true), with every x set to NaN in the lanes outside the range (as `rare_exit`).
template <class M, class... X>
ROLLKIN_INLINE bool in_range(M c, X&... x) {
  return !rare_exit(!c, x...);
}
/// sign(x) as −1, 0 or 1 (0 for ±0 and NaN).
template <class S>
ROLLKIN_INLINE S sign_of(S x) {
  if constexpr (is_lanes<S>) {
    return select(x > S(0), S(1), select(x < S(0), S(-1), S(0)));
  } else {
    return S((x > S(0)) - (x < S(0)));
  }
}

/// T, as a parameter type that takes no part in deduction (C++20's std::type_identity_t): the
/// scalar comes from the other arguments and a literal converts to it. Not
/// `typename Contact<S, D>::Scalar`, which instantiates the class to read its member (in every
/// TU that declares the function `extern template`, for each of the four configurations).
template <class T>
struct NonDeducedType {
  using type = T;
};
template <class T>
using NonDeduced = typename NonDeducedType<T>::type;

/// `x` is neither NaN nor infinite; works for autodiff scalars (compares values only).
template <class Scalar>
ROLLKIN_INLINE bool is_finite(const Scalar& x) {
  return (x - x) == Scalar(0);
}
/// All entries finite: x − x is 0 for finite x and NaN otherwise, so one sum decides (no branch
/// per entry).
template <class Derived>
ROLLKIN_INLINE bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  using S = typename Derived::Scalar;
  return (m - m).sum() == S(0);
}

/// vec_of's packets: g++ with Eigen's SSE2 code. Clang keeps such vectors in registers by itself
/// (with the packets its pair style was 4 % slower; docs/performance-history.md, contact-law-speed.md before the law in lanes).
#if defined(EIGEN_VECTORIZE_SSE2) && !defined(__clang__)
#define ROLLKIN_VEC_PACKETS 1
#endif
/// The vector (x, y[, z[, w]]), stored the way Eigen's SSE2 code reads it: in double its entries
/// two by two as packets built in registers (and a float 4-vector as one). g++ writes a vector
/// built entry by entry with one 8-byte store per entry, and the 16-byte packet load of Eigen's
/// next expression on it cannot be forwarded from two stores: the load waits until the stores
/// reach the cache (a store-to-load forwarding stall, docs/performance-history.md, contact-law-speed.md before the law in lanes). Only how the
/// entries are stored differs: the values are the same bits on every path; without
/// `ROLLKIN_VEC_PACKETS` (or for other scalars) the entries are stored one by one.
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 2, 1> vec_of(S x, S y) {
  Eigen::Matrix<S, 2, 1> v;
#if defined(ROLLKIN_VEC_PACKETS)
  if constexpr (std::is_same_v<S, double>) {
    _mm_storeu_pd(v.data(), _mm_set_pd(y, x));
    return v;
  }
#endif
  v(0) = x;
  v(1) = y;
  return v;
}
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 3, 1> vec_of(S x, S y, S z) {
  Eigen::Matrix<S, 3, 1> v;
#if defined(ROLLKIN_VEC_PACKETS)
  if constexpr (std::is_same_v<S, double>) {
    _mm_storeu_pd(v.data(), _mm_set_pd(y, x));
    v(2) = z;
    return v;
  }
#endif
  v(0) = x;
  v(1) = y;
  v(2) = z;
  return v;
}
template <class S>
ROLLKIN_INLINE Eigen::Matrix<S, 4, 1> vec_of(S x, S y, S z, S w) {
  Eigen::Matrix<S, 4, 1> v;
#if defined(ROLLKIN_VEC_PACKETS)
  if constexpr (std::is_same_v<S, double>) {
#if defined(EIGEN_VECTORIZE_AVX)
    _mm256_storeu_pd(v.data(), _mm256_set_pd(w, z, y, x));
#else
    _mm_storeu_pd(v.data(), _mm_set_pd(y, x));
    _mm_storeu_pd(v.data() + 2, _mm_set_pd(w, z));
#endif
    return v;
  } else if constexpr (std::is_same_v<S, float>) {
    _mm_storeu_ps(v.data(), _mm_set_ps(w, z, y, x));
    return v;
  }
#endif
  v(0) = x;
  v(1) = y;
  v(2) = z;
  v(3) = w;
  return v;
}

/// e3 × a in 2D.
template <class Scalar>
ROLLKIN_INLINE Vec<Scalar, 2> perp(const Vec<Scalar, 2>& a) {
  return vec_of<Scalar>(-a(1), a(0));
}

/// a × b in 3D, per component. This helper and the three below do the arithmetic of Eigen's
/// `cross`, `dot`, `squaredNorm` and `R * v` on fixed sizes, which a compiler does not always
/// inline into a large loop body (there the calls cost more than the products;
/// docs/performance-history.md, contact-law-speed.md before the law in lanes), and sum in the order of Eigen's SSE2 code, so that their results are
/// bitwise those of the Eigen expressions on x86-64: the entries that one packet holds (two
/// doubles; a float 3-vector is not packed) left to right, other sums as a + (b + c).
template <class Scalar>
ROLLKIN_INLINE Vec<Scalar, 3> cross3(const Vec<Scalar, 3>& a, const Vec<Scalar, 3>& b) {
  return vec_of<Scalar>(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}
/// a · b (N ≤ 3).
template <class Scalar, int N>
ROLLKIN_INLINE Scalar dot_of(const Eigen::Matrix<Scalar, N, 1>& a, const Eigen::Matrix<Scalar, N, 1>& b) {
  static_assert(N <= 3, "rollkin: dot_of is for 1- to 3-vectors");
  if constexpr (N == 1) {
    return a(0) * b(0);
  } else if constexpr (N == 2) {
    return a(0) * b(0) + a(1) * b(1);
  } else if constexpr (std::is_same_v<lane_base_t<Scalar>, double>) {
    return (a(0) * b(0) + a(1) * b(1)) + a(2) * b(2);
  } else {
    return a(0) * b(0) + (a(1) * b(1) + a(2) * b(2));
  }
}
/// |a|² (N ≤ 3 as `dot_of`; N = 4, a quaternion: (a0² + a2²) + (a1² + a3²) in double and float,
/// the packets' order, else (a0² + a1²) + (a2² + a3²)).
template <class Scalar, int N>
ROLLKIN_INLINE Scalar norm2(const Eigen::Matrix<Scalar, N, 1>& a) {
  if constexpr (N == 4) {
    if constexpr (std::is_same_v<lane_base_t<Scalar>, double> || std::is_same_v<Scalar, float>)
      return (a(0) * a(0) + a(2) * a(2)) + (a(1) * a(1) + a(3) * a(3));
    else
      return (a(0) * a(0) + a(1) * a(1)) + (a(2) * a(2) + a(3) * a(3));
  } else {
    return dot_of<Scalar, N>(a, a);
  }
}
/// R v (2×2 or 3×3; in double the first two rows of a 3×3 are one packet, left to right).
template <class Scalar, int N>
ROLLKIN_INLINE Eigen::Matrix<Scalar, N, 1> mat_apply(const Eigen::Matrix<Scalar, N, N>& R,
                                                     const Eigen::Matrix<Scalar, N, 1>& v) {
  static_assert(N == 2 || N == 3, "rollkin: mat_apply is for 2x2 and 3x3");
  if constexpr (N == 2) {
    return vec_of<Scalar>(R(0, 0) * v(0) + R(0, 1) * v(1), R(1, 0) * v(0) + R(1, 1) * v(1));
  } else if constexpr (std::is_same_v<lane_base_t<Scalar>, double>) {
    return vec_of<Scalar>((R(0, 0) * v(0) + R(0, 1) * v(1)) + R(0, 2) * v(2),
                          (R(1, 0) * v(0) + R(1, 1) * v(1)) + R(1, 2) * v(2),
                          R(2, 0) * v(0) + (R(2, 1) * v(1) + R(2, 2) * v(2)));
  } else {
    return vec_of<Scalar>(R(0, 0) * v(0) + (R(0, 1) * v(1) + R(0, 2) * v(2)),
                          R(1, 0) * v(0) + (R(1, 1) * v(1) + R(1, 2) * v(2)),
                          R(2, 0) * v(0) + (R(2, 1) * v(1) + R(2, 2) * v(2)));
  }
}

/// Rotation × vector: w × r (3D), w e3 × r = w perp(r) (2D).
template <class Scalar, int Dim>
ROLLKIN_INLINE Vec<Scalar, Dim> rot_cross(const Rot<Scalar, Dim>& w, const Vec<Scalar, Dim>& r) {
  if constexpr (Dim == 2) {
    return w(0) * perp<Scalar>(r);
  } else {
    return cross3<Scalar>(w, r);
  }
}

/// Vector × vector as a rotation-type quantity: a × b (3D), (a × b)·e3 (2D).
template <class Scalar, int Dim>
ROLLKIN_INLINE Rot<Scalar, Dim> vec_cross(const Vec<Scalar, Dim>& a, const Vec<Scalar, Dim>& b) {
  if constexpr (Dim == 2) {
    return Rot<Scalar, 2>(a(0) * b(1) - a(1) * b(0));
  } else {
    return cross3<Scalar>(a, b);
  }
}

/// Matrix of r ↦ (w ↦ r × w) acting on rotations: [r]× in 3D, the column −perp(r) in 2D
/// (r × w e3 = −w perp(r)). Used in W (theory §2).
template <class Scalar, int Dim>
Eigen::Matrix<Scalar, Dim, rot_dim(Dim)> cross_rot_matrix(const Vec<Scalar, Dim>& r) {
  Eigen::Matrix<Scalar, Dim, rot_dim(Dim)> M;
  if constexpr (Dim == 2) {
    M << r(1), -r(0);
  } else {
    M << Scalar(0), -r(2), r(1), r(2), Scalar(0), -r(0), -r(1), r(0), Scalar(0);
  }
  return M;
}

/// Matrix of w ↦ w × r on rotations (= −cross_rot_matrix(r)).
template <class Scalar, int Dim>
Eigen::Matrix<Scalar, Dim, rot_dim(Dim)> rot_cross_matrix(const Vec<Scalar, Dim>& r) {
  return -cross_rot_matrix<Scalar, Dim>(r);
}

}  // namespace detail

ROLLKIN_END_NAMESPACE

#pragma once
/// @file batch_views.hpp
/// @brief The inputs of the batched kernels (batch.hpp): `ArrayView`/`ArraySpan` (N values per
/// particle or contact with run-time strides: AoS, SoA, strided), their construction from
/// `Eigen::Map`s, `SphereBatch` (particle arrays, contact list, optional image shifts),
/// `sphere_batch` and `Execution`.

#include <Eigen/Core>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "types.hpp"

ROLLKIN_BEGIN_NAMESPACE


/// @brief A read-only view of N values per item (particle or contact): value c of item i is
/// `data[i * item_stride + c * component_stride]`. AoS: strides (N, 1); SoA: (1, count).
template <class T, int N>
struct ArrayView {
  const T* data = nullptr;
  std::ptrdiff_t item_stride = N;
  std::ptrdiff_t component_stride = 1;
  ROLLKIN_INLINE T operator()(std::ptrdiff_t c, std::ptrdiff_t i) const {
    return data[i * item_stride + c * component_stride];
  }
  explicit operator bool() const { return data != nullptr; }
};

namespace detail {
template <int N, class Derived>
ROLLKIN_INLINE void strides_of(const Eigen::DenseBase<Derived>& a, std::ptrdiff_t& item, std::ptrdiff_t& component);
}  // namespace detail

/// @brief A writable view of N values per contact, laid out as `ArrayView`; empty (data null) by
/// default. Converts from a writable `Eigen::Map` N × count (AoS `Map<Matrix<S, N, Dynamic>>`,
/// SoA `Map<Matrix<S, N, Dynamic, RowMajor>>`); a map with another row count does not compile.
template <class T, int N>
struct ArraySpan {
  T* data = nullptr;
  std::ptrdiff_t item_stride = N;
  std::ptrdiff_t component_stride = 1;

  ArraySpan() = default;
  ArraySpan(T* d, std::ptrdiff_t item, std::ptrdiff_t component)
      : data(d), item_stride(item), component_stride(component) {}
  template <class Derived, class = std::enable_if_t<std::is_base_of_v<Eigen::DenseBase<Derived>, Derived>>>
  ArraySpan(Eigen::DenseBase<Derived>& a) : data(a.derived().data()) {  // NOLINT: implicit on purpose
    detail::strides_of<N>(a, item_stride, component_stride);
  }
  template <class Derived, class = std::enable_if_t<std::is_base_of_v<Eigen::DenseBase<Derived>, Derived>>>
  ArraySpan(Eigen::DenseBase<Derived>&& a) : data(a.derived().data()) {  // NOLINT: a temporary Map
    detail::strides_of<N>(a, item_stride, component_stride);
  }

  ROLLKIN_INLINE T& operator()(std::ptrdiff_t c, std::ptrdiff_t i) const {
    return data[i * item_stride + c * component_stride];
  }
  explicit operator bool() const { return data != nullptr; }
};

/// @brief AoS view of raw memory: item i's N values at p[i*stride .. i*stride + N).
template <int N, class T>
ArrayView<T, N> aos(const T* p, std::ptrdiff_t stride = N) {
  return {p, stride, 1};
}
/// @brief SoA view of raw memory: value c of item i at p[c*count + i].
template <int N, class T>
ArrayView<T, N> soa(const T* p, std::ptrdiff_t count) {
  return {p, 1, count};
}

namespace detail {
/// The check that a batch array has the rows its measure needs. A mismatch fails to compile with
/// "In instantiation of 'RowsOfBatchArray<given, expected>'" and "the comparison reduces to
/// '(given == expected)'": e.g. <3, 12> for a 3 × N output given to a 12-value measure.
template <int Given, int Expected>
struct RowsOfBatchArray {
  static_assert(Given == Expected,
                "rollkin: a batch array must have, at compile time, as many rows as values per item "
                "(one column per particle or contact): the rows given and expected are in "
                "RowsOfBatchArray<given, expected> and in the comparison below");
  static constexpr bool ok = true;
};

/// Strides of an Eigen object with direct access seen as N × count (items are columns); for
/// N = 1, any vector (row or column).
template <int N, class Derived>
ROLLKIN_INLINE void strides_of(const Eigen::DenseBase<Derived>& a, std::ptrdiff_t& item,
                               std::ptrdiff_t& component) {
  static_assert(int(Derived::Flags) & Eigen::DirectAccessBit,
                "rollkin: batch arrays must be Eigen::Map (or other direct-access) objects");
  if constexpr (N == 1 && Derived::IsVectorAtCompileTime) {
    item = static_cast<std::ptrdiff_t>(a.derived().innerStride());
    component = 0;
  } else {
    static_assert(RowsOfBatchArray<Derived::RowsAtCompileTime, N>::ok);
    item = static_cast<std::ptrdiff_t>(a.derived().colStride());
    component = static_cast<std::ptrdiff_t>(a.derived().rowStride());
  }
}
}  // namespace detail

/// @brief An `ArrayView` of an Eigen object with direct access (a `Map`), N × count; for N = 1,
/// any vector. AoS: `Map<const Matrix<S, N, Dynamic>>`; SoA: `Map<const Matrix<S, N, Dynamic,
/// RowMajor>>`; strided maps work too.
template <int N, class Derived>
ArrayView<typename Derived::Scalar, N> array_view(const Eigen::DenseBase<Derived>& a) {
  ArrayView<typename Derived::Scalar, N> v;
  v.data = a.derived().data();
  detail::strides_of<N>(a, v.item_stride, v.component_stride);
  return v;
}
/// @brief An `ArraySpan` of a writable Eigen object with direct access, N × count (a temporary
/// `Map` is fine: the span points into your memory).
template <int N, class Derived>
ArraySpan<typename Derived::Scalar, N> array_span(Eigen::DenseBase<Derived>&& a) {
  return ArraySpan<typename Derived::Scalar, N>(std::move(a));
}
template <int N, class Derived>
ArraySpan<typename Derived::Scalar, N> array_span(Eigen::DenseBase<Derived>& a) {
  return ArraySpan<typename Derived::Scalar, N>(a);
}
template <int N, class T>
ArraySpan<T, N> array_span(const ArraySpan<T, N>& a) {
  return a;
}

/// @brief The inputs of the batched kernels: the particle arrays and the contact list, all views.
///
/// Contact k is between particle p = p(k) (normal out of it) and q = q(k). `shift_x`/`shift_v`
/// (optional, D per contact) are added to x[q] and v[q]: periodic images (x_q = x[q] + cell·image,
/// v_q = v[q] + ċell·image). Velocities in, rates out; increments in, increments out.
template <class S, int D, class I>
struct SphereBatch {
  ArrayView<S, D> x, v;               ///< centres and velocities (or increments), D per particle
  ArrayView<S, rot_dim(D)> omega;     ///< spins (or rotation increments); 2D: the z component
  ArrayView<S, 1> radius;             ///< radii
  ArrayView<I, 1> p, q;               ///< contact list
  std::ptrdiff_t count = 0;           ///< number of contacts
  ArrayView<S, D> shift_x{}, shift_v{};  ///< optional image shifts of q (data == nullptr: none)

  /// The same batch with image shifts of q (D per contact).
  template <class E1, class E2>
  SphereBatch with_shifts(const Eigen::DenseBase<E1>& dx, const Eigen::DenseBase<E2>& dv) const {
    SphereBatch b = *this;
    b.shift_x = array_view<D>(dx);
    b.shift_v = array_view<D>(dv);
    return b;
  }
  SphereBatch with_shifts(const ArrayView<S, D>& dx, const ArrayView<S, D>& dv) const {
    SphereBatch b = *this;
    b.shift_x = dx;
    b.shift_v = dv;
    return b;
  }
};

/// @brief A `SphereBatch` from `Eigen::Map`s (or `ArrayView`s): x, v are D × N, ω R × N
/// (R = 1 in 2D: a vector or a 1 × N strided map of ω_z), radius, p and q vectors.
template <class XD, class VD, class WD, class RD, class PD, class QD>
SphereBatch<typename XD::Scalar, XD::RowsAtCompileTime, typename PD::Scalar> sphere_batch(
    const Eigen::DenseBase<XD>& x, const Eigen::DenseBase<VD>& v, const Eigen::DenseBase<WD>& omega,
    const Eigen::DenseBase<RD>& radius, const Eigen::DenseBase<PD>& p, const Eigen::DenseBase<QD>& q) {
  using S = typename XD::Scalar;
  constexpr int D = XD::RowsAtCompileTime;
  detail::check_dim<D>();
  static_assert(std::is_same_v<S, typename VD::Scalar> && std::is_same_v<S, typename WD::Scalar> &&
                    std::is_same_v<S, typename RD::Scalar>,
                "rollkin: x, v, omega and radius must share the scalar type");
  static_assert(std::is_integral_v<typename PD::Scalar> && std::is_same_v<typename PD::Scalar, typename QD::Scalar>,
                "rollkin: the contact list p, q must be integer vectors of one type");
  ROLLKIN_ASSERT(p.size() == q.size(), "rollkin::sphere_batch: p and q differ in length");
  SphereBatch<S, D, typename PD::Scalar> b;
  b.x = array_view<D>(x);
  b.v = array_view<D>(v);
  b.omega = array_view<rot_dim(D)>(omega);
  b.radius = array_view<1>(radius);
  b.p = array_view<1>(p);
  b.q = array_view<1>(q);
  b.count = static_cast<std::ptrdiff_t>(p.size());
  return b;
}

/// @brief The vector path of the batched kernels (detail/batch_simd.hpp). `automatic`: the
/// environment variable ROLLKIN_SIMD (generic, avx2, avx512; read once) if set, else the widest
/// path the CPU has. `generic`: the code the TU was compiled for (bitwise the per-contact path).
/// `avx2` (AVX2 + FMA) and `avx512` (AVX-512 F/DQ/VL/BW): the same kernels compiled for that unit
/// on x86-64 with GCC or Clang; a path the CPU (or compiler) lacks runs the widest one below it
/// (`batch::simd_path` says which). They agree with `generic` to the bound of docs/api.md (FMA
/// contraction rounds differently), and each is bitwise reproducible.
enum class SimdPath { automatic, generic, avx2, avx512 };

/// @brief How a batched kernel runs. `threads`: 1 (default) serial; 0 OpenMP's default; n > 1 that
/// many OpenMP threads. Without OpenMP (no -fopenmp) every value runs serially. The results do not
/// depend on it (contacts are independent). `simd`: the vector path (`SimdPath`).
struct Execution {
  int threads = 1;
  SimdPath simd = SimdPath::automatic;
};

/// Contacts per block of the batched kernels (gathered into local arrays, computed vectorised).
inline constexpr std::ptrdiff_t kBatchBlock = 64;

ROLLKIN_END_NAMESPACE

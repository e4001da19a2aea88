#pragma once
/// @file config.hpp
/// @brief Namespace macros, debug assertions and the per-Scalar tolerances used by the checks.

#include <Eigen/Core>
#include <cassert>
#include <cmath>
#include <type_traits>

/// Opens the versioned public namespace (`rollkin::v0`, inline), as fmt and nlohmann/json do.
#define ROLLKIN_BEGIN_NAMESPACE \
  namespace rollkin {           \
  inline namespace v0 {
#define ROLLKIN_END_NAMESPACE \
  }                           \
  }

/// Debug-build check of a precondition of the unchecked fast paths. Define ROLLKIN_NO_ASSERT
/// (or NDEBUG) to compile it away. Checked entry points (`make_contact`, `make_motion`, every
/// function returning `Checked<T>`) report bad input through a `Status` in every build.
#if defined(ROLLKIN_NO_ASSERT) || defined(NDEBUG)
#define ROLLKIN_ASSERT(cond, msg) ((void)0)
#else
#define ROLLKIN_ASSERT(cond, msg) assert((cond) && (msg))
#endif

/// Forces inlining of the small per-contact helpers (GCC otherwise declines them on its
/// size heuristics; measured in docs/performance-history.md).
#define ROLLKIN_INLINE EIGEN_ALWAYS_INLINE

ROLLKIN_BEGIN_NAMESPACE

/// @brief Tolerances of the input checks, chosen per scalar type from its machine epsilon.
///
/// All are relative (dimensionless), so the library is unit-agnostic:
/// - `unit()`: allowed |‖n‖ − 1| of a unit normal or direction (√ε: 1.5e-8 double, 3.5e-4 float);
/// - `tangent()`: allowed ‖K n‖ and ‖K − Kᵀ‖ relative to ‖K‖ (√ε);
/// - `singular()`: a curvature sum whose tangent block has |det| ≤ singular()·‖A‖²
///   (or ‖A‖ ≤ singular()·(‖K^p‖ + ‖K^q‖)) is reported singular (1000 ε: 2.2e-13 double);
/// - `parallel()`: a Type 2 direction with ℓ^{⊥t} ≤ parallel()·ℓ is reported parallel (√ε);
/// - `coincident()`: reference points with ℓ ≤ coincident()·(‖r^p‖ + ‖r^q‖) are coincident.
template <class Scalar>
struct Tolerance {
  /// The plain floating-point type behind Scalar (double for an autodiff scalar on double).
  using Real = std::decay_t<decltype(Eigen::NumTraits<Scalar>::epsilon())>;
  static Real epsilon() { return Eigen::NumTraits<Scalar>::epsilon(); }
  static Real unit() {
    using std::sqrt;
    return sqrt(epsilon());
  }
  static Real tangent() { return unit(); }
  static Real singular() { return Real(1000) * epsilon(); }
  static Real parallel() { return unit(); }
  static Real coincident() { return Real(100) * epsilon(); }
};

ROLLKIN_END_NAMESPACE

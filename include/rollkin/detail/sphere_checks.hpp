#pragma once
/// @file detail/sphere_checks.hpp
/// @brief Internal (`detail`): the checks of the spheres/disks path (theory §9 policy): the quick
/// finiteness of a result and the status it then gets, the finiteness of a sphere geometry, and
/// the input checks of `make_sphere_contact`. Used by spheres.hpp and the batched kernels.

#include <cmath>
#include <cstddef>

#include "../config.hpp"
#include "../motion.hpp"
#include "sphere_kernels.hpp"
#include "../status.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {

/// Quick finiteness of n values: their sum is finite if every value is (an overflow of the sum
/// of finite values makes it report non-finite: callers then check exactly, `all_finite_exact`).
template <class S>
ROLLKIN_INLINE bool sum_finite(const S* a, int count) {
  S s = a[0];
  for (int i = 1; i < count; ++i) s += a[i];
  return (s - s) == S(0);
}
template <class S>
inline bool all_finite_exact(const S* a, int count) {
  for (int i = 0; i < count; ++i)
    if (!((a[i] - a[i]) == S(0))) return false;
  return true;
}

/// The status of a result that failed `sum_finite`: non_finite_input (the motion), non_finite_result
/// (an overflow), or ok (only the quick sum overflowed).
template <class S, int D>
inline Status result_status(const PairMotion<S, D>& m, const S* out, int count) {
  if (!m.finite()) return Status::non_finite_input;
  if (!all_finite_exact(out, count)) return Status::non_finite_result;
  return Status::ok;
}

/// Finite members (the check of `make_sphere_contact`).
template <class S, int D>
ROLLKIN_INLINE bool geometry_finite(const SphereGeometry<S, D>& g) {
  S s = g.ell + g.reff + g.coupling;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i)
    s += g.x_p[i] + g.x_q[i] + g.n[i] + g.r_p[i] + g.r_q[i];
  if ((s - s) == S(0)) return true;
  S a[static_cast<std::size_t>(5 * D + 3)];
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) {
    a[i] = g.x_p[i];
    a[D + i] = g.x_q[i];
    a[2 * D + i] = g.n[i];
    a[3 * D + i] = g.r_p[i];
    a[4 * D + i] = g.r_q[i];
  }
  a[5 * D] = g.ell;
  a[5 * D + 1] = g.reff;
  a[5 * D + 2] = g.coupling;
  return all_finite_exact(a, 5 * D + 3);
}

/// The status `make_sphere_contact` gives for these inputs, before building (theory §9 policy).
template <class S, int D>
ROLLKIN_INLINE Status sphere_input_status(const Arr<S, D>& x_p, const Arr<S, D>& x_q, S rho_p, S rho_q,
                                          const Arr<S, D>* x_c) {
  using std::sqrt;
  S s = rho_p + rho_q;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) s += (x_p[i] - x_p[i]) + (x_q[i] - x_q[i]);
  if (x_c)
    for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) s += (*x_c)[i] - (*x_c)[i];
  if (!((s - s) == S(0))) return Status::non_finite_input;
  if (!(rho_p > S(0)) || !(rho_q > S(0))) return Status::invalid_size;
  Arr<S, D> l;
  for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) l[i] = x_q[i] - x_p[i];
  if (!(sqrt(dot<S, D>(l, l)) > S(Tolerance<S>::coincident()) * (rho_p + rho_q)))
    return Status::coincident_reference_points;
  return Status::ok;
}

}  // namespace detail

ROLLKIN_END_NAMESPACE

#pragma once
// Small helpers of the objectivity-type tests, written independently of the library's own
// (rollkin::superpose_rigid, detail::rot_cross): rotation action, seeded random unit vectors,
// rotations and pair motions. Anonymous namespace: internal linkage in each test TU.
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include <cmath>

namespace {

/// w × x for a rotation w (2D: scalar about e3, w e3 × x = w (−x1, x0)).
template <class S, int D>
rollkin::Vec<S, D> rot_x(const rollkin::Rot<S, D>& w, const rollkin::Vec<S, D>& x) {
  if constexpr (D == 2) {
    return rollkin::Vec<S, D>(-w(0) * x(1), w(0) * x(0));
  } else {
    return w.cross(x);
  }
}

/// Seeded random unit vector (rejecting near-zero draws).
template <class S, int D>
rollkin::Vec<S, D> random_unit(rollkin::check::Random& rng) {
  using V = rollkin::Vec<S, D>;
  V v = rng.template vector<V>();
  while (v.squaredNorm() < S(0.04)) v = rng.template vector<V>();
  return v / std::sqrt(v.squaredNorm());
}

/// Seeded random rotation matrix (2D: angle in [0, 3); 3D: normalised random quaternion).
template <class S, int D>
rollkin::Mat<S, D> random_rotation(rollkin::check::Random& rng) {
  if constexpr (D == 2) {
    const S a = S(3.0 * rng.uniform());
    rollkin::Mat<S, D> R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return R;
  } else {
    using Q = Eigen::Matrix<S, 4, 1>;
    Q q = rng.template vector<Q>();
    while (q.squaredNorm() < S(0.04)) q = rng.template vector<Q>();
    return Eigen::Quaternion<S>(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  }
}

/// Seeded random pair motion (all twelve components).
template <class S, int D>
rollkin::PairMotion<S, D> random_motion(rollkin::check::Random& rng) {
  using V = rollkin::Vec<S, D>;
  using R = rollkin::Rot<S, D>;
  return rollkin::PairMotion<S, D>{rng.template vector<V>(), rng.template vector<V>(),
                                   rng.template vector<R>(), rng.template vector<R>()};
}

}  // namespace

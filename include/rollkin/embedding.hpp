#pragma once
/// @file embedding.hpp
/// @brief The z-embedding of a planar (2D) contact and motion into 3D (theory §8): x → (x, 0),
/// K → K ⊕ 0, dθ → dθ e3. Every 2D measure equals the 3D one of the embedding; the embedded
/// K^p + K^q is singular out of plane, so 3D Type 3 reports `singular_curvature_sum` and its
/// pseudo-inverse fallback is the exact in-plane value.

#include "contact.hpp"
#include "motion.hpp"

ROLLKIN_BEGIN_NAMESPACE

namespace detail {
template <class S>
Vec<S, 3> embed_vec(const Vec<S, 2>& a) {
  return Vec<S, 3>(a(0), a(1), S(0));
}
template <class S>
Mat<S, 3> embed_mat(const Mat<S, 2>& K) {
  Mat<S, 3> E = Mat<S, 3>::Zero();
  E.template topLeftCorner<2, 2>() = K;
  return E;
}
}  // namespace detail

/// @brief The 3D contact of a 2D one (z = 0).
template <class S>
Contact<S, 3> embed(const Contact<S, 2>& c) {
  using detail::embed_mat;
  using detail::embed_vec;
  return Contact<S, 3>::unchecked(embed_vec(c.x_p()), embed_vec(c.x_q()), embed_vec(c.x_c()),
                                  embed_vec(c.n()), embed_mat(c.K_p()), embed_mat(c.K_q()));
}

/// @brief The 3D motion of a 2D one: rotations about e3.
template <class S>
PairMotion<S, 3> embed(const PairMotion<S, 2>& m) {
  return PairMotion<S, 3>{detail::embed_vec(m.du_p), detail::embed_vec(m.du_q),
                          Vec<S, 3>(S(0), S(0), m.dth_p(0)), Vec<S, 3>(S(0), S(0), m.dth_q(0))};
}

ROLLKIN_END_NAMESPACE

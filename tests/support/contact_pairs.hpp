#pragma once
// Seeded test contacts built through the public API (theory §1): two spheres/disks touching
// along a normal, and two random ellipsoids/ellipses touching at a random point. Shared by
// the objectivity, reference-point and Type 2 tests. Anonymous namespace: internal linkage.
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "catch.hpp"
#include "independent_helpers.hpp"

namespace {

/// Spheres/disks touching: p of radius rp centred at x0, q of radius rq on the far side of the
/// unit normal n (K = −P/ρ: a negative ρ is a cup); the reference points are the centres moved
/// by ecc_p, ecc_q (material points).
template <class S, int D>
rollkin::Contact<S, D> sphere_pair(const rollkin::Vec<S, D>& x0, const rollkin::Vec<S, D>& n, S rp, S rq,
                                   const rollkin::Vec<S, D>& ecc_p = rollkin::Vec<S, D>::Zero(),
                                   const rollkin::Vec<S, D>& ecc_q = rollkin::Vec<S, D>::Zero()) {
  using V = rollkin::Vec<S, D>;
  using M = rollkin::Mat<S, D>;
  const M P = M::Identity() - n * n.transpose();
  const V xc = x0 + rp * n;
  const V xq = xc + rq * n;
  const auto c = rollkin::make_contact(V(x0 + ecc_p), V(xq + ecc_q), xc, n, M(-P / rp), M(-P / rq));
  REQUIRE(c.ok());
  return c.value();
}

/// Two ellipsoids (ellipses in 2D) of random semi-axes in [0.5, 0.5 + 2 spread] and random
/// orientations touching at a random x_c with a random normal n (through
/// rollkin::ellipsoid_at_normal); the reference points at the centroids.
template <class S, int D>
rollkin::Contact<S, D> ellipsoid_pair(rollkin::check::Random& rng, S spread = S(0.75)) {
  using V = rollkin::Vec<S, D>;
  const V n = random_unit<S, D>(rng);
  const V Ap = (V::Constant(S(0.5) + spread) + spread * rng.template vector<V>()).eval();
  const V Aq = (V::Constant(S(0.5) + spread) + spread * rng.template vector<V>()).eval();
  const auto sp = rollkin::ellipsoid_at_normal(Ap, random_rotation<S, D>(rng), n);
  const auto sq = rollkin::ellipsoid_at_normal(Aq, random_rotation<S, D>(rng), V(-n));
  REQUIRE(sp.ok());
  REQUIRE(sq.ok());
  const V xc = rng.template vector<V>();
  const auto c = rollkin::make_contact(V(xc - sp.value().point), V(xc - sq.value().point), xc, n, sp.value().K,
                                       sq.value().K);
  REQUIRE(c.ok());
  return c.value();
}

}  // namespace

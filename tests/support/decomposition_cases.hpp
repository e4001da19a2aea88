#pragma once
// The option and basis cases shared by the decomposition and matrix tests (test_decomposition,
// test_matrices): every rolling x rigid coordinate choice and three tangent bases. Includes
// random_geometry.hpp and, like it, leaves its anonymous namespace open for the TU's helpers.
#include <cmath>
#include <vector>

#include "support/random_geometry.hpp"

constexpr rk::RollingCoordinates kRolling[] = {rk::RollingCoordinates::type3,
                                               rk::RollingCoordinates::type1};
constexpr rk::RigidCoordinates kRigid[] = {rk::RigidCoordinates::contact_mean,
                                           rk::RigidCoordinates::branch};

/// The tangent bases used: robust and geometric (theory §6.1), and the robust one rotated at
/// random.
template <class S, int D>
std::vector<rk::TangentBasis<S, D>> bases(Rng& g, const rk::Contact<S, D>& c) {
  std::vector<rk::TangentBasis<S, D>> out{rk::tangent_basis(c.n()), rk::geometric_tangent_basis(c)};
  rk::TangentBasis<S, D> b = rk::tangent_basis(c.n());
  if constexpr (D == 3) {
    const double a = 3 * g.uniform();
    const V<S, 3> t1 = S(std::cos(a)) * b.t1() + S(std::sin(a)) * b.t2();
    b.matrix.col(0) = t1;
    b.matrix.col(1) = c.n().cross(t1);
  } else {
    (void)g;
    b.matrix = -b.matrix;  // the other orientation of the 2D tangent
  }
  out.push_back(b);
  return out;
}

#pragma once
// The matrix tests of matrices.hpp (theory §2, §5, §6) shared by test_matrices.cpp and
// test_matrix_identities_{float,double}.cpp: numerical rank by SVD, and the identities
// B m = (du^def, dθ^rel), B W = 0, rank B, ker B = range W, W a = rigid_pair_motion, P W = I,
// P_C written out, T m = decompose, T T⁻¹ = T⁻¹ T = I, rank T and T = [G B; P], as one test body
// (one TU per scalar type: these 12×12 identities are costly to compile). Includes
// decomposition_cases.hpp and, like it, leaves its anonymous namespace open.
#include <Eigen/LU>
#include <Eigen/SVD>

#include "support/decomposition_cases.hpp"

/// Numerical rank by SVD: singular values above `rel`·σ_max.
template <class Mat>
Eigen::Index svd_rank(const Mat& A, double rel) {
  const Eigen::MatrixXd Ad = A.template cast<double>();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ad);
  const auto& s = svd.singularValues();
  Eigen::Index r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > rel * s(0)) ++r;
  return r;
}
template <class S>
double rank_threshold() {
  return std::sqrt(static_cast<double>(Eigen::NumTraits<S>::epsilon()));  // 3.4e-4 / 1.5e-8
}

/// Every identity between B, W, P, G, T and T⁻¹ on random geometries, bases and options.
template <class S, int D>
void check_matrix_identities() {
  constexpr int N = rk::motion_dim(D), C = rk::core_dim(D);
  Rng g(0xdec2u + static_cast<unsigned>(D));
  const double rtol = 100 * tol<S>();
  for (int k = 0; k < 16; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const auto B = rk::core_matrix(c);
    const auto W = rk::rigid_basis_matrix(c);
    // B m = (du^def, dθ^rel), with du^def from the raw eq. (1) written here
    Eigen::Matrix<double, C, 1> core;
    core << ref_def(ref(c), ref(m)), Rd<D>((ref(m).dtq - ref(m).dtp));
    H4_CHECK_NEAR(B * m.vector(), core, rtol, rtol);
    // W [dw; dΩ] is the rigid pair motion: deformation 0, rotations equal
    H4_CHECK_NEAR(B * W, (Eigen::Matrix<S, C, C>::Zero()).eval(), rtol, rtol);
    CHECK(svd_rank(B, rank_threshold<S>()) == C);
    CHECK(svd_rank(W, rank_threshold<S>()) == C);
    // ker B = range W: the kernel of B (dimension N − C) lies in range W (rank [W ker] = C)
    Eigen::FullPivLU<Eigen::MatrixXd> lu(B.template cast<double>());
    const Eigen::MatrixXd ker = lu.kernel();
    CHECK(ker.cols() == N - C);
    Eigen::MatrixXd WK(N, W.cols() + ker.cols());
    WK << W.template cast<double>(), ker;
    CHECK(svd_rank(WK, 1e-10) == C);
    // the rigid pair motion of rk::rigid_pair_motion is W [dw_c; dΩ]
    rk::RigidMotion<S, D> rm{random_unit<D>(g).template cast<S>(), Rt<S, D>::Constant(S(0.3))};
    Eigen::Matrix<S, C, 1> a;
    a << rm.dw_c, rm.dOmega;
    H4_CHECK_NEAR(rk::rigid_pair_motion(c, rm).vector(), (W * a).eval(), rtol, rtol);
    for (const auto rigid : kRigid) {
      const auto P = rk::rigid_projector(c, rigid);
      H4_CHECK_NEAR(P * W, (Eigen::Matrix<S, C, C>::Identity()).eval(), rtol, rtol);  // P W = I
      // projector agrees with rigid_coordinates
      const auto r = rk::rigid_coordinates(c, m, rigid);
      Eigen::Matrix<S, C, 1> rv;
      rv << r.dw_c, r.dOmega;
      H4_CHECK_NEAR(P * m.vector(), rv, rtol, rtol);
      // P_C of theory §5 written out: [½I ½I −½[r^p]× −½[r^q]× ; 0 0 ½I ½I]
      if (rigid == rk::RigidCoordinates::contact_mean) {
        Eigen::Matrix<double, C, N> PC = Eigen::Matrix<double, C, N>::Zero();
        const auto rc = ref(c);
        for (int j = 0; j < N; ++j) {
          Eigen::Matrix<double, N, 1> e = Eigen::Matrix<double, N, 1>::Unit(j);
          const RefMotion<D> u{e.template segment<D>(0), e.template segment<D>(D),
                               e.template segment<rk::rot_dim(D)>(2 * D),
                               e.template segment<rk::rot_dim(D)>(2 * D + rk::rot_dim(D))};
          PC.col(j) << 0.5 * (u.dup + rxv(u.dtp, rc.rp()) + u.duq + rxv(u.dtq, rc.rq())),
              0.5 * (u.dtp + u.dtq);
        }
        H4_CHECK_NEAR(P, PC, rtol, rtol);
      }
    }
    for (const auto& b : bases(g, c)) {
      for (const auto rolling : kRolling) {
        for (const auto rigid : kRigid) {
          CAPTURE(static_cast<int>(rolling), static_cast<int>(rigid));
          const rk::DecompositionOptions opt{rolling, rigid};
          const auto T = rk::decomposition_matrix(c, b, opt);
          const auto Ti = rk::reconstruction_matrix(c, b, opt);
          REQUIRE(T.ok());
          REQUIRE(Ti.ok());
          const auto y = rk::decompose(c, m, b, opt).value().y;
          H4_CHECK_NEAR(y, (T.value() * m.vector()).eval(), rtol, rtol);
          using I = Eigen::Matrix<S, N, N>;
          H4_CHECK_NEAR(Ti.value() * T.value(), I::Identity().eval(), rtol, rtol);
          H4_CHECK_NEAR(T.value() * Ti.value(), I::Identity().eval(), rtol, rtol);
          CHECK(svd_rank(T.value(), rank_threshold<S>()) == N);
          // T = [G B ; P]
          const auto G = rk::objective_coordinate_matrix(c, b, rolling).value();
          H4_CHECK_NEAR(T.value().template topRows<C>(), (G * B).eval(), rtol, rtol);
          H4_CHECK_NEAR(T.value().template bottomRows<C>(), rk::rigid_projector(c, rigid), rtol,
                        rtol);
        }
      }
    }
  }
}

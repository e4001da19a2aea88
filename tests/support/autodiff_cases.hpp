#pragma once
// The autodiff property tests (theory §3, §6): rollkin instantiated with Eigen::AutoDiffScalar
// whose derivatives are taken with respect to the 12 (3D) or 6 (2D) motion components, the
// helpers and the two test bodies, run by unit/test_autodiff_{modes,rows}_{float,double}.cpp
// (one TU per scalar type: the autodiff instantiations are the heaviest of the suite).
// Includes random_geometry.hpp and, like it, leaves its anonymous namespace open.
#include <unsupported/Eigen/AutoDiff>

#include "support/random_geometry.hpp"

template <class S, int D>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<S, rk::motion_dim(D), 1>>;

/// The contact with AD scalars (zero derivatives).
template <class S, int D>
rk::Contact<AD<S, D>, D> to_ad(const rk::Contact<S, D>& c) {
  using A = AD<S, D>;
  return rk::make_contact(c.x_p().template cast<A>(), c.x_q().template cast<A>(),
                          c.x_c().template cast<A>(), c.n().template cast<A>(),
                          c.K_p().template cast<A>(), c.K_q().template cast<A>())
      .value();
}
/// The motion as AD variables: component i has derivative e_i.
template <class S, int D>
rk::PairMotion<AD<S, D>, D> to_ad(const rk::PairMotion<S, D>& m) {
  constexpr int N = rk::motion_dim(D);
  using A = AD<S, D>;
  const Eigen::Matrix<S, N, 1> v = m.vector();
  Eigen::Matrix<A, N, 1> va;
  for (int i = 0; i < N; ++i) va(i) = A(v(i), N, i);
  return rk::PairMotion<A, D>::from_vector(va);
}
template <class S, int D>
rk::TangentBasis<AD<S, D>, D> to_ad(const rk::TangentBasis<S, D>& b) {
  rk::TangentBasis<AD<S, D>, D> r;
  r.matrix = b.matrix.template cast<AD<S, D>>();
  return r;
}
/// Jacobian of an AD vector (rows = entries).
template <class Derived>
Eigen::MatrixXd jacobian(const Eigen::MatrixBase<Derived>& y) {
  const Eigen::Index N = y(0).derivatives().size();
  Eigen::MatrixXd J(y.size(), N);
  for (Eigen::Index i = 0; i < y.size(); ++i)
    for (Eigen::Index j = 0; j < N; ++j) J(i, j) = static_cast<double>(y(i).derivatives()(j));
  return J;
}
template <class A>
Eigen::RowVectorXd gradient(const A& x) {
  return x.derivatives().template cast<double>().transpose();
}

/// [a]× (3D), and the 2D analogues used in B: the column of w ↦ w perp(r) is perp(r).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d M;
  M << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return M;
}
/// B of theory §2 written out (3D: [−I I [r^p]× −[r^q]×; 0 0 −I I]; 2D with w × r = w perp(r)).
template <int D>
Eigen::Matrix<double, rk::core_dim(D), rk::motion_dim(D)> ref_B(const RefContact<D>& c) {
  constexpr int C = rk::core_dim(D), N = rk::motion_dim(D), R = rk::rot_dim(D);
  Eigen::Matrix<double, C, N> B = Eigen::Matrix<double, C, N>::Zero();
  B.template block<D, D>(0, 0) = -Md<D>::Identity();
  B.template block<D, D>(0, D) = Md<D>::Identity();
  if constexpr (D == 3) {
    B.template block<3, 3>(0, 6) = skew(c.rp());  // −dθ^p × r^p = r^p × dθ^p
    B.template block<3, 3>(0, 9) = -skew(c.rq());
  } else {
    B.template block<2, 1>(0, 4) = -perp2(c.rp());
    B.template block<2, 1>(0, 5) = perp2(c.rq());
  }
  B.template block<R, R>(D, 2 * D) = -Eigen::Matrix<double, R, R>::Identity();
  B.template block<R, R>(D, 2 * D + R) = Eigen::Matrix<double, R, R>::Identity();
  return B;
}

/// d(modes)/dm equals the decomposition matrix T computed in plain floating point (theory §6),
/// the values are those of the plain decomposition, and the autodiff reconstruction inverts it.
template <class S, int D>
void check_autodiff_modes() {
  Rng g(0xad01u + static_cast<unsigned>(D));
  const double rtol = 100 * tol<S>();
  for (int k = 0; k < 12; ++k) {
    CAPTURE(k);
    const auto c =
        random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, k % 3 ? 0.4 : 0.0);
    const auto m = random_motion<S, D>(g);
    const auto ca = to_ad(c);
    const auto ma = to_ad(m);
    const rk::TangentBasis<S, D> bases[] = {rk::tangent_basis(c.n()),
                                            rk::geometric_tangent_basis(c)};
    for (const auto& b : bases) {
      for (const auto rolling : {rk::RollingCoordinates::type3, rk::RollingCoordinates::type1}) {
        for (const auto rigid :
             {rk::RigidCoordinates::contact_mean, rk::RigidCoordinates::branch}) {
          CAPTURE(static_cast<int>(rolling), static_cast<int>(rigid));
          const rk::DecompositionOptions opt{rolling, rigid};
          const auto ya = rk::decompose(ca, ma, to_ad(b), opt);
          REQUIRE(ya.ok());
          const Eigen::MatrixXd J = jacobian(ya.value().y);
          const auto T = rk::decomposition_matrix(c, b, opt).value();
          H4_CHECK_NEAR(J, Eigen::MatrixXd(T.template cast<double>()), rtol, rtol);
          // values are those of the plain-scalar decomposition
          Eigen::VectorXd yv(ya.value().y.size());
          for (Eigen::Index i = 0; i < yv.size(); ++i)
            yv(i) = static_cast<double>(ya.value().y(i).value());
          H4_CHECK_NEAR(yv, rk::decompose(c, m, b, opt).value().y, rtol, rtol);
          // and the AD reconstruction inverts it: d(reconstruct)/dy · T = I  via the chain rule
          const auto back = rk::reconstruct(ca, ya.value()).value();
          H4_CHECK_NEAR(
              jacobian(back.vector()),
              Eigen::MatrixXd(Eigen::MatrixXd::Identity(rk::motion_dim(D), rk::motion_dim(D))),
              rtol, rtol);
        }
      }
    }
  }
}

/// The derivatives of n·du^def, twist, Type 1, Type 3 and Type 2 equal their row forms
/// (theory §3.1–§3.7) written out here, and the raw and reduced Type 2 rows agree.
template <class S, int D>
void check_autodiff_rows() {
  constexpr int N = rk::motion_dim(D);
  Rng g(0xad02u + static_cast<unsigned>(D));
  const double rtol = 100 * tol<S>();
  for (int k = 0; k < 20; ++k) {
    CAPTURE(k);
    const auto c = random_contact<S, D>(g, k % 2 ? Shape::ellipsoids : Shape::spheres, 0.4);
    const auto m = random_motion<S, D>(g);
    const auto ca = to_ad(c);
    const auto ma = to_ad(m);
    const auto rc = ref(c);
    const Vd<D> n = rc.n, rp = rc.rp(), rq = rc.rq(), l = rc.l();
    const auto B = ref_B<D>(rc);
    // n·du^def = [−nᵀ, nᵀ, nᵀ[r^p]×, −nᵀ[r^q]×] m
    Eigen::Matrix<double, 1, N> row_n = Eigen::Matrix<double, 1, N>::Zero();
    row_n.template segment<D>(0) = -n.transpose();
    row_n.template segment<D>(D) = n.transpose();
    if constexpr (D == 3) {
      row_n.template segment<3>(6) = n.transpose() * skew(rp);
      row_n.template segment<3>(9) = -n.transpose() * skew(rq);
    } else {
      row_n(4) = -n.dot(perp2(rp));
      row_n(5) = n.dot(perp2(rq));
    }
    H4_CHECK_NEAR(gradient(rk::normal_deformation(ca, ma)), row_n, rtol, rtol);
    H4_CHECK_NEAR(row_n, Eigen::Matrix<double, 1, N>(n.transpose() * B.template topRows<D>()),
                  1e-12, 1e-12);
    if constexpr (D == 3) {
      // twist = [0, 0, −nᵀ, nᵀ] m
      Eigen::Matrix<double, 1, 12> row_tw = Eigen::Matrix<double, 1, 12>::Zero();
      row_tw.segment<3>(6) = -n.transpose();
      row_tw.segment<3>(9) = n.transpose();
      H4_CHECK_NEAR(gradient(rk::twist(ca, ma)), row_tw, rtol, rtol);
      // Type 1: [0, 0, −P, P] m
      Eigen::Matrix<double, 3, 12> T1 = Eigen::Matrix<double, 3, 12>::Zero();
      T1.block<3, 3>(0, 6) = -rc.P();
      T1.block<3, 3>(0, 9) = rc.P();
      H4_CHECK_NEAR(jacobian(rk::rolling_type1(ca, ma)), Eigen::MatrixXd(T1), rtol, rtol);
    }
    // Type 3 row form [−½A⁺(K^p−K^q)P, A⁺[n]×]·B (3D); 2D with w × n = w perp(n)
    {
      const Md<D> Ai = ref_Ainv(rc);
      Eigen::Matrix<double, D, rk::core_dim(D)> G3;
      G3.template leftCols<D>() = -0.5 * Ai * (rc.Kp - rc.Kq) * rc.P();
      if constexpr (D == 3) {
        G3.template rightCols<3>() = Ai * skew(n);
      } else {
        G3.template rightCols<1>() = -Ai * perp2(n);  // −A⁺ (w perp(n)) per unit w
      }
      const auto u3 = rk::rolling_type3(ca, ma);
      REQUIRE(u3.ok());
      H4_CHECK_NEAR(jacobian(u3.value()), Eigen::MatrixXd(G3 * B), rtol, rtol);
    }
    // Type 2 along tangent and arbitrary directions: raw row form of eq. (8) and reduced form
    for (int j = 0; j < 3; ++j) {
      Vd<D> t = random_unit<D>(g);
      if (j < 2) t = (rc.P() * t).normalized();  // tangent directions; j = 2: any direction
      CAPTURE(j);
      const Vd<D> lp = l - l.dot(t) * t;
      const double ell = lp.norm();
      const Vd<D> lam = lp / ell;
      const double a = rp.dot(lam), b = rq.dot(lam);
      Eigen::Matrix<double, 1, N> raw = Eigen::Matrix<double, 1, N>::Zero();
      Eigen::Matrix<double, 1, rk::core_dim(D)> red;
      raw.template segment<D>(0) = 0.5 * (rp + rq).dot(lam) / ell * t.transpose();
      raw.template segment<D>(D) = -0.5 * (rp + rq).dot(lam) / ell * t.transpose();
      red.template head<D>() = -(a + b) / (2 * ell) * t.transpose();
      if constexpr (D == 3) {
        const Eigen::Vector3d z = lam.cross(t);
        const double h = rp.dot(z);
        CHECK(h == Catch::Approx(rq.dot(z)).margin(1e-6));
        raw.template segment<3>(6) = 0.5 * a * z.transpose();
        raw.template segment<3>(9) = 0.5 * b * z.transpose();
        red.template tail<3>() =
            (a * b / ell) * z.transpose() - (a + b) * h / (2 * ell) * lam.transpose();
      } else {
        const double z = lam(0) * t(1) - lam(1) * t(0);  // (λ × t)·e3
        raw(4) = 0.5 * a * z;
        raw(5) = 0.5 * b * z;
        red(2) = a * b / ell * z;
      }
      const auto t2 = rk::rolling_type2(ca, ma, t.template cast<AD<S, D>>());
      REQUIRE(t2.ok());
      H4_CHECK_NEAR(gradient(t2.value()), raw, rtol, rtol);
      H4_CHECK_NEAR(Eigen::Matrix<double, 1, N>(red * B), raw, 1e-9, 1e-9);  // the two forms agree
    }
  }
}

// docs/api.md "Matrices": B, W, T and T⁻¹ for assembling stiffness-type operators.
#include <rollkin/rollkin.hpp>

#include <cstdio>

int main() {
  using Eigen::Vector3d;
  // Two ellipsoids would do as well; two unequal spheres with off-centre reference points.
  const Vector3d n = Vector3d(0.3, -0.2, 0.9).normalized();
  const Vector3d x_c(0.1, 0.2, 0.3);
  const Vector3d x_p = x_c - 1.0 * n + Vector3d(0.05, 0.0, -0.02);  // not the centre
  const Vector3d x_q = x_c + 2.0 * n;
  const auto c = rollkin::make_contact(x_p, x_q, x_c, n, rollkin::sphere_curvature(1.0, n),
                                       rollkin::sphere_curvature(2.0, n)).value();

  const auto B = rollkin::core_matrix(c);          // 6×12: m ↦ (du^def, dθ^rel)
  const auto W = rollkin::rigid_basis_matrix(c);   // 12×6: (dw_c, dΩ) ↦ rigid pair motion
  const auto P = rollkin::rigid_projector(c);      // 6×12: Option C rigid coordinates
  const auto T = rollkin::decomposition_matrix(c).value();   // 12×12: m ↦ y
  const auto Ti = rollkin::reconstruction_matrix(c, rollkin::tangent_basis(n)).value();

  const double bw = (B * W).cwiseAbs().maxCoeff();                          // ker B = range W
  const double pw = (P * W - Eigen::Matrix<double, 6, 6>::Identity()).cwiseAbs().maxCoeff();
  const double tt = (T * Ti - Eigen::Matrix<double, 12, 12>::Identity()).cwiseAbs().maxCoeff();

  // T m equals decompose(c, m).y for any m.
  const Eigen::Matrix<double, 12, 1> mv = Eigen::Matrix<double, 12, 1>::Random();
  const auto m = rollkin::PairMotion<double, 3>::from_vector(mv);
  const double ty = (T * mv - rollkin::decompose(c, m).value().y).cwiseAbs().maxCoeff();
  std::printf("|B W| = %.1e, |P W - I| = %.1e, |T T^-1 - I| = %.1e, |T m - y| = %.1e\n", bw,
              pw, tt, ty);
  return (bw < 1e-14 && pw < 1e-14 && tt < 1e-13 && ty < 1e-14) ? 0 : 1;
}

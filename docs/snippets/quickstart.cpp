// docs/api.md "Quick start": two spheres, one motion, every measure, and the 12-mode split.
// Reproduces the worked example of docs/theory.md (section "Worked example").
#include <rollkin/rollkin.hpp>

#include <cstdio>
#include <iostream>

int main() {
  using Eigen::Vector3d;
  // p: sphere of radius 1 centred at the origin; q: radius 2 centred at (0,0,3).
  const Vector3d x_p(0, 0, 0), x_q(0, 0, 3), x_c(0, 0, 1);
  const Vector3d n(0, 0, 1);  // unit normal, outward from p (points into q)
  const auto contact = rollkin::make_contact(x_p, x_q, x_c, n,
                                             rollkin::sphere_curvature(1.0, n),
                                             rollkin::sphere_curvature(2.0, n));
  if (!contact) {
    std::cerr << contact.message() << "\n";
    return 1;
  }
  const rollkin::Contact<double, 3>& c = contact.value();

  const auto motion = rollkin::make_motion(Vector3d(0.01, -0.02, 0.003), Vector3d(0.04, 0.01, -0.005),
                                           Vector3d(0.02, 0.01, -0.03), Vector3d(-0.01, 0.05, 0.02));
  const rollkin::PairMotion<double, 3>& m = motion.value();

  const Vector3d du_def = rollkin::deformation(c, m);          // eq. (1)
  const Vector3d dth_rel = rollkin::relative_rotation(c, m);   // eq. (2)
  const double d_n = rollkin::normal_deformation(c, m);        // n·du^def
  const Vector3d roll1 = rollkin::rolling_type1_cross_n(c, m); // eq. (5)
  const double tw = rollkin::twist(c, m);                      // eq. (6)
  const auto roll3 = rollkin::rolling_type3(c, m);             // eq. (11), Checked
  const auto roll2 = rollkin::rolling_type2_vector(c, m);      // eqs. (8)-(10), Checked
  std::cout << "du_def  = " << du_def.transpose() << "\n"
            << "dth_rel = " << dth_rel.transpose() << "\n"
            << "d_n = " << d_n << ", twist = " << tw << "\n"
            << "Type 1 (x n) = " << roll1.transpose() << "\n"
            << "Type 3 = " << roll3.value().transpose() << "\n"
            << "Type 2 = " << roll2.value().transpose() << "  (= -Type 3 for spheres)\n";

  // The 12 mode coordinates on the basis t1 = e1, t2 = e2 (t1 x t2 = n).
  rollkin::TangentBasis<double, 3> basis;
  basis.matrix << 1, 0, 0, 1, 0, 0;
  const auto modes = rollkin::decompose(c, m, basis);
  std::cout << "y = " << modes.value().y.transpose() << "\n";

  const Eigen::Matrix<double, 12, 1> expected =
      (Eigen::Matrix<double, 12, 1>() << -0.008, -0.08, 0.03, 0.04, 0.015, 0.05, -0.02, -0.025,
       -0.001, 0.005, 0.03, -0.005).finished();
  const double err = (modes.value().y - expected).cwiseAbs().maxCoeff();

  // Closed-form inverse: back to the 12 motion components.
  const auto back = rollkin::reconstruct(c, modes.value());
  const double round_trip = (back.value().vector() - m.vector()).cwiseAbs().maxCoeff();
  std::printf("max |y - expected| = %.1e, round trip error = %.1e\n", err, round_trip);
  return (err < 1e-15 && round_trip < 1e-15) ? 0 : 1;
}

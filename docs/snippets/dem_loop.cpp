// README "From another DEM code": a LAMMPS-style loop over a granular neighbour list (double**
// per-atom arrays), the spheres fast path `SphereContact` and the general `Contact` for curved
// shapes. The block between the [readme] markers is the README's code, character for character
// (tests/CMakeLists.txt: docs.readme_snippets). Here the curved-shape inputs are those of the
// spheres themselves, so the two paths must agree; the program checks that they do.
#include <rollkin/rollkin.hpp>

#include <cmath>
#include <cstdio>

int main() {
  // Three spheres as LAMMPS stores them: x, v, omega are double** (rows of 3), radius double*.
  double x_[3][3] = {{0.0, 0.0, 0.0}, {1.1, 0.6, 0.2}, {-0.4, 1.1, 0.4}};
  double v_[3][3] = {{0.01, -0.02, 0.005}, {-0.03, 0.01, 0.02}, {0.0, 0.015, -0.01}};
  double w_[3][3] = {{0.2, -0.1, 0.3}, {-0.05, 0.4, 0.1}, {0.1, 0.0, -0.2}};
  double* x[3] = {x_[0], x_[1], x_[2]};
  double* v[3] = {v_[0], v_[1], v_[2]};
  double* omega[3] = {w_[0], w_[1], w_[2]};
  double radius[3] = {0.65, 0.7, 0.6};
  const int pairs[2][2] = {{0, 1}, {0, 2}};  // (i, j) of a neighbour list

  double worst = 0, sum = 0;
  for (const auto& pair : pairs) {
    const int i = pair[0], j = pair[1];
    // The inputs of the general path for curved shapes (from your contact detection): here the
    // mid-overlap point, the normal and the curvatures of the spheres themselves.
    const Eigen::Map<const Eigen::Vector3d> xi(x[i]), xj(x[j]);
    const double r = (xi - xj).norm();
    const Eigen::Vector3d n = (xi - xj) / r;
    const Eigen::Vector3d x_c = xj + (radius[j] - 0.5 * (radius[i] + radius[j] - r)) * n;
    const Eigen::Matrix3d K_j = rollkin::sphere_curvature(radius[j], n), K_i = rollkin::sphere_curvature(radius[i], n);
    // [readme]
    using Map3 = Eigen::Map<const Eigen::Vector3d>;
    // Spheres (disks: <double, 2>): SphereContact, from the centres and radii alone (the fast path).
    // j is our p and i our q (then LAMMPS's normal is ours). unchecked: validated upstream
    // (debug builds assert); make_sphere_contact returns a Checked<SphereContact> instead.
    const auto c = rollkin::SphereContact<double, 3>::unchecked(Map3(x[j]), Map3(x[i]), radius[j], radius[i]);
    const rollkin::PairMotion<double, 3> m{Map3(v[j]), Map3(v[i]), Map3(omega[j]), Map3(omega[i])};
    const Eigen::Vector3d rolling = rollkin::rolling_type3(c, m).value_or_fallback();  // a velocity
    const double twist = rollkin::twist(c, m);

    // Curved shapes (ellipsoids, superquadrics, ...): the general Contact, from your contact point
    // x_c, normal n (out of p) and curvature tensors (convex: negative; see curvature.hpp).
    const auto e = rollkin::Contact<double, 3>::unchecked(Map3(x[j]), Map3(x[i]), x_c, n, K_j, K_i);
    const Eigen::Vector3d rolling_e = rollkin::rolling_type3(e, m).value_or_fallback();
    // [readme]
    worst = std::fmax(worst, (rolling - rolling_e).norm() / rolling.norm());
    worst = std::fmax(worst, std::abs(twist - rollkin::twist(e, m)) / std::abs(twist));
    sum += rolling.norm();
  }
  std::printf("mean |Type 3| = %.4e; SphereContact against Contact: worst relative difference %.1e\n",
              sum / 2, worst);
  return worst < 1e-13 && sum > 0 ? 0 : 1;
}

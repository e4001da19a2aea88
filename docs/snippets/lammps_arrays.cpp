// docs/api.md "Calling from raw arrays": LAMMPS-style double** per-atom arrays through
// Eigen::Map, with LAMMPS's i/j mapped to rollkin's p/q, and a check against LAMMPS's own
// rolling velocity vrl = Reff (omega_i - omega_j) x n (pair granular).
#include <rollkin/rollkin.hpp>

#include <cmath>
#include <cstdio>

int main() {
  // Two touching spheres as LAMMPS stores them (x, v, omega are double**; radius double*).
  double x_[2][3] = {{0.0, 0.0, 0.0}, {1.2, 0.9, 0.3}};
  double v_[2][3] = {{0.01, -0.02, 0.005}, {-0.03, 0.01, 0.02}};
  double w_[2][3] = {{0.2, -0.1, 0.3}, {-0.05, 0.4, 0.1}};
  double* x[2] = {x_[0], x_[1]};
  double* v[2] = {v_[0], v_[1]};
  double* omega[2] = {w_[0], w_[1]};
  double radius[2] = {0.6, 0.95};
  const int i = 0, j = 1;

  using Eigen::Map;
  using Eigen::Vector3d;
  const Map<const Vector3d> xi(x[i]), xj(x[j]);
  const double radi = radius[i], radj = radius[j], radsum = radi + radj;
  const double r = (xi - xj).norm();  // slightly less than radsum: overlap

  // LAMMPS: n = (x_i - x_j)/r points from j to i. rollkin: n points out of p into q.
  // So p = j, q = i.
  const Vector3d n = (xi - xj) / r;
  const Vector3d x_c = xj + (radj - 0.5 * (radsum - r)) * n;  // mid-overlap contact point
  const auto c = rollkin::make_contact(xj, xi, x_c, n, rollkin::sphere_curvature(radj, n),
                                       rollkin::sphere_curvature(radi, n));
  if (!c) return std::printf("%s\n", c.message()), 1;
  // Velocities instead of increments: every measure is linear, so rates work the same.
  const auto m = rollkin::make_motion(Map<const Vector3d>(v[j]), Map<const Vector3d>(v[i]),
                                      Map<const Vector3d>(omega[j]), Map<const Vector3d>(omega[i]));
  if (!m) return std::printf("%s\n", m.message()), 1;

  // LAMMPS pair granular, written out (relrot = omega_i - omega_j, vtr = relative tangential
  // velocity at the contact, wr = radi omega_i + radj omega_j, all with LAMMPS's n).
  const double Reff = radi * radj / radsum;
  const Vector3d relrot = Map<const Vector3d>(omega[i]) - Map<const Vector3d>(omega[j]);
  const Vector3d vrl = Reff * relrot.cross(n);
  const Vector3d vr = Map<const Vector3d>(v[i]) - Map<const Vector3d>(v[j]);
  const Vector3d vt = vr - vr.dot(n) * n;
  const Vector3d wr = radi * Map<const Vector3d>(omega[i]) + radj * Map<const Vector3d>(omega[j]);
  const Vector3d vtr = vt - wr.cross(n);

  const Vector3d luding = rollkin::rolling_velocity_luding(c.value(), m.value(), Reff);
  const Vector3d type3 = rollkin::rolling_type3(c.value(), m.value()).value();
  const Vector3d slide = rollkin::tangential_deformation(c.value(), m.value());

  // 1. rollkin's Luding/LAMMPS-style measure is LAMMPS's vrl exactly (p = j, q = i).
  const double e1 = (luding - vrl).norm();
  // 2. LAMMPS's vtr is rollkin's sliding dū^def (up to the O(overlap) lever arms: LAMMPS
  //    uses the radii, rollkin the actual lever arms |r^p|, |r^q|).
  const double e2 = (slide - vtr).norm();
  // 3. For spheres, Type 3 = vrl + ½ (radj − radi)/radsum · dū^def exactly: the sliding
  //    coupling that LAMMPS leaves out (its source keeps it as a comment).
  const Vector3d coupled = vrl + 0.5 * (radj - radi) / radsum * slide;
  const double e3 = (type3 - coupled).norm();
  std::printf("|luding - vrl| = %.1e\n|slide - vtr| = %.1e (overlap %.3f)\n"
              "|type3 - (vrl + coupling)| = %.1e, |coupling| = %.2e\n",
              e1, e2, radsum - r, e3, (type3 - vrl).norm());
  return (e1 < 1e-15 && e2 < 1e-2 && e3 < 1e-12) ? 0 : 1;
}

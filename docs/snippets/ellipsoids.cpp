// docs/api.md "Curvature helpers": a contact between two ellipsoids, each curvature tensor
// computed with that body's own outward normal (p: n, q: -n).
#include <rollkin/rollkin.hpp>
#include <Eigen/Eigenvalues>

#include <cstdio>

int main() {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  const Vector3d A_p(1.0, 0.6, 0.4), A_q(0.8, 0.8, 0.3);  // semi-axes
  const Matrix3d R_p = Eigen::AngleAxisd(0.3, Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  const Matrix3d R_q = Eigen::AngleAxisd(-0.7, Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const Vector3d n = Vector3d(0.2, 0.1, 1.0).normalized();  // chosen contact normal, out of p

  const auto sp = rollkin::ellipsoid_at_normal(A_p, R_p, n);    // p's point with normal n
  const auto sq = rollkin::ellipsoid_at_normal(A_q, R_q, -n);   // q's point with normal -n
  if (!sp || !sq) return 1;
  // Place q so that the two surface points coincide: centres x_p = 0, x_q = x_c - sq.point.
  const Vector3d x_p = Vector3d::Zero();
  const Vector3d x_c = x_p + sp.value().point;
  const Vector3d x_q = x_c - sq.value().point;
  const auto c = rollkin::make_contact(x_p, x_q, x_c, n, sp.value().K, sq.value().K);
  std::printf("contact: %s; Type 3 defined: %s\n", c.message(),
              rollkin::describe(c.value().type3_status()));

  // Both K are negative semidefinite (convex bodies, the library's sign convention).
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Matrix3d>(sp.value().K).eigenvalues();
  std::printf("eigenvalues of K^p: %.4f %.4f %.4f\n", ev(0), ev(1), ev(2));

  rollkin::PairMotion<double, 3> m;
  m.dth_q = Vector3d(0.01, -0.02, 0.005);
  m.du_q = -m.dth_q.cross(c.value().r_q());  // q rolls and twists on a fixed p without slip
  const Vector3d u3 = rollkin::rolling_type3(c.value(), m).value();
  const auto travel = rollkin::contact_travel(c.value(), m).value();
  std::printf("no slip: |dr_p - dr_q| = %.1e, Type 3 = (%.5f %.5f %.5f)\n",
              (travel.dr_p - travel.dr_q).norm(), u3(0), u3(1), u3(2));
  return (ev.maxCoeff() <= 1e-15 && (travel.dr_p - travel.dr_q).norm() < 1e-15) ? 0 : 1;
}

#pragma once
// The travel of the contact point over each surface when the bodies overlap by δ along their
// common normal (docs/shapes.md, "Travel with an overlap"): the first-order motion of the
// common-normal surface points x^p, x^q of ellipsoid_contact.hpp, relative to each body's
// material. At δ = 0 it is rollkin::contact_travel's tangential part (theory §3.6, eq. 11).
#include <Eigen/Core>
#include <Eigen/LU>
#include <rollkin/contact.hpp>
#include <rollkin/deformation.hpp>
#include <rollkin/motion.hpp>
#include <rollkin/status.hpp>

#include "../types.hpp"
#include "ellipsoid_contact.hpp"

namespace dem::shapes {

/// Tangential travels of the surface points over p and over q, in global axes.
template <int Dim>
struct SurfaceTravel {
  Vec<Dim> dr_p = Vec<Dim>::Zero(), dr_q = Vec<Dim>::Zero();
};

/// Solves, on the tangent plane, for a = δr^p_t and b = δr^q_t:
///   `(I + ½δ K^p) a − (I + ½δ K^q) b = dū^def`   (x^q − x^p stays along n, length δ)
///   `K^p a + K^q b = −dθ^rel × n`                 (the normals stay opposite, theory §3.6)
/// with du^def and dθ^rel the library's (eqs. 1–2) at the contact point x^c = (x^p + x^q)/2.
/// @return `singular_curvature_sum` (zero travels) when the system is singular — at δ = 0
/// exactly when K^p + K^q is — and `non_finite_input` for a NaN/Inf overlap.
template <int Dim>
rollkin::Checked<SurfaceTravel<Dim>> overlap_travel(const rollkin::Contact<double, Dim>& c,
                                                    double delta,
                                                    const rollkin::PairMotion<double, Dim>& m) {
  constexpr int N = 2 * (Dim - 1);
  using Tan = Eigen::Matrix<double, Dim - 1, Dim - 1>;
  if (!((delta - delta) == 0.0)) return {SurfaceTravel<Dim>{}, rollkin::Status::non_finite_input};
  const Vec<Dim>& n = c.n();
  const auto T = detail::tangent_basis<Dim>(n);
  const Tan Kp = T.transpose() * c.K_p() * T, Kq = T.transpose() * c.K_q() * T;
  const Tan I = Tan::Identity();
  Eigen::Matrix<double, N, N> A;
  A << I + 0.5 * delta * Kp, -(I + 0.5 * delta * Kq), Kp, Kq;
  const Vec<Dim> du = rollkin::deformation(c, m);
  const Vec<Dim> spin_n =
      rollkin::detail::rot_cross<double, Dim>(rollkin::relative_rotation(c, m), n);
  Eigen::Matrix<double, N, 1> rhs;
  rhs << T.transpose() * du, -(T.transpose() * spin_n);
  Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(A);
  lu.setThreshold(1e-12);
  if (!lu.isInvertible()) return {SurfaceTravel<Dim>{}, rollkin::Status::singular_curvature_sum};
  const Eigen::Matrix<double, N, 1> ab = lu.solve(rhs);
  SurfaceTravel<Dim> t;
  t.dr_p = T * ab.template head<Dim - 1>();
  t.dr_q = T * ab.template tail<Dim - 1>();
  return {t, rollkin::Status::ok};
}

}  // namespace dem::shapes

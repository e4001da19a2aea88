#pragma once
// Rigid-body dynamics of a non-spherical particle: orientation as a unit quaternion (3D) or an
// angle (2D), principal inertia in the body frame, the angular momentum in global axes.
// Free rotation by the symmetric splitting of the rotor into its three principal-axis rotors,
// each an exact rotation (Dullweber, Leimkuhler & McLachlan 1997; the NO_SQUISH integrator of
// Miller et al. 2002 in quaternion form): symplectic and time-reversible, so the energy of free
// rotation stays within O(dt²) without drift, the global angular momentum is untouched (exact)
// and the quaternion stays unit to rounding. With forces: kick (half step), drift, kick — the
// velocity Verlet of the driver (docs/shapes.md).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <type_traits>

#include "../types.hpp"

namespace dem::shapes {

/// One rigid body. 3D: `orientation` is the unit quaternion of the rotation body → global;
/// 2D: the counter-clockwise angle of the body frame. `L` is the angular momentum about the
/// centre in global axes (2D: about e3), `inertia` the principal moments in the body frame.
template <int Dim>
struct RigidBody {
  using Orientation = std::conditional_t<Dim == 2, double, Eigen::Quaterniond>;
  Vec<Dim> x = Vec<Dim>::Zero(), v = Vec<Dim>::Zero();
  Orientation orientation = identity();
  Rot<Dim> L = Rot<Dim>::Zero();
  double mass = 1;
  Rot<Dim> inertia = Rot<Dim>::Ones();

  static Orientation identity() {
    if constexpr (Dim == 2) {
      return 0.0;
    } else {
      return Eigen::Quaterniond::Identity();
    }
  }
  /// Body → global rotation matrix.
  Mat<Dim> rotation() const {
    if constexpr (Dim == 2) {
      const double c = std::cos(orientation), s = std::sin(orientation);
      return (Mat<2>() << c, -s, s, c).finished();
    } else {
      return orientation.toRotationMatrix();
    }
  }
  /// Angular velocity in global axes: `R I⁻¹ Rᵀ L` (2D: L/I).
  Rot<Dim> omega() const {
    if constexpr (Dim == 2) {
      return L.cwiseQuotient(inertia);
    } else {
      const Mat<3> R = rotation();
      return R * (R.transpose() * L).cwiseQuotient(inertia);
    }
  }
  /// `½ m v² + ½ L·ω`.
  double kinetic_energy() const { return 0.5 * mass * v.squaredNorm() + 0.5 * L.dot(omega()); }
  /// Angular momentum about the global origin: `x × m v + L`.
  Rot<Dim> angular_momentum() const {
    if constexpr (Dim == 2) {
      return L + Rot<2>::Constant(mass * (x(0) * v(1) - x(1) * v(0)));
    } else {
      return L + mass * x.cross(v);
    }
  }
};

/// Torque-free rotation over dt: the principal-axis rotors 1, 2 (dt/2 each), 3 (dt), 2, 1
/// (dt/2 each), each `R ← R Rot(e_i, dt L_i/I_i)` with L_i the body-frame component, which it
/// leaves unchanged while the other two turn. 2D: the angle advances by dt L/I (exact).
template <int Dim>
void rotate_free(RigidBody<Dim>& b, double dt) {
  if constexpr (Dim == 2) {
    b.orientation += dt * b.L(0) / b.inertia(0);
  } else {
    Vec<3> Lb = b.rotation().transpose() * b.L;
    const auto rotor = [&](int i, double tau) {
      const Eigen::AngleAxisd turn(tau * Lb(i) / b.inertia(i), Vec<3>::Unit(i));
      b.orientation = b.orientation * Eigen::Quaterniond(turn);
      Lb = turn.inverse() * Lb;
    };
    rotor(0, 0.5 * dt);
    rotor(1, 0.5 * dt);
    rotor(2, dt);
    rotor(1, 0.5 * dt);
    rotor(0, 0.5 * dt);
    b.orientation.normalize();
  }
}

/// Momentum update by a force and a torque (about the centre, global axes) over h.
template <int Dim>
void kick(RigidBody<Dim>& b, const Vec<Dim>& force, const Rot<Dim>& torque, double h) {
  b.v += (h / b.mass) * force;
  b.L += h * torque;
}

/// Free flight over dt: the centre moves with v, the orientation by `rotate_free`.
template <int Dim>
void drift(RigidBody<Dim>& b, double dt) {
  b.x += dt * b.v;
  rotate_free(b, dt);
}

}  // namespace dem::shapes

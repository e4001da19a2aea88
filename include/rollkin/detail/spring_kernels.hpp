#pragma once
/// @file detail/spring_kernels.hpp
/// @brief The arithmetic of springs.hpp's contact law (namespace `detail`): carrying the stored
/// springs and the step's increments into the end-of-step frame (theory §13), the Coulomb-type
/// caps, and the rolling measure of each path. Include springs.hpp, not this header.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "../config.hpp"
#include "../contact.hpp"
#include "../deformation.hpp"
#include "../motion.hpp"
#include "../rolling.hpp"
#include "../status.hpp"
#include "../transport.hpp"
#include "../types.hpp"

ROLLKIN_BEGIN_NAMESPACE

/// @brief How springs.hpp carries the stored springs from the old contact frame to the new one.
enum class HistoryTransport {
  exact,      ///< `frame_rotation(n_old, n_new, dθ^p, dθ^q)`: exactly objective at any dt (theory §10)
  classical,  ///< `frame_rotation(n_old, n_new, frame_spin(...))`: objective to second order in dt
  project,    ///< LAMMPS `pair granular`: project onto the new tangent plane, rescale to the old length (not objective)
};
/// @brief The rolling displacement the rolling spring integrates.
enum class RollingSpringMeasure {
  type3,  ///< eq. (11): the mean travel of the contact point over the two surfaces (default)
  type1,  ///< `R_eff (dθ^rel × n)` (eqs. (2), (5)): LAMMPS `rolling sds`, Luding
};
/// @brief The arm a of the twisting limit `μ_t F_n a`.
enum class TwistArm {
  contact_radius,    ///< a = √(R_eff δ), the Hertzian contact radius (LAMMPS `twisting marshall`)
  effective_radius,  ///< a = R_eff
};

/// @brief One contact's stored state (springs.hpp). Zero-initialised = a new contact.
template <class Scalar, int Dim>
struct SpringHistory {
  Vec<Scalar, Dim> tangential = Vec<Scalar, Dim>::Zero();  ///< tangential spring, ⟂ n (length)
  Vec<Scalar, Dim> rolling = Vec<Scalar, Dim>::Zero();     ///< rolling spring, ⟂ n (length)
  Scalar twist = Scalar(0);                                ///< twisting spring (radians; 0 in 2D)
  Vec<Scalar, Dim> n = Vec<Scalar, Dim>::Zero();           ///< normal at the last update (0: new contact)
};

/// @brief A body's step rotation ΔR = exp(dθ) as the law's exact and classical transports use it
/// (theory §10): in 3D its unit quaternion `q` = (w, x, y, z), in 2D nothing (the law turns by
/// the angle dθ itself). A body's dθ = ω dt is the same for all of its contacts, so a DEM loop
/// computes it once per body and step (`step_rotation`) and passes the two bodies' to every
/// contact's `spring_update_unchecked(law, c, step, rot_p, rot_q, ...)`.
template <class Scalar, int Dim>
struct StepRotation {
  Eigen::Matrix<Scalar, 4, 1> q = Eigen::Matrix<Scalar, 4, 1>(Scalar(1), Scalar(0), Scalar(0), Scalar(0));
};
template <class Scalar>
struct StepRotation<Scalar, 2> {};

/// @brief The step rotation of a body turned by the rotation vector dθ (theory §10): 3D the
/// quaternion of `quat_of(dθ)` (the law's own, so the law's results are bitwise those of the
/// call without it); 2D (dθ a 1-vector) the empty `StepRotation`. Raw arrays: `dθ` may be an
/// expression on an `Eigen::Map` (`Map3(omega[i]) * dt`), and `.q` is 4 scalars to store.
template <class Derived>
ROLLKIN_INLINE StepRotation<typename Derived::Scalar, Derived::RowsAtCompileTime == 1 ? 2 : 3> step_rotation(
    const Eigen::MatrixBase<Derived>& dth) {
  using S = typename Derived::Scalar;
  static_assert(Derived::RowsAtCompileTime == 1 || Derived::RowsAtCompileTime == 3,
                "rollkin::step_rotation: dθ is a 1-vector (2D) or a 3-vector (3D)");
  if constexpr (Derived::RowsAtCompileTime == 1) {
    return StepRotation<S, 2>{};
  } else {
    return StepRotation<S, 3>{detail::quat_of<S>(Vec<S, 3>(dth))};
  }
}

namespace detail {

/// The step quaternions of `spring_carry` from the motion itself: `quat_of(dθ^p)`, `quat_of(dθ^q)`.
struct RotationsOfMotion {
  template <class S>
  ROLLKIN_INLINE void operator()(const PairMotion<S, 3>& m, Eigen::Matrix<S, 4, 1>& qp,
                                 Eigen::Matrix<S, 4, 1>& qq) const {
    qp = quat_of<S>(m.dth_p);
    qq = quat_of<S>(m.dth_q);
  }
};
/// The same given: the two bodies' `step_rotation`s of the step's dθ^p, dθ^q.
template <class S, int D>
struct GivenRotations {
  const StepRotation<S, D>& p;
  const StepRotation<S, D>& q;
  ROLLKIN_INLINE void operator()(const PairMotion<S, 3>&, Eigen::Matrix<S, 4, 1>& qp, Eigen::Matrix<S, 4, 1>& qq) const {
    qp = p.q;
    qq = q.q;
  }
};

/// The stored springs carried into the end-of-step frame and the step's increments of eq. (1)
/// and eq. (2), in end-of-step axes.
template <class S, int D>
struct SpringFrame {
  Vec<S, D> d;    ///< deformation increment (eq. (1))
  Rot<S, D> w;    ///< relative rotation increment (eq. (2))
  Vec<S, D> xi;   ///< stored tangential spring, carried
  Vec<S, D> rho;  ///< stored rolling spring, carried
};

/// Project onto the plane ⟂ n and rescale to the old length (LAMMPS `pair granular`).
template <class S, int D>
ROLLKIN_INLINE Vec<S, D> project_rescale(const Vec<S, D>& h, const Vec<S, D>& n) {
  using std::sqrt;
  const S mag2 = norm2<S, D>(h);
  const Vec<S, D> p = h - dot_of<S, D>(h, n) * n;
  const S p2 = norm2<S, D>(p);
  const auto nonzero = p2 > S(0);
  Vec<S, D> r = Vec<S, D>::Zero();
  if (any(nonzero)) r = select(nonzero, Vec<S, D>(p * sqrt(mag2 / p2)), r);
  return r;
}

/// Carries the stored springs of h from h.n (n itself for a new contact) to n and computes the
/// step's increments in the end-of-step axes (theory §13):
/// - exact / classical: the finite forms `finite_deformation_at_end` and `φ = log(ΔR^pᵀ ΔR^q)`
///   (start-of-step axes, exactly objective) turned by the same frame rotation F as the springs
///   (φ only when `rotation` is needed: rolling or twisting on);
/// - project: the rates `du^q + dθ^q × r^q − du^p − dθ^p × r^p` and `dθ^q − dθ^p` (LAMMPS's
///   `vtr dt`, `relrot dt`), with the arms the caller gives: the spheres path passes the radii
///   ρp n and −ρq n, as LAMMPS's `vtr` does, the general path the lever arms.
/// The step quaternions come from `rotations` (`RotationsOfMotion` or `GivenRotations`; 3D
/// exact and classical only). @pre h.n is zero or unit (checked by the caller). @return ok, or
/// `opposite_normals`.
template <class S, int D, class Rotations>
ROLLKIN_INLINE Status spring_carry(HistoryTransport transport, const Vec<S, D>& n, const Vec<S, D>& r_p,
                                   const Vec<S, D>& r_q, const PairMotion<S, D>& m, const Rotations& rotations,
                                   const SpringHistory<S, D>& h, bool rolling, bool rotation,
                                   SpringFrame<S, D>& out) {
  if (transport == HistoryTransport::project) {
    out.d = (m.du_q + rot_cross<S, D>(m.dth_q, r_q)) - (m.du_p + rot_cross<S, D>(m.dth_p, r_p));
    out.w = m.dth_q - m.dth_p;
    out.xi = project_rescale<S, D>(h.tangential, n);
    out.rho = rolling ? project_rescale<S, D>(h.rolling, n) : Vec<S, D>::Zero();
    return Status::ok;
  }
  const Vec<S, D> n_old = select(norm2<S, D>(h.n) == S(0), n, h.n);
  const auto opposite_lanes = opposite<S, D>(n_old, n);
  if (rare_exit(opposite_lanes)) return Status::opposite_normals;  // (lanes: below)
  if constexpr (D == 2) {
    (void)rotation;
    (void)rotations;
    const Mat<S, 2> R = least_rotation<S>(n_old, n);  // every rotation n_old -> n is this one in 2D
    out.d = mat_apply<S, 2>(R, end_deformation<S>(m, r_p, r_q));
    out.w = m.dth_q - m.dth_p;
    out.xi = mat_apply<S, 2>(R, h.tangential);
    out.rho = mat_apply<S, 2>(R, h.rolling);
  } else {
    Eigen::Matrix<S, 4, 1> qp, qq;
    rotations(m, qp, qq);
    // the increments in start-of-step axes first: they do not need the frame, and their chains
    // (φ's two divisions) then overlap the frame's (n's root and division, then the frame's)
    const Vec<S, 3> d0 = end_deformation<S>(m, r_p, r_q, qp, qq);
    Vec<S, 3> phi = Vec<S, 3>::Zero();
    if (rotation) phi = rotvec_of<S>(relative_quat<S>(qp, qq));  // φ = log(ΔR^pᵀ ΔR^q), w ≥ 0
    Mat<S, 3> R;
    if (transport == HistoryTransport::exact) {
      const Status st = step_frame_matrix<S>(n_old, n, qp, qq, R);
      if (st != Status::ok) return st;
    } else {
      R = quat_matrix<S>(spin_frame_quat<S>(n_old, n, frame_spin<S>(n_old, n, m)));
    }
    out.d = mat_apply<S, 3>(R, d0);
    if (rotation) {
      out.w = mat_apply<S, 3>(R, phi);
    } else {
      out.w = Vec<S, 3>::Zero();
    }
    out.xi = mat_apply<S, 3>(R, h.tangential);
    out.rho = rolling ? mat_apply<S, 3>(R, h.rolling) : Vec<S, 3>::Zero();
  }
  rare_exit(opposite_lanes, out.d);  // lanes with opposite normals: d is NaN
  return Status::ok;
}

/// The Coulomb-type cap with LAMMPS's rescale of the stored spring: if the spring-dashpot force
/// `f = −k s − damp` exceeds `fmax`, f is scaled to fmax and the spring set so that
/// `−k s − damp = f` (`pair granular`'s `history = −(Fcrit f/|f| + damp)/k`; s = 0 when k = 0).
/// Vectors and scalars alike; lanes cap the lanes over their limit (the arithmetic only when
/// any is). k is a scalar, or lanes (a stiffness per lane: the k > 0 test per lane).
/// @return true (lanes: the lanes) where capped.
template <class T, class S, class K>
ROLLKIN_INLINE lane_mask_t<S> coulomb_cap(T& f, T& spring, K k, const T& damp, S fmax) {
  using std::sqrt;
  S f2;
  if constexpr (std::is_same_v<T, S>) f2 = f * f;
  else f2 = norm2(f);
  const auto capped = f2 > fmax * fmax;
  if (!any(capped)) return lane_mask_t<S>(false);
  assign_where(capped, f, f * (fmax / sqrt(f2)));
  if constexpr (is_lanes<K>) {
    assign_where(capped, spring, select(k > K(0), T((f + damp) * S(K(-1) / k)), T(f * S(0))));
  } else if (k > K(0)) {
    assign_where(capped, spring, (f + damp) * S(K(-1) / k));
  } else {
    assign_where(capped, spring, f * S(0));
  }
  if constexpr (is_lanes<S>) return capped;
  else return true;
}

/// One tangent-plane spring mode of the law before its cap (theory §13, steps 1–2): the carried
/// spring plus the step's increment, put in the tangent plane of n, then spring + dashpot
/// `f = −k s − damp`, `damp = γ (m_eff/dt) Δs`; the caller caps it (`coulomb_cap(f, spring, k,
/// damp, fmax)`). Sliding and rolling both use it.
template <class S, int D>
ROLLKIN_INLINE void tangent_spring(const Vec<S, D>& n, const Vec<S, D>& carried, const Vec<S, D>& inc, S k,
                                   S damping_rate, Vec<S, D>& spring, Vec<S, D>& damp, Vec<S, D>& f) {
  spring = carried + inc;
  spring -= dot_of<S, D>(spring, n) * n;
  damp = damping_rate * inc;
  f = -k * spring - damp;
}

/// The rolling measure and its moment arm on a sphere/disk contact: Type 3 =
/// `R*(dθ^rel × n) + ½(ρp−ρq)/(ρp+ρq) P du^def` (theory §3.6), Type 1 = `R_eff (dθ^rel × n)`;
/// the rolling force f_r acts as the couple `n × (R_eff f_r)` on q (the rotation part of either).
template <class S, int D>
struct SphereRolling {
  S reff, coupling;
  RollingSpringMeasure measure;
  ROLLKIN_INLINE Vec<S, D> increment(const Vec<S, D>& n, const Vec<S, D>& d, S dn, const Rot<S, D>& w) const {
    const Vec<S, D> wxn = reff * rot_cross<S, D>(w, n);
    if (measure == RollingSpringMeasure::type1) return wxn;
    return wxn + coupling * (d - dn * n);
  }
  ROLLKIN_INLINE Vec<S, D> arm(const Vec<S, D>& f) const { return reff * f; }
};

/// The same on a general contact: Type 3 from the curvatures (eq. (11)), whose rotation part
/// `A (dθ^rel × n)`, `A = −(K^p + K^q)⁺` (symmetric), gives the couple `n × (A f_r)` on q (work
/// conjugate to the rolling displacement); Type 1 `R_eff (dθ^rel × n)` with the given R_eff.
template <class S, int D>
struct ContactRolling {
  const Contact<S, D>& c;
  S reff;
  RollingSpringMeasure measure;
  ROLLKIN_INLINE Vec<S, D> increment(const Vec<S, D>& n, const Vec<S, D>& d, S dn, const Rot<S, D>& w) const {
    (void)dn;
    if (measure == RollingSpringMeasure::type1) return reff * rot_cross<S, D>(w, n);
    return type3_from_core(c, ObjectiveCore<S, D>{d, w});
  }
  ROLLKIN_INLINE Vec<S, D> arm(const Vec<S, D>& f) const {
    if (measure == RollingSpringMeasure::type1) return reff * f;
    // dθ = n × f gives dθ × n = f for a tangent f, so A f = Type 3 of the core {0, n × f}
    return type3_from_core(c, ObjectiveCore<S, D>{Vec<S, D>::Zero(), vec_cross<S, D>(c.n(), f)});
  }
};

}  // namespace detail

ROLLKIN_END_NAMESPACE

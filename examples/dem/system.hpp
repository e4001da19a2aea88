#pragma once
// The integrator of the driver: the particle system in its homogeneously deforming periodic
// cell (its state, the shapes' state, the list's upkeep). One code for Dim = 2 (disks, or
// ellipses and ovals: docs/shapes.md) and 3 (spheres, or ellipsoids). Its force loop is in
// system_forces.hpp, compiled once for each Dim (system_forces_2d.cpp, system_forces_3d.cpp:
// the driver's library, rollkin_dem); its velocity-Verlet step in system_verlet.hpp (included
// at the end).
//
// Conventions (see docs/driver.md):
// - Particle j's image touching i sits at x[j] + H * image (periodic_cell.hpp).
// - Velocities v are *fluctuations* about the affine field L x with L = dH/dt H^-1; the total
//   velocity of a particle (or of an image) is v + L x.
// - Contacts: contact_law.hpp; pass 1 of the force loop: force_pass.hpp; the force on j and
//   torque on j are gathered from the list's j sides (neighbour_list.hpp).
#include "candidates.hpp"
#include "contact_law.hpp"
#include "force_pass.hpp"
#include "neighbour_list.hpp"
#include "periodic_cell.hpp"
#include "shapes/ellipsoid.hpp"
#include "shapes/oval.hpp"
#include "shapes/rigid_body.hpp"
#include "types.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem {

/// Fixed block partition for deterministic parallel reductions: the result is the same for
/// any number of threads (blocks are summed in order).
constexpr std::size_t kBlocks = 64;

/// The particle system in its periodic cell.
template <int Dim>
class System {
 public:
  static_assert(Dim == 2 || Dim == 3, "Dim must be 2 or 3");
  using V = Vec<Dim>;
  using M = Mat<Dim>;
  using R = Rot<Dim>;

  // ---- state (all of it is checkpointed) ----
  M H = M::Identity();         ///< cell matrix
  M Hdot = M::Zero();          ///< cell rate used in the current step
  std::vector<V> x, v, f;      ///< positions, fluctuating velocities, contact forces
  std::vector<R> w, t;         ///< angular velocities, torques
  std::vector<double> rad, mass, inv_m, inv_I;
  NeighbourList<Dim> list;     ///< pairs with their contact history
  /// Ellipses (2D, --shape ellipse): the angle of each major axis (saved with them); rad is then
  /// the semi-major axis a (the bounding radius: the list and candidates use it), b = a/aspect.
  std::vector<double> angle;
  /// Ellipsoids (3D, --shape ellipsoid; semi-axes rad / divisors() along the body's axes: the
  /// prolate spheroids a = rad, b = c = a/aspect, or triaxial): the orientation body → global,
  /// the angular momentum L about the centre (global axes) and the principal moments (body
  /// frame), all saved. The spin
  /// w is then derived: the step's rotation / dt from the drift to the forces (what the law and
  /// the accumulators take), R I⁻¹ Rᵀ L after the second half-kick; inv_I is 0 (not used).
  std::vector<Eigen::Quaterniond> orient;
  std::vector<Vec<3>> Lmom, inertia;
  bool ellipses = false;  ///< ellipses (2D) or ellipsoids (3D); set before add() and before a checkpoint is read
  /// Four-arc ovals (2D, --shape oval; `ellipses` is set too: the same angles, drift and
  /// checkpoint): rad is the half-length a, the oval `shapes::oval_of_aspect(a, aspect)`.
  bool ovals = false;
  double aspect = 1;
  /// Triaxial ellipsoids (--axes): the largest semi-axis over each (params.hpp's
  /// axis_divisors); zero: the spheroids of `aspect`, 1, aspect, aspect. Set with `ellipses`.
  Vec<3> axis_div = Vec<3>::Zero();
  Candidates<Dim> cand;        ///< entries that may touch (derived from the state, not saved)

  // ---- parameters ----
  ContactLaw law;
  double dt = 1e-4;
  double skin = 0.2;
  double drag = 0;  ///< global viscous damping rate on fluctuating velocity and spin (1/time)
  /// The candidates' skin over the list's (candidates.hpp; not saved: it changes no result,
  /// 0 walks every entry at every step). Smaller walks fewer far entries per step, larger
  /// records them less often: at 0.02, the seed packings' 4,000 loading steps record them 6
  /// (3D) and 26 (2D) times.
  double candidate_fraction = 0.02;
  /// The drift skips the list check's exact max while a movement bound shows the list far
  /// from stale (ListDrift; not saved: it changes no result, false takes it at every step).
  bool bound_list_check = true;
  std::int64_t bounded_list_checks = 0;  ///< drifts that skipped the exact max (not saved)

  // ---- per-step diagnostics ----
  M stress = M::Zero();  ///< Cauchy stress (compression positive)
  std::size_t n_contacts = 0;
  double sum_fc = 0;  ///< sum of contact force magnitudes
  double sum_fi = 0;  ///< sum over particles of |net contact force|
  bool diag = true;   ///< compute sum_fc and sum_fi at the next force evaluation

  // ---- optional increment accumulators (not part of the state) ----
  std::vector<V>* acc_du = nullptr;   ///< += unwrapped displacement of each step
  std::vector<R>* acc_rot = nullptr;  ///< += rotation (mid-step spin * dt) of each step

  std::size_t size() const { return x.size(); }
  /// Threads only pay off for larger systems (and tiny ones suffer on a loaded machine).
  bool parallel() const { return size() >= 1000; }
  double volume() const { return std::abs(H.determinant()); }
  double solid_volume() const {
    double s = 0;
    for (double r : rad) s += Dim == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
    if (ovals) return s * shapes::oval_of_aspect(1, aspect).area() / M_PI;
    const Vec<3> q = divisors();
    return ellipses ? (Dim == 2 ? s / aspect : s / (q(0) * q(1) * q(2))) : s;
  }
  /// An ellipsoid's largest semi-axis over each of its semi-axes (axis_div).
  Vec<3> divisors() const { return axis_div.isZero() ? Vec<3>(1, aspect, aspect) : axis_div; }
  /// The semi-axes of an ellipsoid of bounding radius r.
  Vec<3> semi_axes(double r) const {
    const Vec<3> q = divisors();
    return Vec<3>(r / q(0), r / q(1), r / q(2));
  }
  double max_radius() const { return *std::max_element(rad.begin(), rad.end()); }
  double min_mass() const { return *std::min_element(mass.begin(), mass.end()); }
  /// The candidates' skin (candidates.hpp), a fraction of the list's.
  double candidate_skin() const { return candidate_fraction * skin; }
  /// Distance below which the list keeps a pair: largest diameter + skin.
  double list_cutoff() const { return 2 * max_radius() + skin; }

  /// Particle i as an ellipse or ellipsoid, centred at c (default: its position).
  shapes::Ellipsoid<Dim> body(std::size_t i) const { return body(i, x[i]); }
  shapes::Ellipsoid<Dim> body(std::size_t i, const V& c) const {
    if constexpr (Dim == 2) {
      return shapes::ellipse(c, rad[i], aspect, angle[i]);
    } else {
      shapes::Ellipsoid<3> e;
      e.centre = c;
      e.R = orient[i].toRotationMatrix();
      e.semi_axes = semi_axes(rad[i]);
      return e;
    }
  }

  /// Particle i as an oval (2D), centred at c.
  shapes::OvalBody oval_body(std::size_t i, const V& c) const {
    shapes::OvalBody o;
    if constexpr (Dim == 2) {
      o.centre = c;
      o.angle = angle[i];
      o.shape = shapes::oval_of_aspect(rad[i], aspect);
    }
    return o;
  }

  /// Add a particle of radius r (ellipses, ovals, ellipsoids: the largest semi-axis or
  /// half-length, at angle 0 or the identity orientation) and density rho at x0.
  void add(const V& x0, double r, double rho) {
    double m = Dim == 2 ? rho * M_PI * r * r : rho * 4.0 / 3.0 * M_PI * r * r * r;
    double I = Dim == 2 ? 0.5 * m * r * r : 0.4 * m * r * r;
    if (ellipses) {
      if constexpr (Dim == 2) {
        if (ovals) {
          const shapes::Oval o = shapes::oval_of_aspect(r, aspect);
          m = rho * o.area();
          I = rho * o.polar_moment();
        } else {
          m = rho * M_PI * r * (r / aspect);
          I = shapes::principal_inertia<2>(m, Vec<2>(r, r / aspect))(0);  // m (a² + b²)/4
        }
        angle.push_back(0);
      } else {
        const Vec<3> A = semi_axes(r);
        m = rho * shapes::measure<3>(A);
        inertia.push_back(shapes::principal_inertia<3>(m, A));
        orient.push_back(Eigen::Quaterniond::Identity());
        Lmom.push_back(Vec<3>::Zero());
      }
    }
    x.push_back(x0);
    v.push_back(V::Zero());
    f.push_back(V::Zero());
    w.push_back(R::Zero());
    t.push_back(R::Zero());
    rad.push_back(r);
    mass.push_back(m);
    inv_m.push_back(1.0 / m);
    inv_I.push_back(Dim == 3 && ellipses ? 0.0 : 1.0 / I);
  }

  /// Reorder particles along bins (cache locality). Drops the neighbour list (history lost).
  void spatial_sort() {
    const std::vector<std::size_t> perm = spatial_order<Dim>(H, x);
    auto apply = [&](auto& vec) {
      if (vec.empty()) return;  // the other shape's fields
      auto old = vec;
      for (std::size_t k = 0; k < perm.size(); ++k) vec[k] = old[perm[k]];
    };
    apply(x); apply(v); apply(f); apply(w); apply(t);
    apply(rad); apply(mass); apply(inv_m); apply(inv_I);
    if (ellipses) {
      apply(angle);
      apply(orient);
      apply(Lmom);
      apply(inertia);
    }
    list.clear();
  }

  /// Build the neighbour list at the current positions (wrapping them into the cell).
  void build_list() {
    list.build(H, x, rad, mass, skin, list_cutoff(), parallel());
    ld_ = ListDrift{};  // x_build = x: the exact max is 0, taken at the next drift
  }
  /// True if the list must be rebuilt before the next force evaluation.
  bool list_stale() const { return list.stale(H, x, list_cutoff(), skin); }

  /// Contact forces, torques, stress and diagnostics at the current positions and velocities.
  /// Pass 1 goes through the rows: each touching pair's force is computed once, i's side
  /// summed directly, j's side written to its slot; pass 2 gathers the slots of each particle
  /// in a fixed order.
  void compute_forces();

  /// Mean |net force| per particle relative to the mean contact force.
  double force_imbalance() const {
    if (n_contacts == 0 || sum_fc == 0) return 0;
    return (sum_fi / static_cast<double>(size())) / (sum_fc / static_cast<double>(n_contacts));
  }

  /// First half of a velocity-Verlet step plus the drift and the cell update (with Hdot).
  /// Returns, for the list check (NeighbourList::stale_from at the new H), max |x_i -
  /// F x_i,build|^2 at the new positions (F = H H_build^-1 at the new H; 0 without a list), or
  /// a bound on it that the check finds well below the skin, so that the check decides as with
  /// the exact value (ListDrift). Advances the candidates' movement bound with max |v_i|
  /// (Candidates::drifted).
  double first_half();
  /// Second half-kick.
  void second_half();

  /// Particle i of an ellipsoid run as a rigid body (orientation, L, principal inertia).
  shapes::RigidBody<3> rigid_body(std::size_t i) const {
    shapes::RigidBody<3> b;
    b.orientation = orient[i];
    b.L = Lmom[i];
    b.inertia = inertia[i];
    b.mass = mass[i];
    return b;
  }

  /// One time step: kick, drift + cell deformation (Hdot), list check, forces, kick.
  void step() {
    const double dmax2 = first_half();
    if (list.stale_from(H, dmax2, size(), list_cutoff(), skin)) build_list();
    compute_forces();
    second_half();
  }

  /// Make the list valid and the forces consistent with the current state.
  void prepare() {
    diag = true;
    build_list();
    compute_forces();
  }

 private:
  /// The list check's movement bound (not saved): as the candidates' (candidates.hpp),
  /// D <- (1 + |A - I|) (D + dt max|v_i|) bounds max|x_i - F x_i,build| from one drift to the
  /// next. While 2 D + |F - I| cut < 0.9 skin the list check is false with the exact max as
  /// with D (the margin covers the round-off), so the drift skips the exact max; from 0.8
  /// skin on, or without a bound (after a load or a state set by hand), it takes it again.
  struct ListDrift {
    double d = 0;         ///< D, or the exact max of the last step that took it
    double ratio = 1;     ///< (2 D + |F - I| cut) / skin at the last step
    double diameter = 0;  ///< 2 max(R) at the last exact max
    std::int64_t builds = -1;  ///< NeighbourList::builds of the list D is for
    M cell = M::Zero();        ///< cell after the drift that set D
    bool valid = false;
  };
  ListDrift ld_;
  std::vector<shapes::Ellipsoid<Dim>> bodies_;  ///< compute_forces' shapes (derived, not saved)
  std::vector<shapes::OvalBody> ovals_;         ///< the same for ovals
  /// Spheres: each particle's step rotation rollkin::step_rotation(w dt) at the current spin,
  /// which the law takes for both bodies of each of its contacts (derived, not saved).
  std::vector<rollkin::StepRotation<double, Dim>> rot_;

  /// Fills rot_ for compute_forces (identities for the project transport, which does not read
  /// them; 3D spheres only).
  void fill_step_rotations();

  /// Ellipsoids' part of the first half-kick and drift: L kicked by the torque (with the drag),
  /// the orientation turned by the free rotor over dt (rigid_body.hpp's rotate_free: symmetric
  /// splitting into exact principal-axis rotors), and the spin set to the step's rotation / dt
  /// (its rotation vector, which the law takes as w dt and the accumulator adds).
  void drift_bodies(double h, double damp);

  /// The exact max |x_i - F x_i,build|^2 (NeighbourList::stale's), in one more pass.
  double list_check_max(const M& F) const;

  /// Adds the j sides of particles [p0, p1) to their force and torque (those of the
  /// candidates: the others are zero, Candidates::jk); returns the sum of their |net force| if
  /// `want_diag` (else 0).
  DEM_INLINE double gather_j_sides(std::size_t p0, std::size_t p1, bool want_diag);
};

/// The normal the law used at touching entry e of particle i with branch l (out of i): the
/// solver's normal stored by the force loop for shaped particles, the centre line otherwise.
template <int Dim>
Vec<Dim> law_normal(const System<Dim>& s, const Entry<Dim>& e, const Vec<Dim>& l) {
  return s.ellipses ? e.h.s.n : Vec<Dim>(l.normalized());
}

}  // namespace dem

#include "system_verlet.hpp"

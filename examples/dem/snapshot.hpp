#pragma once
// A measured state of the driver, as the protocol (protocol.hpp) hands it to the analysis
// (analysis.hpp): the packing at the start of a small strain increment and every particle's
// increments over it. analysis.hpp turns each contact into the plain per-contact inputs of the
// measures (measure.hpp), which know nothing of this struct.
#include "shapes/oval.hpp"
#include "types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace dem {

/// One contact of the packing, as the engine sees it at the start of the increment.
/// Particle j's image touching i sits at x[j] + cell * image (cell = current cell matrix).
template <int Dim>
struct ContactRecord {
  std::int32_t i = 0, j = 0;
  Eigen::Matrix<int, Dim, 1> image = Eigen::Matrix<int, Dim, 1>::Zero();
  Vec<Dim> force_n = Vec<Dim>::Zero();  ///< normal force on j from i (global axes)
  Vec<Dim> force_t = Vec<Dim>::Zero();  ///< tangential force on j from i
  bool sliding = false;                 ///< at the Coulomb limit
};

/// A measured state: geometry at the start of a small strain increment d_eps, and the
/// increments of every particle over it. Positions are the centres (reference points) wrapped
/// into the cell at the start; du are the true (unwrapped) displacements over the increment.
template <int Dim>
struct StateIncrement {
  const char* label = "";          ///< "zero", "peak", "steady"
  double strain = 0;               ///< vertical (engineering) strain at the start, compression < 0
  double d_eps = 0;                ///< vertical strain increment (signed, < 0 in compression)
  double mean_diameter = 1;        ///< D-bar
  double p0 = 0;                   ///< confining pressure
  double q_over_p0 = 0;            ///< deviator stress / p0 at the start
  double void_ratio = 0;
  Mat<Dim> cell = Mat<Dim>::Identity();      ///< cell matrix at the start (columns = edges)
  Mat<Dim> d_cell = Mat<Dim>::Zero();        ///< change of the cell matrix over the increment
  std::vector<Vec<Dim>> x;                   ///< centres at the start
  std::vector<double> radius;
  std::vector<Vec<Dim>> velocity;            ///< at the start (for VTK output)
  std::vector<Rot<Dim>> spin;                ///< angular velocity at the start (for VTK)
  std::vector<Vec<Dim>> du;                  ///< displacement of each centre over the increment
  std::vector<Rot<Dim>> dtheta;              ///< rotation of each particle over the increment
  std::vector<ContactRecord<Dim>> contacts;  ///< contacts at the start
  /// Ellipses and ellipsoids (both empty for disks and spheres): each particle's semi-axes and
  /// rotation body → global at the start; `radius` is then the bounding radius (the largest
  /// semi-axis), and the contacts' geometry comes from the contact solver (analysis.hpp).
  std::vector<Vec<Dim>> semi_axes;
  std::vector<Mat<Dim>> orientation;
  /// Ovals (2D; empty otherwise): each particle's oval, with `semi_axes` its half-lengths and
  /// `orientation` its rotation; the contacts then come from `shapes::oval_contact`.
  std::vector<shapes::Oval> ovals;
  /// Ovals: each one's major-axis angle (System::angle; `orientation` is its rotation), the
  /// pose of the closed-form contact as the force loop takes it.
  std::vector<double> oval_angle;
};

}  // namespace dem

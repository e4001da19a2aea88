#pragma once
/// @file measure.hpp
/// @brief The measuring half of the analysis: rollkin's measures at every contact of a state
/// (measure_contact.hpp, per contact) and their statistics (here): the rolling statistics of
/// the seed's Tables 1 and 2 and the fabric. No file output, and nothing of the driver's engine.
/// The statistics take a StatsReduction, which sums their partial sums over the parts of a
/// distributed contact set (MPI ranks); the default sums nothing, so a serial caller gets the
/// plain two-pass statistics.
#include "measure_contact.hpp"
#include "types.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace dem {

/// Combines the partial sums of the statistics over the parts of a contact set that is split
/// (over MPI ranks, say): `sum` and `max` replace each of the n values by its sum or maximum over
/// all parts, in place, and every part must call them in the same order (a collective). The
/// base class is the serial case: one part, nothing to combine.
struct StatsReduction {
  virtual ~StatsReduction() = default;
  virtual void sum(double* values, int n) const {
    (void)values;
    (void)n;
  }
  virtual void max(double* values, int n) const {
    (void)values;
    (void)n;
  }
};

/// The serial reduction (nothing to combine).
inline const StatsReduction& serial_reduction() {
  static const StatsReduction r;
  return r;
}

/// Mean-vector and magnitude statistics of one measure over the contacts (already normalised).
struct VectorStats {
  long count = 0;       ///< contacts that entered the statistics
  double abs_mean = 0;  ///< |mean of the vectors| (for a scalar: |mean of the values|)
  double mean_mag = 0;  ///< mean of the magnitudes
  double std_mag = 0;   ///< population standard deviation of the magnitudes
};

/// Statistics of a set of vectors: two passes for the std, each part's sums combined by `red`
/// (the statistics of all parts together).
template <int Dim>
VectorStats vector_stats(const std::vector<Vec<Dim>>& v,
                         const StatsReduction& red = serial_reduction()) {
  Vec<Dim> sum = Vec<Dim>::Zero();
  double mag = 0;
  for (const Vec<Dim>& a : v) {
    sum += a;
    mag += a.norm();
  }
  double part[static_cast<std::size_t>(Dim) + 2];
  part[0] = static_cast<double>(v.size());
  for (int k = 0; k < Dim; ++k) part[1 + k] = sum(k);
  part[Dim + 1] = mag;
  red.sum(part, Dim + 2);
  VectorStats st;
  st.count = static_cast<long>(part[0]);
  if (st.count == 0) return st;
  for (int k = 0; k < Dim; ++k) sum(k) = part[1 + k];
  const double nn = part[0];
  st.abs_mean = (sum / nn).norm();
  st.mean_mag = part[Dim + 1] / nn;
  double var = 0;
  for (const Vec<Dim>& a : v) var += (a.norm() - st.mean_mag) * (a.norm() - st.mean_mag);
  red.sum(&var, 1);
  st.std_mag = std::sqrt(var / nn);
  return st;
}

/// Statistics of a set of scalars (as 1-vectors).
inline VectorStats scalar_stats(const std::vector<double>& v,
                                const StatsReduction& red = serial_reduction()) {
  std::vector<Eigen::Matrix<double, 1, 1>> w(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) w[k](0) = v[k];
  return vector_stats<1>(w, red);
}

/// The rolling statistics of a state (seed Tables 1 and 2, rows a–i, and more).
/// Normalisations (|dε|, so the rates are positive whatever the loading sign): rolling
/// (Types 2, 3: lengths) by D̄ |dε|; twist and Type 1 (rotations) by |dε|. For rates (velocities
/// in), dε is a strain rate.
struct RollingStats {
  VectorStats type3;         ///< Type 3 rolling du^roll,3 / (D̄|dε|)
  VectorStats type2;         ///< Type 2 rolling vector (rollkin's geometric basis) / (D̄|dε|)
  double t2t3_max = 0;       ///< max over contacts of |T2 + T3| / (D̄|dε|)
  double t2t3_mean = 0;      ///< mean over contacts of |T2 + T3| / (D̄|dε|)
  double t2t3_rel = 0;       ///< Σ|T2 + T3| / Σ|T3| (relative disagreement; 0 if no rolling)
  /// Σ|T3| / Σ R_eff|T1 × n|: 1 for disks and spheres up to the sliding coupling of theory
  /// §3.6 (exactly 1 without sliding or for equal radii); 0 if no rolling.
  double t3_t1_ratio = 0;
  /// The angle between T2 and −T3 in degrees, averaged with the weights |T3| (0 for disks and
  /// spheres up to O(δ/ρ), theory §4.1; in 2D each contact's angle is 0 or 180°).
  double t2t3_angle = 0;
  VectorStats twist;         ///< 3D only: dθ^rel·n / |dε| (count = 0 in 2D)
  VectorStats type1;         ///< dθ^rel×n / |dε| (2D: its length is |dθ^rel|)
  double fast_fraction = 0;  ///< fraction of contacts with |du^roll,3| > 5 D̄|dε|
  double slow_fraction = 0;  ///< fraction of contacts with |du^roll,3| < 0.5 D̄|dε|
  long not_ok = 0;           ///< contacts where some rollkin call reported a status != ok
};

/// Rolling statistics over the measured contacts of a state with mean diameter D̄ and strain
/// increment (or rate) d_eps. Each measure enters over the contacts where it was computed.
/// `measures` may be one part of the contacts (one MPI rank's); `red` then combines the parts
/// (a collective: every part calls this function).
template <int Dim>
RollingStats rolling_stats(const std::vector<ContactMeasures<Dim>>& measures,
                           double mean_diameter, double d_eps,
                           const StatsReduction& red = serial_reduction()) {
  RollingStats r;
  const double len_scale = mean_diameter * std::abs(d_eps);  // D̄|dε|
  const double rot_scale = std::abs(d_eps);                  // |dε|
  std::vector<Vec<Dim>> t3, t2, t1;
  std::vector<double> tw;
  t3.reserve(measures.size());
  t2.reserve(measures.size());
  t1.reserve(measures.size());
  if constexpr (Dim == 3) tw.reserve(measures.size());
  double sum_diff = 0, sum_t3 = 0;
  double sum_t3_r = 0, sum_t1_r = 0, sum_angle = 0, sum_t3_angle = 0;  // the shape diagnostics
  long both = 0, fast = 0, slow = 0;
  for (const ContactMeasures<Dim>& m : measures) {
    if (!m.ok()) ++r.not_ok;
    if (!m.geometry_ok) continue;
    if constexpr (Dim == 3) tw.push_back(m.twist / rot_scale);
    t1.push_back(m.type1_x_n / rot_scale);
    if (m.type3_ok) {
      const Vec<Dim> v = m.type3 / len_scale;
      t3.push_back(v);
      fast += v.norm() > 5.0;
      slow += v.norm() < 0.5;
    }
    if (m.type2_ok) t2.push_back(m.type2 / len_scale);
    if (m.type3_ok && m.type2_ok) {
      const double d = (m.type2 + m.type3).norm() / len_scale;
      r.t2t3_max = std::max(r.t2t3_max, d);
      sum_diff += d;
      sum_t3 += m.type3.norm() / len_scale;
      ++both;
      const double a3 = m.type3.norm(), a2 = m.type2.norm();
      if (a3 > 0 && a2 > 0) {  // 2 atan2(|â − b̂|, |â + b̂|): the angle, accurate at 0 and π
        const Vec<Dim> u = m.type2 / a2, w = -m.type3 / a3;
        sum_angle += a3 / len_scale * 2 * std::atan2((u - w).norm(), (u + w).norm());
        sum_t3_angle += a3 / len_scale;
      }
    }
    if (m.type3_ok && std::isfinite(m.r_eff)) {
      sum_t3_r += m.type3.norm() / len_scale;
      sum_t1_r += m.r_eff * m.type1_x_n.norm() / len_scale;
    }
  }
  double part[10] = {static_cast<double>(both), static_cast<double>(fast),
                     static_cast<double>(slow), sum_diff, sum_t3, static_cast<double>(r.not_ok),
                     sum_t3_r, sum_t1_r, sum_angle, sum_t3_angle};
  red.sum(part, 10);
  red.max(&r.t2t3_max, 1);
  r.not_ok = static_cast<long>(part[5]);
  r.type3 = vector_stats<Dim>(t3, red);
  r.type2 = vector_stats<Dim>(t2, red);
  if constexpr (Dim == 3) r.twist = scalar_stats(tw, red);
  r.type1 = vector_stats<Dim>(t1, red);
  r.t2t3_mean = part[0] > 0 ? part[3] / part[0] : 0.0;
  r.t2t3_rel = part[4] > 0 ? part[3] / part[4] : 0.0;
  r.t3_t1_ratio = part[7] > 0 ? part[6] / part[7] : 0.0;
  r.t2t3_angle = part[9] > 0 ? part[8] / part[9] * (180 / M_PI) : 0.0;
  r.fast_fraction = r.type3.count == 0 ? 0.0 : part[1] / double(r.type3.count);
  r.slow_fraction = r.type3.count == 0 ? 0.0 : part[2] / double(r.type3.count);
  return r;
}

/// Number of contacts of each of n particles; `contacts` are records with particle indices
/// i and j (each a valid index below n).
template <class Contact>
std::vector<int> contact_counts(std::size_t n, const std::vector<Contact>& contacts) {
  std::vector<int> count(n, 0);
  for (const Contact& c : contacts) {
    ++count[static_cast<std::size_t>(c.i)];
    ++count[static_cast<std::size_t>(c.j)];
  }
  return count;
}

/// The fabric counts of a state (seed Tables 1 and 2, the first rows).
struct Fabric {
  long contacts = 0;                  ///< M
  long particles = 0;                 ///< N
  long effective_particles = 0;       ///< N̄: particles with >= 2 contacts
  double coordination = 0;            ///< 2M/N
  double effective_coordination = 0;  ///< 2M/N̄
};

/// Fabric from the totals M, N and N̄ over all parts (already reduced): part = {M, N, N̄}.
inline Fabric fabric_from_totals(const double part[3]) {
  Fabric r;
  r.contacts = static_cast<long>(part[0]);
  r.particles = static_cast<long>(part[1]);
  r.effective_particles = static_cast<long>(part[2]);
  const double m2 = 2.0 * static_cast<double>(r.contacts);
  r.coordination = r.particles > 0 ? m2 / static_cast<double>(r.particles) : 0.0;
  r.effective_coordination =
      r.effective_particles > 0 ? m2 / static_cast<double>(r.effective_particles) : 0.0;
  return r;
}

/// Fabric of `contacts` contacts among the n particles whose contact numbers are count[0..n).
/// For a split set (MPI), each part passes its own contacts and particles (each counted once
/// over all parts, count including the part's contacts with other parts' particles) and `red`
/// combines them.
inline Fabric fabric_from_counts(long contacts, const int* count, std::size_t n,
                                 const StatsReduction& red = serial_reduction()) {
  long effective = 0;
  for (std::size_t k = 0; k < n; ++k) effective += (count[k] >= 2);
  double part[3] = {static_cast<double>(contacts), static_cast<double>(n),
                    static_cast<double>(effective)};
  red.sum(part, 3);
  return fabric_from_totals(part);
}

/// Fabric of n particles with these contacts (records with indices i and j).
template <class Contact>
Fabric fabric(std::size_t n, const std::vector<Contact>& contacts) {
  const std::vector<int> count = contact_counts(n, contacts);
  return fabric_from_counts(static_cast<long>(contacts.size()), count.data(), n);
}

}  // namespace dem

#pragma once
/// @file measure.hpp
/// @brief The measuring half of the analysis: rollkin's measures at one contact of two disks or
/// spheres, and their statistics over the contacts of a state. No file output, and nothing of
/// the driver's engine: the input of a contact is plain data (centres, radii, the motion of the
/// pair) that any code can fill: the driver through analysis.hpp, a LAMMPS dump reader, an
/// in-situ LAMMPS compute.
///
/// Contact geometry (the choices made here, applied identically to every contact):
/// - p and q are the two particles; x_q is the centre of the image of q that touches p (its
///   periodic shift included); the reference points are the centres.
/// - normal, overlap and contact point are those of pair_geometry.hpp (the driver's contact law
///   uses the same rule): n = (x_q − x_p)/|x_q − x_p| outward from p, δ = r_p + r_q − |x_q − x_p|,
///   x^c = x_p + (r_p − δ/2) n, mid-way in the overlap. The lever arms r^p = (r_p − δ/2) n and
///   r^q = −(r_q − δ/2) n then differ from the curvature radii by δ/2, so Type 2 = −Type 3 only
///   up to O(δ/r) (theory §4); the tables report that difference.
/// - curvatures K = −P/r of spheres (theory §1, §3.6): the measures are rollkin's closed forms for
///   spheres and disks (`make_sphere_contact_at` on this contact point, spheres.hpp), equal to the
///   general path's with K^p = sphere_curvature(r_p, n), K^q = sphere_curvature(r_q, n) to rounding.
/// - a contact with overlap δ < −10⁻³ (r_p + r_q) is flagged "geometry:separated" (not measured).
/// - motion: displacements du and rotations dθ of both particles over an increment (2D: dθ a
///   scalar about e3); q's are those of its touching image (in a deforming periodic cell the
///   image also moves with the cell). Every measure is linear in the motion, so velocities and
///   spins in give rates out.
///
/// Users: the driver (analysis.hpp), the dump analyser (examples/analyze) and the in-situ LAMMPS
/// compute (examples/lammps). Each fills ContactInput and calls measure_contact, the one place
/// where the library is called per contact. The statistics take a StatsReduction, which sums
/// their partial sums over the parts of a distributed contact set (MPI ranks); the default sums
/// nothing, so a serial caller gets the plain two-pass statistics.
#include "pair_geometry.hpp"
#include "types.hpp"

#include <rollkin/rollkin.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace dem {

/// A contact whose gap exceeds this fraction of r_p + r_q is reported as "geometry:separated"
/// (status != ok) and left out of the statistics: the particles do not touch, which points to a
/// wrong image vector in the contact list.
inline constexpr double kSeparatedTolerance = 1e-3;

/// Which optional measures measure_contact computes.
struct MeasureOptions {
  bool type2 = true;   ///< the Type 2 vector (and its status)
  bool modes = false;  ///< the mode coordinates (decompose: Type 3 rolling, Option C, tangent_basis(n))
};

/// Number of mode coordinates: 12 in 3D, 6 in 2D (theory §6, §8).
template <int Dim>
inline constexpr int mode_count = Dim == 3 ? 12 : 6;

/// Names of the mode coordinates, in the order of rollkin's decompose (`rollkin::mode_names`).
template <int Dim>
const std::vector<std::string>& mode_names() {
  static const std::vector<std::string> names = [] {
    const auto a = rollkin::mode_names<Dim>();
    return std::vector<std::string>(a.begin(), a.end());
  }();
  return names;
}

/// What the measures need at one contact (see the file comment).
template <int Dim>
struct ContactInput {
  Vec<Dim> x_p = Vec<Dim>::Zero();       ///< centre of p
  Vec<Dim> x_q = Vec<Dim>::Zero();       ///< centre of q's image touching p
  double r_p = 0, r_q = 0;               ///< radii
  Vec<Dim> du_p = Vec<Dim>::Zero();      ///< displacement (or velocity) of p's centre
  Vec<Dim> du_q = Vec<Dim>::Zero();      ///< the same for q's image
  Rot<Dim> dtheta_p = Rot<Dim>::Zero();  ///< rotation (or spin) of p
  Rot<Dim> dtheta_q = Rot<Dim>::Zero();  ///< rotation (or spin) of q
};

/// Every rollkin measure at one contact (raw, not normalised).
template <int Dim>
struct ContactMeasures {
  Vec<Dim> x_p = Vec<Dim>::Zero();               ///< centre of p
  Vec<Dim> x_q = Vec<Dim>::Zero();               ///< centre of q's image touching p
  Vec<Dim> n = Vec<Dim>::Zero();                 ///< unit normal, outward from p
  Vec<Dim> x_c = Vec<Dim>::Zero();               ///< contact point (mid-overlap)
  double overlap = 0;                            ///< δ = r_p + r_q − |l|
  double def_n = NAN;                            ///< n·du^def (> 0: surfaces separate)
  Vec<Dim> def_t = Vec<Dim>::Constant(NAN);      ///< P du^def (tangential deformation, sliding)
  Vec<Dim> type1_x_n = Vec<Dim>::Constant(NAN);  ///< Type 1 rolling × n = dθ^rel × n
  double twist = NAN;                            ///< dθ^rel·n (3D only; NaN in 2D)
  Vec<Dim> type2 = Vec<Dim>::Constant(NAN);      ///< Type 2 vector (rollkin's geometric basis)
  Vec<Dim> type3 = Vec<Dim>::Constant(NAN);      ///< Type 3 rolling du^roll,3
  /// Mode coordinates (MeasureOptions::modes; NaN otherwise) on the basis (t1, n × t1).
  Eigen::Matrix<double, mode_count<Dim>, 1> modes =
      Eigen::Matrix<double, mode_count<Dim>, 1>::Constant(NAN);
  Vec<Dim> t1 = Vec<Dim>::Constant(NAN);         ///< first tangent of the modes' basis
  bool geometry_ok = false;                      ///< contact built (n defined, make_sphere_contact_at ok)
  bool type2_ok = false;                         ///< Type 2 computed, status ok
  bool type3_ok = false;
  bool modes_ok = false;                         ///< modes computed, status ok
  bool type2_wanted = true;                      ///< MeasureOptions::type2 of the call
  bool modes_wanted = false;                     ///< MeasureOptions::modes of the call
  std::string status = "ok";  ///< "ok", or the first failure as "<step>:<status>"
  /// Every measure asked for was computed.
  bool ok() const {
    return geometry_ok && type3_ok && (type2_ok || !type2_wanted) && (modes_ok || !modes_wanted);
  }
};

/// Computes every rollkin measure at one contact (see the file comment for the geometry).
/// Never throws for degenerate geometry: failures are reported in `status`. Type 2 (unless
/// switched off) and the modes (if switched on) follow `opt`.
template <int Dim>
ContactMeasures<Dim> measure_contact(const ContactInput<Dim>& in, const MeasureOptions& opt = {}) {
  static_assert(Dim == 2 || Dim == 3, "Dim must be 2 or 3");
  ContactMeasures<Dim> out;
  out.type2_wanted = opt.type2;
  out.modes_wanted = opt.modes;
  out.x_p = in.x_p;
  out.x_q = in.x_q;
  const Vec<Dim> l = out.x_q - out.x_p;
  const double len = l.norm();
  const double ri = in.r_p, rj = in.r_q;
  out.overlap = overlap(ri, rj, len);
  if (!(len > 0) || !(ri > 0) || !(rj > 0)) {
    out.status = "geometry:coincident_or_bad_radius";
    return out;
  }
  const PairGeometry<Dim> g = pair_geometry<Dim>(l / len, len, ri, rj);
  out.n = g.n;
  if (out.overlap < -kSeparatedTolerance * (ri + rj)) {
    out.status = "geometry:separated";  // not touching: most likely a wrong image vector
    return out;
  }
  out.x_c = g.contact_point(out.x_p);
  // Spheres/disks: rollkin's closed forms (spheres.hpp, theory §3.6), on this contact point.
  const auto contact = rollkin::make_sphere_contact_at(out.x_p, out.x_q, ri, rj, out.x_c);
  if (!contact.ok()) {
    out.status = std::string("sphere_contact:") + rollkin::status_name(contact.status());
    return out;
  }
  out.geometry_ok = true;
  const auto& geo = contact.value();
  const rollkin::PairMotion<double, Dim> m{in.du_p, in.du_q, in.dtheta_p, in.dtheta_q};
  out.def_n = rollkin::normal_deformation(geo, m);
  out.def_t = rollkin::tangential_deformation(geo, m);
  out.type1_x_n = rollkin::rolling_type1_cross_n(geo, m);      // 2D: dθ^rel perp(n)
  if constexpr (Dim == 3) out.twist = rollkin::twist(geo, m);  // no twist in 2D
  const auto t3 = rollkin::rolling_type3(geo, m);
  out.type3_ok = t3.ok();
  if (t3.ok())
    out.type3 = t3.value();
  else if (out.status == "ok")
    out.status = std::string("type3:") + rollkin::status_name(t3.status());
  if (opt.type2) {
    const auto t2 = rollkin::rolling_type2_vector(geo, m);
    out.type2_ok = t2.ok();
    if (t2.ok())
      out.type2 = t2.value();
    else if (out.status == "ok")
      out.status = std::string("type2:") + rollkin::status_name(t2.status());
  }
  if (opt.modes) {
    const auto y = rollkin::decompose(geo, m);
    out.modes_ok = y.ok();
    if (y.ok()) {
      out.modes = y.value().y;
      out.t1 = y.value().basis.matrix.col(0);
    } else if (out.status == "ok") {
      out.status = std::string("modes:") + rollkin::status_name(y.status());
    }
  }
  return out;
}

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
    }
  }
  double part[6] = {static_cast<double>(both), static_cast<double>(fast),
                    static_cast<double>(slow), sum_diff, sum_t3, static_cast<double>(r.not_ok)};
  red.sum(part, 6);
  red.max(&r.t2t3_max, 1);
  r.not_ok = static_cast<long>(part[5]);
  r.type3 = vector_stats<Dim>(t3, red);
  r.type2 = vector_stats<Dim>(t2, red);
  if constexpr (Dim == 3) r.twist = scalar_stats(tw, red);
  r.type1 = vector_stats<Dim>(t1, red);
  r.t2t3_mean = part[0] > 0 ? part[3] / part[0] : 0.0;
  r.t2t3_rel = part[4] > 0 ? part[3] / part[4] : 0.0;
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

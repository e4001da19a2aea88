#pragma once
// DEM engine of the example driver: particles in a homogeneously deforming periodic cell,
// Verlet neighbour list with contact history, linear spring-dashpot contacts with an objective
// tangential history, velocity-Verlet integration. One code for Dim = 2 (disks) and 3 (spheres).
//
// Conventions (see docs/driver.md):
// - The cell matrix H has the cell edges as columns; a point with fractional coordinates s sits
//   at x = H s. Particle j's image touching i sits at x[j] + H * image.
// - Velocities v are *fluctuations* about the affine field L x with L = dH/dt H^-1; the total
//   velocity of a particle (or of an image) is v + L x.
// - For a contact entry (i, j, image): l = x[j] + H image - x[i], n = l/|l| (from i to j), the
//   contact point lies on the segment at a_i = R_i - delta/2 from i and a_j = R_j - delta/2
//   from j (a_i + a_j = |l|, so a rigid motion of the pair gives zero sliding velocity).
// - The stored force is the force on j from i (normal part >= 0 along n: no cohesion).
#include "snapshot.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dem {

/// Tangential spring state: a scalar along t = perp(n) in 2D (frame-attached, hence objective),
/// a vector in the tangent plane in 3D.
template <int Dim>
using Tan = Eigen::Matrix<double, Dim == 2 ? 1 : 3, 1>;

/// Contact law parameters (LAMMPS gran/hooke/history-like).
struct ContactLaw {
  double kn = 1e5;       ///< normal stiffness
  double kt = 1e5;       ///< tangential stiffness
  double mu = 0.5;       ///< Coulomb friction coefficient
  double gamma_n = 200;  ///< normal viscous damping, force = gamma_n * m_eff * v_n (LAMMPS meaning)
  double gamma_t = 100;  ///< tangential viscous damping (not applied while sliding)
};

/// Per-contact history carried by a neighbour-list entry.
template <int Dim>
struct History {
  Tan<Dim> xi = Tan<Dim>::Zero();     ///< tangential spring displacement
  Vec<Dim> n_old = Vec<Dim>::Zero();  ///< normal at the previous step (3D objective update)
  std::int32_t touching = 0;          ///< 1 if in contact at the last force evaluation
  std::int32_t sliding = 0;           ///< 1 if at the Coulomb limit
};

/// Result of one contact evaluation.
template <int Dim>
struct ContactForce {
  Vec<Dim> f = Vec<Dim>::Zero();  ///< force on j from i
  Rot<Dim> ti = Rot<Dim>::Zero(); ///< torque on i
  Rot<Dim> tj = Rot<Dim>::Zero(); ///< torque on j
  double fn = 0;                  ///< normal force magnitude
};

namespace detail {
inline double cross2(const Vec<2>& a, const Vec<2>& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vec<2> perp(const Vec<2>& a) { return Vec<2>(-a.y(), a.x()); }
}  // namespace detail

/// One contact evaluation, updating the history in place.
/// @param l   branch vector x_j(image) - x_i, with |l| < ri + rj (caller checks)
/// @param dv  v_j + L x_j(image) - (v_i + L x_i): relative velocity of the centres
/// @param wi, wj angular velocities
#if defined(__GNUC__)
#define DEM_INLINE inline __attribute__((always_inline))
#else
#define DEM_INLINE inline
#endif

template <int Dim>
DEM_INLINE void contact_force(const Vec<Dim>& l, double r, double ri, double rj, const Vec<Dim>& dv,
                          const Rot<Dim>& wi, const Rot<Dim>& wj, double meff,
                          const ContactLaw& law, double dt, History<Dim>& h,
                          ContactForce<Dim>& out) {
  const double inv_r = 1.0 / r;
  const Vec<Dim> n = l * inv_r;
  const double delta = ri + rj - r;
  const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
  double fn_mag;
  if constexpr (Dim == 2) {
    const Vec<2> t = detail::perp(n);
    const double arm_w = ai * wi(0) + aj * wj(0);
    // contact-point relative velocity: dv + wj x (-aj n) - wi x (ai n) = dv - (ai wi + aj wj) t
    const double vn = dv.dot(n);
    const double vt = dv.dot(t) - arm_w;
    fn_mag = std::max(0.0, law.kn * delta - law.gamma_n * meff * vn);
    if (!h.touching) h.xi(0) = 0;
    h.xi(0) += vt * dt;
    double ft = -law.kt * h.xi(0);
    const double fmax = law.mu * fn_mag;
    h.sliding = 0;
    if (std::abs(ft) > fmax) {
      ft = std::copysign(fmax, ft);
      h.xi(0) = -ft / law.kt;
      h.sliding = 1;
    } else {
      ft -= law.gamma_t * meff * vt;
      if (std::abs(ft) > fmax) ft = std::copysign(fmax, ft);
    }
    out.f = fn_mag * n + ft * t;
    out.ti(0) = -ai * ft;
    out.tj(0) = -aj * ft;
  } else {
    const Vec<3> arm_w = ai * wi + aj * wj;
    const Vec<3> vc = dv - arm_w.cross(n);
    const double vn = vc.dot(n);
    const Vec<3> vt = vc - vn * n;
    fn_mag = std::max(0.0, law.kn * delta - law.gamma_n * meff * vn);
    if (h.touching) {
      // Objective update: rotate the stored spring with the contact frame, by the rotation
      // vector dphi = (rotation of the normal) + (mean spin about it) dt, using the Cayley
      // form R x = x + 2/(1+|a|^2) (a x x + a x (a x x)), a = dphi/2, which is exactly
      // orthogonal (|xi| kept to round-off, no sqrt); then drop the O(dphi^3) normal
      // component left because the Cayley angle differs from |dphi| at third order (this
      // changes |xi| only at O(dphi^6)). A rigidly rotating pair keeps |xi| and turns it with
      // the pair.
      const Vec<3> a = 0.5 * (h.n_old.cross(n) + (0.5 * dt * (wi + wj).dot(n)) * n);
      const Vec<3> ax = a.cross(h.xi);
      Vec<3> x = h.xi + (2.0 / (1.0 + a.squaredNorm())) * (ax + a.cross(ax));
      h.xi = x - x.dot(n) * n;
    } else {
      h.xi.setZero();
    }
    h.n_old = n;
    h.xi += vt * dt;
    Vec<3> ft = -law.kt * h.xi;
    const double fmax = law.mu * fn_mag;
    const double fs2 = ft.squaredNorm();
    h.sliding = 0;
    if (fs2 > fmax * fmax) {
      const double s = fmax / std::sqrt(fs2);
      ft *= s;
      h.xi *= s;
      h.sliding = 1;
    } else {
      ft -= law.gamma_t * meff * vt;
      const double f2 = ft.squaredNorm();
      if (f2 > fmax * fmax) ft *= fmax / std::sqrt(f2);
    }
    out.f = fn_mag * n + ft;
    const Vec<3> nft = n.cross(ft);
    out.ti = -ai * nft;
    out.tj = -aj * nft;
  }
  out.fn = fn_mag;
  h.touching = 1;
}

/// Number of lattice images a list entry can refer to: shifts in {-1, 0, 1}^Dim.
template <int Dim>
constexpr int kImages = Dim == 2 ? 9 : 27;

/// Lattice shift of image code c = sum_d (shift_d + 1) 3^d.
template <int Dim>
inline Vec<Dim> image_of_code(int c) {
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d, c /= 3) v(d) = c % 3 - 1;
  return v;
}
template <int Dim>
inline int code_of_image(const Vec<Dim>& img) {
  int c = 0;
  for (int d = Dim - 1; d >= 0; --d) c = 3 * c + static_cast<int>(img(d)) + 1;
  return c;
}

/// A neighbour-list entry: pair (i, j > i) with a fixed image shift and its history. Kept
/// small (the force loop streams through all entries every step); the force on j and the
/// torque on j live in System::jside at position `slot` (the incidence order of j).
template <int Dim>
struct Entry {
  std::int32_t j = 0;
  std::int32_t slot = 0;  ///< index of this pair's j side in System::jside
  double meff = 0;        ///< m_i m_j / (m_i + m_j)
  History<Dim> h;
  std::int32_t code = code_of_image<Dim>(Vec<Dim>::Zero());  ///< image code of j
  Vec<Dim> image() const { return image_of_code<Dim>(code); }
};

/// The j side of a pair's action, stored in the order particles gather them.
template <int Dim>
struct JSide {
  Vec<Dim> f = Vec<Dim>::Zero();  ///< force on j from i (zero if not touching)
  Rot<Dim> t = Rot<Dim>::Zero();  ///< torque on j (zero if not touching)
};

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
  std::vector<Entry<Dim>> entries;       ///< neighbour list (rows by i)
  std::vector<std::int32_t> row;         ///< entries of i: [row[i], row[i+1])
  std::vector<std::int32_t> inc_row;    ///< j sides of particle p: jside[inc_row[p] .. inc_row[p+1])
  std::vector<JSide<Dim>> jside;         ///< per entry, at Entry::slot (incidence order of j)
  std::vector<V> x_build;                ///< positions at the last list build
  M H_build = M::Identity();
  std::int64_t builds = 0;

  // ---- parameters ----
  ContactLaw law;
  double dt = 1e-4;
  double skin = 0.2;
  double drag = 0;  ///< global viscous damping rate on fluctuating velocity and spin (1/time)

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
    return s;
  }
  double max_radius() const { return *std::max_element(rad.begin(), rad.end()); }
  double min_mass() const { return *std::min_element(mass.begin(), mass.end()); }

  /// Add a particle of radius r and density rho at x0.
  void add(const V& x0, double r, double rho) {
    const double m = Dim == 2 ? rho * M_PI * r * r : rho * 4.0 / 3.0 * M_PI * r * r * r;
    const double I = Dim == 2 ? 0.5 * m * r * r : 0.4 * m * r * r;
    x.push_back(x0);
    v.push_back(V::Zero());
    f.push_back(V::Zero());
    w.push_back(R::Zero());
    t.push_back(R::Zero());
    rad.push_back(r);
    mass.push_back(m);
    inv_m.push_back(1.0 / m);
    inv_I.push_back(1.0 / I);
  }

  /// Reorder particles along bins (cache locality). Drops the neighbour list (history lost).
  void spatial_sort() {
    const std::size_t n = size();
    const M Hi = H.inverse();
    const int nb = 64;
    std::vector<std::int64_t> key(n);
    for (std::size_t i = 0; i < n; ++i) {
      V s = Hi * x[i];
      std::int64_t k = 0;
      for (int d = Dim - 1; d >= 0; --d) {
        double sd = s(d) - std::floor(s(d));
        auto b = static_cast<std::int64_t>(sd * nb);
        b = std::clamp<std::int64_t>(b, 0, nb - 1);
        // serpentine ordering keeps consecutive bins adjacent
        k = k * nb + b;
      }
      key[i] = k;
    }
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), std::size_t(0));
    std::stable_sort(perm.begin(), perm.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    auto apply = [&](auto& vec) {
      auto old = vec;
      for (std::size_t k = 0; k < n; ++k) vec[k] = old[perm[k]];
    };
    apply(x); apply(v); apply(f); apply(w); apply(t);
    apply(rad); apply(mass); apply(inv_m); apply(inv_I);
    entries.clear();
    row.clear();
  }

  /// Smallest perpendicular width of the cell.
  V widths() const {
    const M Hi = H.inverse();
    V wd;
    for (int d = 0; d < Dim; ++d) wd(d) = 1.0 / Hi.row(d).norm();
    return wd;
  }
  double list_cutoff() const { return 2 * max_radius() + skin; }

  /// Build the Verlet list (pairs closer than R_i + R_j + skin), wrapping positions into the
  /// cell and carrying the contact history of surviving pairs over.
  void build_list() {
    const std::size_t n = size();
    const M Hi = H.inverse();
    const double cut = list_cutoff();
    const V wd = widths();
    Eigen::Matrix<int, Dim, 1> nb;
    for (int d = 0; d < Dim; ++d) {
      nb(d) = static_cast<int>(std::floor(wd(d) / cut));
      // 1 or 2 bins across still work: the three unwrapped neighbour bins map to distinct
      // (bin, image) pairs, and a pair may then appear with two images (two real contacts)
      if (nb(d) < 1)
        throw std::runtime_error(
            "cell thinner than the neighbour cutoff (largest diameter + skin): use more "
            "particles or a smaller final strain");
    }
    // wrap into the cell, remembering the lattice shift of each particle
    std::vector<V> s(n);
    std::vector<V> shift(n);
    for (std::size_t i = 0; i < n; ++i) {
      V si = Hi * x[i];
      V sh;
      for (int d = 0; d < Dim; ++d) {
        sh(d) = std::floor(si(d));
        si(d) -= sh(d);
        if (si(d) >= 1.0) { si(d) -= 1.0; sh(d) += 1.0; }
        if (si(d) < 0.0) { si(d) = 0.0; }
      }
      s[i] = si;
      shift[i] = sh;
      x[i] = H * si;
    }
    // bins
    std::size_t nbins = 1;
    for (int d = 0; d < Dim; ++d) nbins *= static_cast<std::size_t>(nb(d));
    std::vector<std::int32_t> bin_of(n), head(nbins + 1, 0), items(n);
    std::vector<Eigen::Matrix<int, Dim, 1>> cell_of(n);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Matrix<int, Dim, 1> c;
      std::size_t b = 0;
      for (int d = Dim - 1; d >= 0; --d) {
        c(d) = std::min(nb(d) - 1, static_cast<int>(s[i](d) * nb(d)));
        b = b * static_cast<std::size_t>(nb(d)) + static_cast<std::size_t>(c(d));
      }
      cell_of[i] = c;
      bin_of[i] = static_cast<std::int32_t>(b);
      ++head[b + 1];
    }
    for (std::size_t b = 0; b < nbins; ++b) head[b + 1] += head[b];
    {
      std::vector<std::int32_t> fill(head.begin(), head.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        items[static_cast<std::size_t>(fill[static_cast<std::size_t>(bin_of[i])]++)] =
            static_cast<std::int32_t>(i);
    }
    // candidate pairs per row, in parallel (each row independent => deterministic)
    std::vector<std::vector<Entry<Dim>>> rows(n);
    const auto& old_entries = entries;
    const auto& old_row = row;
    const bool have_old = old_row.size() == n + 1;
    const double sk = skin;
    const int nstencil = Dim == 2 ? 9 : 27;
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      auto& out = rows[i];
      for (int st = 0; st < nstencil; ++st) {
        int code = st;
        Eigen::Matrix<int, Dim, 1> c;
        V img = V::Zero();
        std::size_t b = 0;
        for (int d = 0; d < Dim; ++d) {
          const int off = code % 3 - 1;
          code /= 3;
          c(d) = cell_of[i](d) + off;
          if (c(d) < 0) { c(d) += nb(d); img(d) = -1; }
          else if (c(d) >= nb(d)) { c(d) -= nb(d); img(d) = 1; }
        }
        for (int d = Dim - 1; d >= 0; --d)
          b = b * static_cast<std::size_t>(nb(d)) + static_cast<std::size_t>(c(d));
        for (auto k = head[b]; k < head[b + 1]; ++k) {
          const auto j = static_cast<std::size_t>(items[static_cast<std::size_t>(k)]);
          if (j <= i) continue;
          const V l = H * (s[j] + img - s[i]);
          const double rc = rad[i] + rad[j] + sk;
          if (l.squaredNorm() < rc * rc) {
            Entry<Dim> e;
            e.j = static_cast<std::int32_t>(j);
            e.code = code_of_image<Dim>(img);
            e.meff = mass[i] * mass[j] / (mass[i] + mass[j]);
            out.push_back(e);
          }
        }
      }
      std::sort(out.begin(), out.end(), [](const Entry<Dim>& a, const Entry<Dim>& b) {
        if (a.j != b.j) return a.j < b.j;
        return a.code < b.code;
      });
      // carry history over: old image (before this wrap) maps to image + shift_j - shift_i
      if (have_old) {
        auto k = old_row[i];
        const auto kend = old_row[i + 1];
        for (auto& e : out) {
          while (k < kend && old_entries[static_cast<std::size_t>(k)].j < e.j) ++k;
          for (auto k2 = k; k2 < kend && old_entries[static_cast<std::size_t>(k2)].j == e.j;
               ++k2) {
            const auto& o = old_entries[static_cast<std::size_t>(k2)];
            const V img_old = o.image() + shift[static_cast<std::size_t>(e.j)] - shift[i];
            if ((img_old - e.image()).cwiseAbs().maxCoeff() < 0.5) {
              e.h = o.h;
              break;
            }
          }
        }
      }
    }
    // flatten
    std::vector<std::int32_t> new_row(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      new_row[i + 1] = new_row[i] + static_cast<std::int32_t>(rows[i].size());
    std::vector<Entry<Dim>> new_entries(static_cast<std::size_t>(new_row[n]));
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      std::copy(rows[i].begin(), rows[i].end(),
                new_entries.begin() + new_row[i]);
    }
    entries.swap(new_entries);
    row.swap(new_row);
    // incidence of j sides (ascending entry index => deterministic order): entry k writes its
    // j side to jside[slot], so each particle gathers its j sides from one contiguous range
    inc_row.assign(n + 1, 0);
    for (const auto& e : entries) ++inc_row[static_cast<std::size_t>(e.j) + 1];
    for (std::size_t p = 0; p < n; ++p) inc_row[p + 1] += inc_row[p];
    {
      std::vector<std::int32_t> fill(inc_row.begin(), inc_row.end() - 1);
      for (auto& e : entries) e.slot = fill[static_cast<std::size_t>(e.j)]++;
    }
    jside.assign(entries.size(), JSide<Dim>{});
    // (all zero: compute_forces, which always follows a build, fills the touching ones)
    x_build = x;
    H_build = H;
    ++builds;
  }

  /// True if some pair may have come closer than its list distance since the last build.
  bool list_stale() const {
    if (row.size() != size() + 1) return true;
    const M F = H * H_build.inverse();
    const double eps = (F - M::Identity()).norm();
    const std::size_t n = size();
    double dmax2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const V d = x[i] - F * x_build[i];
      dmax2 = std::max(dmax2, d.squaredNorm());
    }
    return 2 * std::sqrt(dmax2) + eps * list_cutoff() >= skin;
  }

  /// Contact forces, torques, stress and diagnostics at the current positions and velocities.
  void compute_forces() {
    const std::size_t n = size();
    const M L = Hdot * H.inverse();
    const ContactLaw lw = law;
    const double step = dt;
    const bool want_diag = diag;
    V shift[kImages<Dim>];  // H * image for every image code
    for (int c = 0; c < kImages<Dim>; ++c) shift[c] = H * image_of_code<Dim>(c);
    std::vector<M> blk_stress(kBlocks, M::Zero());
    std::vector<double> blk_fc(kBlocks, 0.0), blk_fi(kBlocks, 0.0);
    std::vector<std::size_t> blk_nc(kBlocks, 0);
    // pass 1: rows (entries owned by i), accumulating i's side directly
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      const std::size_t i0 = n * b / kBlocks, i1 = n * (b + 1) / kBlocks;
      M sig = M::Zero();
      double fc = 0;
      std::size_t nc = 0;
      for (std::size_t i = i0; i < i1; ++i) {
        V fi = V::Zero();
        R ti = R::Zero();
        const V xi = x[i];
        const V vi = v[i];
        const R wi = w[i];
        const double ri = rad[i];
        const auto kend = static_cast<std::size_t>(row[i + 1]);
        for (auto k = static_cast<std::size_t>(row[i]); k < kend; ++k) {
          Entry<Dim>& e = entries[k];
          const auto j = static_cast<std::size_t>(e.j);
          const V l = x[j] + shift[e.code] - xi;
          const double rs = ri + rad[j];
          const double r2 = l.squaredNorm();
          JSide<Dim>& js = jside[static_cast<std::size_t>(e.slot)];
          if (r2 >= rs * rs) {
            if (e.h.touching) {  // write only on change (keeps far pairs' cache lines clean)
              e.h.touching = 0;
              e.h.sliding = 0;
              js = JSide<Dim>{};
            }
            continue;
          }
          const double r = std::sqrt(r2);
          const V dv = v[j] - vi + L * l;
          ContactForce<Dim> c;
          contact_force<Dim>(l, r, ri, rad[j], dv, wi, w[j], e.meff, lw, step, e.h, c);
          js.f = c.f;
          js.t = c.tj;
          fi -= c.f;
          ti += c.ti;
          sig.noalias() += c.f * l.transpose();
          if (want_diag) fc += c.f.norm();
          ++nc;
        }
        f[i] = fi;
        t[i] = ti;
      }
      blk_stress[b] = sig;
      blk_fc[b] = fc;
      blk_nc[b] = nc;
    }
    // pass 2: j sides, gathered in a fixed order
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t bb = 0; bb < static_cast<std::int64_t>(kBlocks); ++bb) {
      const auto b = static_cast<std::size_t>(bb);
      const std::size_t p0 = n * b / kBlocks, p1 = n * (b + 1) / kBlocks;
      double fi_sum = 0;
      for (std::size_t p = p0; p < p1; ++p) {
        V fp = f[p];
        R tp = t[p];
        const auto kend = static_cast<std::size_t>(inc_row[p + 1]);
        for (auto k = static_cast<std::size_t>(inc_row[p]); k < kend; ++k) {
          fp += jside[k].f;  // zero for pairs not in contact
          tp += jside[k].t;
        }
        f[p] = fp;
        t[p] = tp;
        if (want_diag) fi_sum += fp.norm();
      }
      blk_fi[b] = fi_sum;
    }
    M sig = M::Zero();
    if (want_diag) {
      sum_fc = 0;
      sum_fi = 0;
    }
    n_contacts = 0;
    for (std::size_t b = 0; b < kBlocks; ++b) {
      sig += blk_stress[b];
      if (want_diag) {
        sum_fc += blk_fc[b];
        sum_fi += blk_fi[b];
      }
      n_contacts += blk_nc[b];
    }
    stress = 0.5 * (sig + sig.transpose()) / volume();
  }

  /// Mean |net force| per particle relative to the mean contact force.
  double force_imbalance() const {
    if (n_contacts == 0 || sum_fc == 0) return 0;
    return (sum_fi / static_cast<double>(size())) / (sum_fc / static_cast<double>(n_contacts));
  }

  /// First half of a velocity-Verlet step plus the drift and the cell update (with Hdot).
  void first_half() {
    const std::size_t n = size();
    const double h = 0.5 * dt;
    const double damp = 1.0 - h * drag;
    const M Hn = H + dt * Hdot;
    const M A = Hn * H.inverse();
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      v[i] = damp * v[i] + (h * inv_m[i]) * f[i];
      w[i] = damp * w[i] + (h * inv_I[i]) * t[i];
      const V xn = A * (x[i] + dt * v[i]);
      if (acc_du) (*acc_du)[i] += xn - x[i];
      if (acc_rot) (*acc_rot)[i] += dt * w[i];
      x[i] = xn;
    }
    H = Hn;
  }
  /// Second half-kick.
  void second_half() {
    const std::size_t n = size();
    const double h = 0.5 * dt;
    const double damp = 1.0 / (1.0 + h * drag);
#pragma omp parallel for schedule(static) if (parallel())
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      v[i] = damp * (v[i] + (h * inv_m[i]) * f[i]);
      w[i] = damp * (w[i] + (h * inv_I[i]) * t[i]);
    }
  }

  /// One time step: kick, drift + cell deformation (Hdot), list check, forces, kick.
  void step() {
    first_half();
    if (list_stale()) build_list();
    compute_forces();
    second_half();
  }

  /// Make the list valid and the forces consistent with the current state.
  void prepare() {
    diag = true;
    build_list();
    compute_forces();
  }

  /// Number of contacts of each particle (touching entries).
  std::vector<int> contact_counts() const {
    std::vector<int> z(size(), 0);
    for (std::size_t i = 0; i < size(); ++i)
      for (auto k = static_cast<std::size_t>(row[i]); k < static_cast<std::size_t>(row[i + 1]); ++k)
        if (entries[k].h.touching) {
          ++z[i];
          ++z[static_cast<std::size_t>(entries[k].j)];
        }
    return z;
  }
};

}  // namespace dem

#pragma once
// The Verlet neighbour list of the driver: every pair (i, j > i, image) closer than
// R_i + R_j + skin, built from a bin grid in fractional coordinates (sheared cells included),
// with the contact history of surviving pairs carried over, and the test for when it is stale.
// Also where each pair's j side of the force goes (System::compute_forces writes it).
#include "contact_law.hpp"
#include "periodic_cell.hpp"
#include "types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace dem {

/// A neighbour-list entry: pair (i, j > i) with a fixed image shift and its history. Kept
/// small (the force loop streams through all entries every step); the force on j and the
/// torque on j live in NeighbourList::jside at position `slot` (the incidence order of j).
template <int Dim>
struct Entry {  // every field is listed in save_system (system_checkpoint.hpp)
  std::int32_t j = 0;
  std::int32_t slot = 0;  ///< index of this pair's j side in NeighbourList::jside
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

/// Integer bin coordinates.
template <int Dim>
using Bin = Eigen::Matrix<int, Dim, 1>;

/// Bin grid over the fractional coordinates: nb(d) bins along axis d, each at least the list
/// cutoff wide, so a particle's neighbours lie in its bin and the 3^Dim bins around it. One or
/// two bins across still work: the three unwrapped neighbour bins then map to distinct
/// (bin, image) pairs, and a pair may appear with two images (two real contacts).
template <int Dim>
struct BinGrid {
  Bin<Dim> nb;                       ///< bins per axis
  std::vector<Bin<Dim>> bin_of;      ///< bin of each particle
  std::vector<std::int32_t> head;    ///< particles of bin b: items[head[b] .. head[b+1])
  std::vector<std::int32_t> items;

  /// Bins per axis for a cell of these widths; throws if the cell is thinner than the cutoff.
  static Bin<Dim> bins_across(const Vec<Dim>& widths, double cut) {
    Bin<Dim> nb;
    for (int d = 0; d < Dim; ++d) {
      nb(d) = static_cast<int>(std::floor(widths(d) / cut));
      if (nb(d) < 1)
        throw std::runtime_error(
            "cell thinner than the neighbour cutoff (largest diameter + skin): use more "
            "particles or a smaller final strain");
    }
    return nb;
  }
  /// Flat index of bin c (row-major, the last axis slowest).
  std::size_t index(const Bin<Dim>& c) const {
    std::size_t b = 0;
    for (int d = Dim - 1; d >= 0; --d)
      b = b * static_cast<std::size_t>(nb(d)) + static_cast<std::size_t>(c(d));
    return b;
  }
  /// Sorts the particles at fractional coordinates s (in [0, 1)) into the bins.
  void fill(const std::vector<Vec<Dim>>& s) {
    const std::size_t n = s.size();
    std::size_t nbins = 1;
    for (int d = 0; d < Dim; ++d) nbins *= static_cast<std::size_t>(nb(d));
    std::vector<std::size_t> flat(n);
    head.assign(nbins + 1, 0);
    items.resize(n);
    bin_of.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < Dim; ++d)
        bin_of[i](d) = std::min(nb(d) - 1, static_cast<int>(s[i](d) * nb(d)));
      flat[i] = index(bin_of[i]);
      ++head[flat[i] + 1];
    }
    for (std::size_t b = 0; b < nbins; ++b) head[b + 1] += head[b];
    std::vector<std::int32_t> fill(head.begin(), head.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      items[static_cast<std::size_t>(fill[flat[i]]++)] = static_cast<std::int32_t>(i);
  }
};

/// The neighbour list: entries in rows by i, the j sides in incidence order by j, and the
/// positions at the last build (for the staleness test).
template <int Dim>
struct NeighbourList {
  using V = Vec<Dim>;
  using M = Mat<Dim>;

  std::vector<Entry<Dim>> entries;  ///< rows by i
  std::vector<std::int32_t> row;    ///< entries of i: [row[i], row[i+1])
  std::vector<std::int32_t> inc_row;  ///< j sides of particle p: jside[inc_row[p] .. inc_row[p+1])
  std::vector<JSide<Dim>> jside;    ///< per entry, at Entry::slot (incidence order of j)
  std::vector<V> x_build;           ///< positions at the last build
  M H_build = M::Identity();        ///< cell at the last build
  std::int64_t builds = 0;          ///< number of builds so far

  /// Forgets the pairs (and their history); the next staleness test asks for a build.
  void clear() {
    entries.clear();
    row.clear();
  }

  /// Builds the list for cell H: wraps x into the cell, finds the pairs closer than
  /// R_i + R_j + skin (cut = largest diameter + skin sizes the bins) and carries the contact
  /// history of surviving pairs over. Rows are built in parallel if `par` (deterministic).
  void build(const M& H, std::vector<V>& x, const std::vector<double>& rad,
             const std::vector<double>& mass, double skin, double cut, bool par) {
    const std::size_t n = x.size();
    BinGrid<Dim> grid;
    grid.nb = BinGrid<Dim>::bins_across(cell_widths<Dim>(H), cut);
    const Wrapped<Dim> w = wrap_into_cell<Dim>(H, x);
    grid.fill(w.s);
    std::vector<std::vector<Entry<Dim>>> rows(n);
    const bool have_old = row.size() == n + 1;
#pragma omp parallel for schedule(static) if (par)
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      find_pairs(i, grid, H, w.s, rad, mass, skin, rows[i]);
      if (have_old) carry_history(i, w.shift, rows[i]);
    }
    flatten(rows, par);
    assign_slots(n);
    x_build = x;
    H_build = H;
    ++builds;
  }

  /// True if the list was built for n particles.
  bool built_for(std::size_t n) const { return row.size() == n + 1; }
  /// True if some pair may have come closer than its list distance since the last build:
  /// 2 max|x_i - F x_i,build| + |F - I| cut >= skin with F = H H_build^-1.
  bool stale(const M& H, const std::vector<V>& x, double cut, double skin) const {
    const std::size_t n = x.size();
    if (!built_for(n)) return true;
    const M F = H * H_build.inverse();  // as in System::first_half()
    double dmax2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const V d = x[i] - F * x_build[i];
      dmax2 = std::max(dmax2, d.squaredNorm());
    }
    return stale_from(H, dmax2, n, cut, skin);
  }
  /// stale() given dmax2 = max|x_i - F x_i,build|^2 over the n particles.
  bool stale_from(const M& H, double dmax2, std::size_t n, double cut, double skin) const {
    if (!built_for(n)) return true;
    const M F = H * H_build.inverse();
    const double eps = (F - M::Identity()).norm();
    return 2 * std::sqrt(dmax2) + eps * cut >= skin;
  }

 private:
  /// The pairs (i, j > i, image) within R_i + R_j + skin, sorted by j then image code.
  static void find_pairs(std::size_t i, const BinGrid<Dim>& grid, const M& H,
                         const std::vector<V>& s, const std::vector<double>& rad,
                         const std::vector<double>& mass, double skin,
                         std::vector<Entry<Dim>>& out) {
    for (int st = 0; st < kImages<Dim>; ++st) {  // the 3^Dim bins around i's, with their image
      int code = st;
      Bin<Dim> c;
      V img = V::Zero();
      for (int d = 0; d < Dim; ++d) {
        const int off = code % 3 - 1;
        code /= 3;
        c(d) = grid.bin_of[i](d) + off;
        if (c(d) < 0) { c(d) += grid.nb(d); img(d) = -1; }
        else if (c(d) >= grid.nb(d)) { c(d) -= grid.nb(d); img(d) = 1; }
      }
      const std::size_t b = grid.index(c);
      for (auto k = grid.head[b]; k < grid.head[b + 1]; ++k) {
        const auto j = static_cast<std::size_t>(grid.items[static_cast<std::size_t>(k)]);
        if (j <= i) continue;
        const V l = H * (s[j] + img - s[i]);
        const double rc = rad[i] + rad[j] + skin;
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
  }

  /// Copies the history of row i's pairs from the current (old) list: an old image maps to
  /// image + shift_j - shift_i after this wrap.
  void carry_history(std::size_t i, const std::vector<V>& shift,
                     std::vector<Entry<Dim>>& out) const {
    auto k = row[i];
    const auto kend = row[i + 1];
    for (auto& e : out) {
      while (k < kend && entries[static_cast<std::size_t>(k)].j < e.j) ++k;
      for (auto k2 = k; k2 < kend && entries[static_cast<std::size_t>(k2)].j == e.j; ++k2) {
        const auto& o = entries[static_cast<std::size_t>(k2)];
        const V img_old = o.image() + shift[static_cast<std::size_t>(e.j)] - shift[i];
        if ((img_old - e.image()).cwiseAbs().maxCoeff() < 0.5) {
          e.h = o.h;
          break;
        }
      }
    }
  }

  /// Replaces entries and row by the concatenated rows.
  void flatten(const std::vector<std::vector<Entry<Dim>>>& rows, bool par) {
    const std::size_t n = rows.size();
    std::vector<std::int32_t> new_row(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      new_row[i + 1] = new_row[i] + static_cast<std::int32_t>(rows[i].size());
    std::vector<Entry<Dim>> new_entries(static_cast<std::size_t>(new_row[n]));
#pragma omp parallel for schedule(static) if (par)
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      std::copy(rows[i].begin(), rows[i].end(), new_entries.begin() + new_row[i]);
    }
    entries.swap(new_entries);
    row.swap(new_row);
  }

  /// Incidence of the j sides (ascending entry index, hence deterministic): entry k writes its
  /// j side to jside[slot], so each particle gathers its j sides from one contiguous range.
  /// All zero: the force evaluation that follows every build fills the touching ones.
  void assign_slots(std::size_t n) {
    inc_row.assign(n + 1, 0);
    for (const auto& e : entries) ++inc_row[static_cast<std::size_t>(e.j) + 1];
    for (std::size_t p = 0; p < n; ++p) inc_row[p + 1] += inc_row[p];
    std::vector<std::int32_t> fill(inc_row.begin(), inc_row.end() - 1);
    for (auto& e : entries) e.slot = fill[static_cast<std::size_t>(e.j)]++;
    jside.assign(entries.size(), JSide<Dim>{});
  }
};

}  // namespace dem

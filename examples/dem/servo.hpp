#pragma once
// What the compaction servo (protocol.hpp, Run::set_rates) needs to know of the packing: how
// much of the stress it reads follows, within the same step, the cell rate it set.
#include "system.hpp"
#include "types.hpp"

#include <cstddef>

namespace dem {

/// Per axis d, how much of sigma_dd / p0 follows the cell rate L_dd within the same step, per
/// unit rate: the touching pairs' normal dashpots (gamma_n m_eff) and springs (k_n dt) on the
/// affine approach (L l) . n, sum of (gamma_n m_eff + k_n dt) (l_d n_d)^2 / (V p0). The
/// compaction servo's gain is capped by it (Run::set_rates).
template <int Dim>
Vec<Dim> servo_feedthrough(const System<Dim>& s, double p0) {
  Vec<Dim> c = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < s.size(); ++i)
    for (auto k = static_cast<std::size_t>(s.list.row[i]);
         k < static_cast<std::size_t>(s.list.row[i + 1]); ++k) {
      const Entry<Dim>& e = s.list.entries[k];
      if (!e.h.touching) continue;
      const Vec<Dim> l = s.x[static_cast<std::size_t>(e.j)] + s.H * e.image() - s.x[i];
      const Vec<Dim> ln = l.cwiseProduct(law_normal(s, e, l));
      c += (s.law.gamma_n * e.meff + s.law.kn * s.dt) * ln.cwiseProduct(ln);
    }
  return c / (s.volume() * p0);
}

}  // namespace dem

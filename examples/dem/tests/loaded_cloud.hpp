#pragma once
/// The step-path tests' seeded clouds (test_step_paths.cpp, test_lane_paths.cpp): n disks or
/// spheres compressed along the last axis, rolling and twisting resistance to switch on, and
/// the set-up of the pass-1 comparisons (a loaded cloud, its image shifts, pass 1 run over every
/// row, the state that two runs must share bitwise).

#include <cstdint>
#include <random>
#include <vector>

#include "force_pass_vex.hpp"
#include "system.hpp"

namespace dem_test {

inline double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(g);
}

/// A cloud of n disks or spheres in a square or cube of side `side` with friction and damping,
/// compressed along the last axis.
template <int Dim>
dem::System<Dim> loaded_cloud(int n, double side, std::uint64_t seed) {
  dem::System<Dim> s;
  s.H = dem::Mat<Dim>::Identity() * side;
  std::mt19937_64 g(seed);
  for (int k = 0; k < n; ++k) {
    dem::Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x(d) = uniform(g, 0, side);
    s.add(x, uniform(g, 0.3, 0.7), 1.0);
  }
  s.law = {1e5, 1e5, 0.5, 200, 100};
  s.dt = 1e-5;
  s.Hdot(Dim - 1, Dim - 1) = -0.05 * side;
  return s;
}

/// Rolling and twisting resistance on (springs, a rolling dashpot, both limits).
template <int Dim>
void rolling_and_twisting_on(dem::System<Dim>& s) {
  s.law.kr = 1e5;
  s.law.gamma_r = 50;
  s.law.mu_r = 0.1;
  s.law.ktw = 500;
  s.law.mu_tw = 0.1;
}

/// The pass-1 comparisons' set-up: 500 disks or spheres loaded for 40 steps (rolling and twisting
/// on or off), the cell's L and image shifts; `pass1(q, run)` runs pass 1 over every row of q,
/// `run(pass, out)` choosing the path, with each body's step rotation as compute_forces fills
/// them (3D).
template <int Dim>
struct Pass1Case {
  dem::System<Dim> s;
  dem::Mat<Dim> L;
  dem::Vec<Dim> shift[dem::kImages<Dim>];
  explicit Pass1Case(bool rolling) : s(loaded_cloud<Dim>(500, Dim == 3 ? 7.5 : 24.0, 11)) {
    if (rolling) rolling_and_twisting_on(s);
    s.prepare();
    for (int k = 0; k < 40; ++k) s.step();
    L = s.Hdot * s.H.inverse();
    for (int c = 0; c < dem::kImages<Dim>; ++c) shift[c] = s.H * dem::image_of_code<Dim>(c);
  }
  template <class Run>
  typename dem::RowsPass<Dim>::BlockSums pass1(dem::System<Dim>& q, const Run& run) const {
    q.cand.prepare_full(q.size(), q.list.entries.size());
    std::vector<rollkin::StepRotation<double, Dim>> rots(q.size());
    if constexpr (Dim == 3)
      for (std::size_t i = 0; i < q.size(); ++i) rots[i] = rollkin::step_rotation(q.w[i] * q.dt);
    dem::RowsPass<Dim> pass{q.x, q.v, q.w, q.rad, q.f, q.t, q.list, q.cand, q.law.spring(), q.dt,
                            nullptr, nullptr, Dim == 3 ? rots.data() : nullptr};
    typename dem::RowsPass<Dim>::BlockSums out;
    run(pass, out);
    return out;
  }
};

/// a and b after pass 1: the same forces, torques, j sides and contact histories, bitwise.
template <int Dim>
bool same_pass_state(const dem::System<Dim>& a, const dem::System<Dim>& b) {
  if (!(a.f == b.f && a.t == b.t && a.list.jside.size() == b.list.jside.size() &&
        a.list.entries.size() == b.list.entries.size()))
    return false;
  for (std::size_t k = 0; k < a.list.jside.size(); ++k)
    if (!(a.list.jside[k].f == b.list.jside[k].f && a.list.jside[k].t == b.list.jside[k].t)) return false;
  for (std::size_t k = 0; k < a.list.entries.size(); ++k) {
    const dem::History<Dim>& ha = a.list.entries[k].h;
    const dem::History<Dim>& hb = b.list.entries[k].h;
    if (!(ha.s.tangential == hb.s.tangential && ha.s.rolling == hb.s.rolling && ha.s.twist == hb.s.twist &&
          ha.s.n == hb.s.n && ha.touching == hb.touching && ha.sliding == hb.sliding))
      return false;
  }
  return true;
}

}  // namespace dem_test

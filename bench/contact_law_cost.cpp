// Instructions per contact evaluation of rollkin's contact law (springs.hpp, spring_update on the
// spheres path) against the example driver's own law (examples/dem/contact_law.hpp, one pair at
// a time, and in 3D two pairs side by side as its force loop runs it), in the same binary:
// bench/contact_law_cost.sh counts each `run_*` function under callgrind.
//
// 4,096 random touching pairs (overlap 0.1 % to 5 % of R_i + R_j, slow relative motion: some
// stick, some slide) are evaluated for 40 steps, the branch moving by its relative velocity
// between steps, so that the histories build up as in a run.
//
// usage: rollkin_contact_law_cost DIM LAW [on]
//   DIM 2 or 3; LAW driver | driver2 (3D, two pairs side by side) | exact | classical | project;
//   "on": rolling and twisting resistance on (rollkin's law only).
#include "contact_law.hpp"

#include <rollkin/springs.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace dem;

namespace {

double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(g);
}

template <int Dim>
struct Pair {
  Vec<Dim> l, dv;  // branch x_j - x_i and relative velocity v_j - v_i
  Rot<Dim> wi, wj;
  double ri, rj, meff;
  History<Dim> h;                       // the driver's law
  rollkin::SpringHistory<double, Dim> s;  // rollkin's law
};

template <int Dim>
std::vector<Pair<Dim>> pairs(std::size_t n) {
  std::mt19937_64 g(20261223);
  std::vector<Pair<Dim>> out(n);
  for (Pair<Dim>& p : out) {
    p.ri = uniform(g, 0.3, 0.7);
    p.rj = uniform(g, 0.3, 0.7);
    Vec<Dim> u;
    for (int d = 0; d < Dim; ++d) u(d) = uniform(g, -1, 1);
    p.l = u.normalized() * ((p.ri + p.rj) * uniform(g, 0.95, 0.999));
    for (int d = 0; d < Dim; ++d) p.dv(d) = uniform(g, -0.5, 0.5);
    for (int d = 0; d < p.wi.size(); ++d) {
      p.wi(d) = uniform(g, -1, 1);
      p.wj(d) = uniform(g, -1, 1);
    }
    p.meff = uniform(g, 0.05, 0.5);
  }
  return out;
}

volatile double sink;  // keeps the results alive

template <int Dim>
__attribute__((noinline)) void run_driver(std::vector<Pair<Dim>>& ps, const ContactLaw& law,
                                          double dt) {
  double acc = 0;
  for (Pair<Dim>& p : ps) {
    ContactForce<Dim> c;
    contact_force<Dim>(p.l, p.l.norm(), p.ri, p.rj, p.dv, p.wi, p.wj, p.meff, law, dt, p.h, c);
    acc += c.f(0) + c.ti(0) + c.tj(Dim == 3 ? 2 : 0);
  }
  sink = acc;
}

#if DEM_HAVE_PACK
__attribute__((noinline)) void run_driver2(std::vector<Pair<3>>& ps, const ContactLaw& law,
                                           double dt) {
  double acc = 0;
  for (std::size_t k = 0; k + 1 < ps.size(); k += 2) {
    PairIn<lanes::Pack> in;
    Pair<3>* q[2] = {&ps[k], &ps[k + 1]};
    for (int d = 0; d < 3; ++d) {
      in.l[d] = lanes::Pack{q[0]->l(d), q[1]->l(d)};
      in.dv[d] = lanes::Pack{q[0]->dv(d), q[1]->dv(d)};
      in.wi[d] = lanes::Pack{q[0]->wi(d), q[1]->wi(d)};
      in.wj[d] = lanes::Pack{q[0]->wj(d), q[1]->wj(d)};
      in.xi[d] = lanes::Pack{q[0]->h.xi(d), q[1]->h.xi(d)};
      in.n_old[d] = lanes::Pack{q[0]->h.n_old(d), q[1]->h.n_old(d)};
    }
    in.r = lanes::Pack{q[0]->l.norm(), q[1]->l.norm()};
    in.ri = lanes::Pack{q[0]->ri, q[1]->ri};
    in.rj = lanes::Pack{q[0]->rj, q[1]->rj};
    in.meff = lanes::Pack{q[0]->meff, q[1]->meff};
    in.touching = lanes::Pack{double(q[0]->h.touching), double(q[1]->h.touching)};
    PairOut<lanes::Pack> o;
    contact_lanes<lanes::Pack>(in, law, dt, o);
    for (std::size_t u = 0; u < 2; ++u) {
      lanes::put3(q[u]->h.xi.data(), o.xi, u);
      lanes::put3(q[u]->h.n_old.data(), o.n, u);
      q[u]->h.touching = 1;
      acc += lanes::lane(o.f[0], u) + lanes::lane(o.ti[1], u) + lanes::lane(o.tj[2], u);
    }
  }
  sink = acc;
}
#endif

/// rollkin's law on the spheres path: p = i at the origin, q = j at l (the end of the step), the
/// step's motion (v_j - v_i) dt for q and the spins times dt.
template <int Dim>
__attribute__((noinline)) void run_rollkin(std::vector<Pair<Dim>>& ps,
                                           const rollkin::SpringLaw<double>& law, double dt) {
  double acc = 0;
  for (Pair<Dim>& p : ps) {
    const auto c = rollkin::SphereContact<double, Dim>::unchecked(Vec<Dim>::Zero(), p.l, p.ri, p.rj);
    const rollkin::PairMotion<double, Dim> m{Vec<Dim>::Zero(), p.dv * dt, p.wi * dt, p.wj * dt};
    const auto r = rollkin::spring_update(law, c, m, dt, p.meff, p.s);
    const auto& v = r.value_or_fallback();
    acc += v.force(0) + v.torque_p(0) + v.torque_q(Dim == 3 ? 2 : 0);
  }
  sink = acc;
}

template <int Dim>
int run(const std::string& which, bool on) {
  std::vector<Pair<Dim>> ps = pairs<Dim>(4096);
  const ContactLaw law{1e5, 1e5, 0.5, 200, 100};
  rollkin::SpringLaw<double> sl{law.kn, law.gamma_n, law.kt, law.gamma_t, law.mu};
  if (on) {
    sl.kr = 1e5;
    sl.gamma_r = 50;
    sl.mu_r = 0.1;
    sl.ktw = Dim == 3 ? 100 : 0;
    sl.gamma_tw = Dim == 3 ? 1 : 0;
    sl.mu_tw = Dim == 3 ? 0.1 : 0;
  }
  if (which == "exact") sl.transport = rollkin::HistoryTransport::exact;
  else if (which == "classical") sl.transport = rollkin::HistoryTransport::classical;
  else if (which == "project") sl.transport = rollkin::HistoryTransport::project;
  else if (which != "driver" && which != "driver2") return 2;
  if (on && (which == "driver" || which == "driver2")) {
    std::fprintf(stderr, "the driver's law has no rolling or twisting resistance\n");
    return 2;
  }
  const double dt = 1e-4;
  for (int s = 0; s < 40; ++s) {
    if (which == "driver") run_driver<Dim>(ps, law, dt);
#if DEM_HAVE_PACK
    else if (which == "driver2") {
      if constexpr (Dim == 3) run_driver2(ps, law, dt);
      else return 2;
    }
#endif
    else if (which != "driver2") run_rollkin<Dim>(ps, sl, dt);
    else return 2;
    for (Pair<Dim>& p : ps) p.l += p.dv * dt;
  }
  std::printf("evaluations %zu\n", ps.size() * 40);  // what callgrind counts in run_*
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DIM driver|driver2|exact|classical|project [on]\n", argv[0]);
    return 2;
  }
  const int dim = std::atoi(argv[1]);
  const bool on = argc > 3 && std::strcmp(argv[3], "on") == 0;
  if (dim == 2) return run<2>(argv[2], on);
  if (dim == 3) return run<3>(argv[2], on);
  return 2;
}

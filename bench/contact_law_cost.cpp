// Instructions per contact evaluation of the DEM driver's contact law (bench/contact_law_cost.sh):
// 4,096 random touching pairs with their histories, evaluated for 20 steps by `run_law`, the
// function callgrind counts. Built once against the driver's current contact_law.hpp (rollkin's
// spring_update_unchecked, one pair at a time) and once against an earlier revision's
// (-DOLD_LAW: the driver's own law with the Cayley transport; -DOLD_LANES: that law two pairs side
// by side, as its 3D force loop ran it). The pairs, their motion and the loop around the law are the same.
//
// Options (environment-free): argv[1] = 2 or 3 (dimension), argv[2] = "on" to turn rolling and
// twisting resistance on ("off" otherwise), argv[3] = the history transport, exact (default),
// classical or project (current law only); argv[4] = "given" to pass each pair's two step
// rotations, computed once before the steps (3D; the driver's force loop computes them once per
// sphere and step: the same bits), "self" (default) for the law to compute them per contact;
// argv[5] = R > 0: after the digest (current law only), time R rounds of 20 steps of `run_law`
// on a copy of the pairs (the thread's CPU time around each step, the motion between steps
// untimed) and print the median, lowest and highest ns per contact evaluation of the rounds
// (bench/contact_law_time.sh runs two builds interleaved). Built with -DSLIDING_ONLY: the law
// with its rolling and twisting arithmetic compiled out (rollkin::sliding_only; "off" only).
#include "contact_law.hpp"
#if defined(LANES)
#include <rollkin/springs_lanes.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <time.h>
#include <vector>

using namespace dem;

namespace {

double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(g);
}

template <int Dim>
struct Pair {
  Vec<Dim> l, dv;
  Rot<Dim> wi, wj;
  double ri, rj, meff;
  History<Dim> h;
#if !defined(OLD_LAW) && !defined(OLD_LANES)
  rollkin::StepRotation<double, Dim> qi, qj;  ///< step rotations of wi dt, wj dt ("given")
#endif
};

/// Touching pairs (overlap 0.1 % to 5 % of R_i + R_j) moving slowly: some stick, some slide.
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

#if defined(SLIDING_ONLY)
constexpr bool kOff = true;
#else
constexpr bool kOff = false;
#endif

/// The law on every pair, `steps` times (callgrind counts this function only).
#if defined(LANES)
/// Built with -DLANES: 3D with the step rotations given, and 2D, run spring_update_lanes when the
/// environment has ROLLKIN_BENCH_LANES=1 (the same binary runs both: contact_law_time.sh LANES=1).
const bool kLanes = std::getenv("ROLLKIN_BENCH_LANES") != nullptr && std::getenv("ROLLKIN_BENCH_LANES")[0] == '1';
#endif

template <int Dim, class Law>
__attribute__((noinline)) void run_law(std::vector<Pair<Dim>>& ps, const Law& law, double dt,
                                       int steps, bool given) {
  (void)given;
  double acc = 0;
  for (int s = 0; s < steps; ++s) {
#if defined(OLD_LANES)
    if constexpr (Dim == 3) {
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
      continue;
    }
#endif
#if defined(LANES)
    {
      if ((given || Dim == 2) && kLanes) {  // the pairs in blocks of kBlock, the law in lanes (spring_update_lanes)
        constexpr std::size_t kBlock = 16;
        rollkin::SpringLaneContact<double, Dim> b[kBlock];
        rollkin::SpringResponse<double, Dim> r[kBlock];
        rollkin::Status st[kBlock];
        for (std::size_t k0 = 0; k0 < ps.size(); k0 += kBlock) {
          const std::size_t nb = std::min(kBlock, ps.size() - k0);
          for (std::size_t u = 0; u < nb; ++u) {
            Pair<Dim>& p = ps[k0 + u];
            if (!p.h.touching) p.h.s = rollkin::SpringHistory<double, Dim>{};
            b[u].x_p = Vec<Dim>::Zero();
            b[u].x_q = p.l;
            b[u].rho_p = p.ri;
            b[u].rho_q = p.rj;
            b[u].step = rollkin::PairMotion<double, Dim>{Vec<Dim>::Zero(), p.dv * dt, p.wi * dt, p.wj * dt};
            b[u].rot_p = Dim == 3 ? &p.qi : nullptr;  // (2D: none)
            b[u].rot_q = Dim == 3 ? &p.qj : nullptr;
            b[u].m_eff = p.meff;
            b[u].h = &p.h.s;
            b[u].out = &r[u];
          }
          rollkin::spring_update_lanes(rollkin::SpringModes<kOff>{}, law, b, nb, dt, st);
          for (std::size_t u = 0; u < nb; ++u) {
            ContactForce<Dim> c;
            if (st[u] == rollkin::Status::ok) take_response<Dim>(r[u], ps[k0 + u].h, c);
            acc += c.f(0) + c.ti(0) + c.tj(Dim == 3 ? 2 : 0);
          }
        }
        continue;
      }
    }
#endif
    for (Pair<Dim>& p : ps) {
      ContactForce<Dim> c;
#if defined(OLD_LAW) || defined(OLD_LANES)
      contact_force<Dim>(p.l, p.l.norm(), p.ri, p.rj, p.dv, p.wi, p.wj, p.meff, law, dt, p.h, c);
#else
      if constexpr (Dim == 3) {
        if (given)
          contact_force<3, kOff>(p.l, p.ri, p.rj, p.dv, p.wi, p.wj, p.qi, p.qj, p.meff, law, dt, p.h, c);
        else
          contact_force<3, kOff>(p.l, p.ri, p.rj, p.dv, p.wi, p.wj, p.meff, law, dt, p.h, c);
      } else {
        contact_force<Dim, kOff>(p.l, p.ri, p.rj, p.dv, p.wi, p.wj, p.meff, law, dt, p.h, c);
      }
#endif
      acc += c.f(0) + c.ti(0) + c.tj(Dim == 3 ? 2 : 0);
    }
  }
  sink = acc;
}

/// Moves every branch by its relative velocity (the motion between two law steps).
template <int Dim>
void turn(std::vector<Pair<Dim>>& ps, double dt) {
  for (Pair<Dim>& p : ps) p.l += p.dv * dt;
}

/// The thread's CPU time in ns (a run preempted by other work on a shared machine is not charged
/// for the time it waits).
double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

/// CPU ns per contact evaluation of `rounds` rounds of 20 timed steps: median, lowest, highest.
template <int Dim, class Law>
void time_law(std::vector<Pair<Dim>> ps, const Law& law, double dt, bool given, int rounds) {
  std::vector<double> ns;
  for (int r = 0; r < rounds; ++r) {
    double t = 0;
    for (int s = 0; s < 20; ++s) {
      const double t0 = cpu_ns();
      run_law<Dim>(ps, law, dt, 1, given);
      t += cpu_ns() - t0;
      turn<Dim>(ps, dt);
    }
    ns.push_back(t / double(ps.size() * 20));
  }
  std::sort(ns.begin(), ns.end());
  std::printf("ns per evaluation: median %.2f, lowest %.2f, highest %.2f (%d rounds)\n",
              ns[ns.size() / 2], ns.front(), ns.back(), rounds);
}

template <int Dim>
int run(bool on, const char* transport, bool given, int rounds) {
  std::vector<Pair<Dim>> ps = pairs<Dim>(4096);
  ContactLaw law{1e5, 1e5, 0.5, 200, 100};
#if !defined(OLD_LAW) && !defined(OLD_LANES)
  if (on && kOff) {
    std::fprintf(stderr, "built with SLIDING_ONLY: rolling and twisting off only\n");
    return 2;
  }
  if (on) {
    law.kr = 1e5;
    law.gamma_r = 50;
    law.mu_r = 0.1;
    law.ktw = 100;
    law.gamma_tw = 1;
    law.mu_tw = 0.1;
  }
  if (std::strcmp(transport, "classical") == 0) law.transport = rollkin::HistoryTransport::classical;
  else if (std::strcmp(transport, "project") == 0) law.transport = rollkin::HistoryTransport::project;
  else if (std::strcmp(transport, "exact") != 0) return 2;
  const auto lw = law.spring();
#else
  (void)transport;
  if (on) {
    std::fprintf(stderr, "the old law has no rolling resistance\n");
    return 2;
  }
  const ContactLaw lw = law;
#endif
  const double dt = 1e-4;
#if !defined(OLD_LAW) && !defined(OLD_LANES)
  for (Pair<Dim>& p : ps) {  // the step rotations (w is constant here)
    p.qi = rollkin::step_rotation(p.wi * dt);
    p.qj = rollkin::step_rotation(p.wj * dt);
  }
#else
  if (given) {
    std::fprintf(stderr, "the old law takes no step rotations\n");
    return 2;
  }
#endif
  for (int s = 0; s < 40; ++s) {  // histories of every kind build up (sticking, sliding)
    run_law<Dim>(ps, lw, dt, 1, given);
    turn<Dim>(ps, dt);
  }
  std::printf("evaluations %zu\n", ps.size() * 40);  // what callgrind counts in run_law
#if !defined(OLD_LAW) && !defined(OLD_LANES)
  // FNV-1a of every final history and of the last step's sum of outputs: two builds of the law
  // with this digest computed the same bits (contact_law_cost.sh --vex compares them)
  std::uint64_t hash = 1469598103934665603ull;
  const auto mix = [&](const void* data, std::size_t bytes) {
    const unsigned char* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ b[i]) * 1099511628211ull;
  };
  for (const Pair<Dim>& p : ps) {
    mix(p.h.s.tangential.data(), sizeof(double) * Dim);
    mix(p.h.s.rolling.data(), sizeof(double) * Dim);
    mix(&p.h.s.twist, sizeof(double));
    mix(p.h.s.n.data(), sizeof(double) * Dim);
    mix(&p.h.sliding, sizeof(p.h.sliding));
  }
  const double last = sink;
  mix(&last, sizeof(last));
  std::printf("digest %016llx\n", static_cast<unsigned long long>(hash));
  if (rounds > 0) time_law<Dim>(ps, lw, dt, given, rounds);
#else
  if (rounds > 0) time_law<Dim>(ps, law, dt, given, rounds);  // the earlier law's time, for the ratio
#endif
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int dim = argc > 1 ? std::atoi(argv[1]) : 3;
  const bool on = argc > 2 && std::strcmp(argv[2], "on") == 0;
  const char* transport = argc > 3 ? argv[3] : "exact";
  const bool given = argc > 4 && std::strcmp(argv[4], "given") == 0;
  if (argc > 4 && !given && std::strcmp(argv[4], "self") != 0) return 2;
  const int rounds = argc > 5 ? std::atoi(argv[5]) : 0;
  return dim == 2 ? run<2>(on, transport, given, rounds) : run<3>(on, transport, given, rounds);
}

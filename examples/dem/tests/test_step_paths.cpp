// Tests of the driver's fast paths and probes: the thread-count independence of the 3D step
// (with rolling and twisting resistance on), the walk over the
// touching candidates only (candidates.hpp) against every entry, the --measure-every-step
// probe (insitu.hpp), and checkpoints that are the same bytes for the same run.
#include "insitu.hpp"
#include "params.hpp"
#include "protocol.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace dem;

namespace {

double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * std::uniform_real_distribution<double>(0.0, 1.0)(g);
}

template <class T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// A cloud of n disks or spheres in a square or cube of side `side` with friction and damping,
/// compressed along the last axis.
template <int Dim>
System<Dim> loaded_cloud(int n, double side, std::uint64_t seed) {
  System<Dim> s;
  s.H = Mat<Dim>::Identity() * side;
  std::mt19937_64 g(seed);
  for (int k = 0; k < n; ++k) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x(d) = uniform(g, 0, side);
    s.add(x, uniform(g, 0.3, 0.7), 1.0);
  }
  s.law = {1e5, 1e5, 0.5, 200, 100};
  s.dt = 1e-5;
  s.Hdot(Dim - 1, Dim - 1) = -0.05 * side;
  return s;
}

/// True if a and b have bitwise the same state, forces and contact histories.
template <int Dim>
bool same_state(const System<Dim>& a, const System<Dim>& b) {
  if (!(a.x == b.x && a.v == b.v && a.w == b.w && a.f == b.f && a.t == b.t && a.H == b.H &&
        a.list.builds == b.list.builds &&
        a.stress == b.stress && a.n_contacts == b.n_contacts &&
        a.list.entries.size() == b.list.entries.size() && a.list.row == b.list.row))
    return false;
  for (std::size_t k = 0; k < a.list.entries.size(); ++k) {
    const History<Dim>& ha = a.list.entries[k].h;
    const History<Dim>& hb = b.list.entries[k].h;
    const JSide<Dim>& ja = a.list.jside[k];
    const JSide<Dim>& jb = b.list.jside[k];
    if (!(ha.s.tangential == hb.s.tangential && ha.s.rolling == hb.s.rolling &&
          ha.s.twist == hb.s.twist && ha.s.n == hb.s.n && ha.touching == hb.touching &&
          ha.sliding == hb.sliding && ja.f == jb.f && ja.t == jb.t))
      return false;
  }
  return true;
}

std::vector<char> checkpoint_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  REQUIRE(f.good());
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

#ifdef _OPENMP
TEST_CASE("3D results do not depend on the number of threads (bitwise)", "[dem][threads]") {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    System<3> s = loaded_cloud<3>(1200, 10.0, 5);
    s.law.kr = 1e5;  // rolling and twisting resistance on
    s.law.gamma_r = 50;
    s.law.mu_r = 0.1;
    s.law.ktw = 500;
    s.law.mu_tw = 0.1;
    s.prepare();
    REQUIRE(s.parallel());
    InSituSums probe;
    for (int k = 0; k < 60; ++k) {
      s.step();
      probe_every_contact(s, probe);
    }
    REQUIRE(s.n_contacts > 1000);
    return std::make_pair(s, probe);
  };
  const auto [a, pa] = run(1);
  const auto [b, pb] = run(2);
  omp_set_num_threads(1);
  CHECK(a.x == b.x);
  CHECK(a.v == b.v);
  CHECK(a.w == b.w);
  CHECK(a.stress == b.stress);
  CHECK(pa.measured == pb.measured);
  CHECK(pa.sum_abs == pb.sum_abs);
  CHECK(a.cand.walks > 0);  // the candidates' walk (candidates.hpp) was threaded too
  CHECK(a.cand.walks == b.cand.walks);
  CHECK(a.cand.records == b.cand.records);
}
#endif

TEMPLATE_TEST_CASE_SIG("the candidates' walk and the list check's bound change nothing (bitwise)",
                       "[dem][candidates]", ((int Dim), Dim), 2, 3) {
  // a random cloud: fast at first (the candidates are re-recorded often), slower later
  // ... and the list check's bound (System::bound_list_check) against its exact max
  auto run = [](double fraction) {
    System<Dim> s = loaded_cloud<Dim>(500, Dim == 3 ? 7.5 : 24.0, 11);
    s.candidate_fraction = fraction;
    s.bound_list_check = fraction > 0;
    s.prepare();
    for (int k = 0; k < 200; ++k) s.step();
    REQUIRE(s.n_contacts > 200);
    return s;
  };
  const System<Dim> all = run(0), some = run(0.02), more = run(0.5);
  CHECK(all.list.builds > 3);  // the list was rebuilt at the same steps
  CHECK(all.cand.walks == 0);
  CHECK(all.bounded_list_checks == 0);
  CHECK(some.bounded_list_checks > 20);
  CHECK(some.cand.walks > 10);  // both paths and the re-recording exercised
  CHECK(some.cand.records > 5);
  CHECK(more.cand.walks > some.cand.walks);
  CHECK(same_state(all, some));
  CHECK(same_state(all, more));
}

TEMPLATE_TEST_CASE_SIG("the in-situ probe decomposes every touching pair and changes nothing",
                       "[dem][insitu]", ((int Dim), Dim), 2, 3) {
  auto compacted = [](const std::string& name) {
    Params p;
    apply_preset("tiny", p);
    p.dim = Dim;
    p.out = (std::filesystem::temp_directory_path() / ("rollkin_dem_test_" + name)).string();
    std::filesystem::remove_all(p.out);
    std::filesystem::create_directories(p.out);
    validate(p);
    auto r = std::make_unique<Run<Dim>>(p, p.out);
    r->quiet = true;
    r->setup();
    r->compact();
    return r;
  };
  const auto pa = compacted("insitu_off"), pb = compacted("insitu_on");
  Run<Dim>& a = *pa;
  Run<Dim>& b = *pb;
  a.P.max_loading_steps = b.P.max_loading_steps = 300;
  b.P.measure_every_step = true;
  a.load();
  b.load();
  CHECK(a.sys.x == b.sys.x);
  CHECK(a.sys.v == b.sys.v);
  CHECK(a.sys.w == b.sys.w);
  CHECK(a.sys.stress == b.sys.stress);
  CHECK(a.insitu.steps == 0);
  REQUIRE(b.insitu.steps == 300);
  CHECK(b.insitu.failed == 0);
  CHECK(b.insitu.measured > 300 * static_cast<std::int64_t>(b.sys.n_contacts) / 2);
  CHECK(std::isfinite(b.insitu.sum_abs));
  CHECK(b.insitu.sum_abs > 0);
  // the last step's count is exactly the touching pairs
  InSituSums last;
  probe_every_contact(b.sys, last);
  CHECK(last.measured == static_cast<std::int64_t>(b.sys.n_contacts));
  // and its checksum is that of the per-pair spheres path on the same pairs, with the image's
  // total velocity formed as v_j + L (x_j + shift) (the probe: (v_j + L x_j) + L shift)
  const System<Dim>& s = b.sys;
  const Mat<Dim> L = s.Hdot * s.H.inverse();
  double ref = 0;
  std::int64_t pairs = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (auto k = static_cast<std::size_t>(s.list.row[i]); k < static_cast<std::size_t>(s.list.row[i + 1]); ++k) {
      const Entry<Dim>& e = s.list.entries[k];
      if (!e.h.touching) continue;
      const auto j = static_cast<std::size_t>(e.j);
      const Vec<Dim> xj = s.x[j] + s.H * e.image();
      const auto c = rollkin::make_sphere_contact(s.x[i], xj, s.rad[i], s.rad[j]);
      REQUIRE(c.ok());
      const rollkin::PairMotion<double, Dim> m{Vec<Dim>(s.v[i] + L * s.x[i]), Vec<Dim>(s.v[j] + L * xj),
                                               s.w[i], s.w[j]};
      const auto y = rollkin::decompose(c.value(), m);
      REQUIRE(y.ok());
      ref += y.value().y.cwiseAbs().sum();
      ++pairs;
    }
  CHECK(pairs == last.measured);
  CHECK(last.sum_abs == Catch::Approx(ref).epsilon(1e-12));
}

TEST_CASE("the same run writes the same checkpoint bytes", "[dem][checkpoint]") {
  auto checkpoint = [](const std::string& name) {
    Params p;  // 2D: History<2>, JSide<2> and the entries all have padding
    apply_preset("tiny", p);
    p.dim = 2;
    p.n2 = 250;
    p.out = (std::filesystem::temp_directory_path() / ("rollkin_dem_test_" + name)).string();
    std::filesystem::remove_all(p.out);
    std::filesystem::create_directories(p.out);
    validate(p);
    Run<2> r(p, p.out);
    r.quiet = true;
    r.setup();
    r.compact();
    r.P.max_loading_steps = 100;  // friction on: tangential histories filled
    r.load();
    REQUIRE(r.sys.n_contacts > 0);
    r.save_checkpoint();
    return checkpoint_bytes(r.checkpoint_path());
  };
  const std::vector<char> a = checkpoint("bytes_a");
  // dirty the heap and the stack between the two runs, so implicit padding would differ
  std::vector<char> junk(1 << 22, '\x5a');
  CHECK(junk.back() == '\x5a');
  const std::vector<char> b = checkpoint("bytes_b");
  CHECK(a == b);
}

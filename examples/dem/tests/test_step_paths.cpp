// Tests of the driver's fast paths and probes: the thread-count independence of the 3D step
// (with rolling and twisting resistance on), the walk over the
// touching candidates only (candidates.hpp) against every entry, the --measure-every-step
// probe (insitu.hpp) on disks, spheres, ellipses, ovals and ellipsoids, and checkpoints that are
// the same bytes for the same run (pass 1's step rotations, lanes and VEX clones: test_lane_paths.cpp).
#include "analysis.hpp"
#include "driver_test_support.hpp"
#include "insitu.hpp"
#include "loaded_cloud.hpp"
#include "measured_state.hpp"
#include "params_validate.hpp"
#include "protocol.hpp"
#include "support/catch.hpp"
#include "system.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace dem;
using dem_test::loaded_cloud;
using dem_test::rolling_and_twisting_on;
using dem_test::uniform;

namespace {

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


/// A shaped run of parameters p placed as the driver does, friction on, seeded random velocities,
/// the cell compressed to solid fraction phi in 300 steps, then the loading begun
/// (Run::start_loading) and `steps` loading steps run by Run::load, with the probe or without.
template <int Dim>
std::unique_ptr<Run<Dim>> shaped_loading(Params p, bool probe, double phi, int steps) {
  p.out = dem_test::fresh_temp_dir("rollkin_dem_test_insitu_" + p.shape + (probe ? "_on" : "_off"));
  p.measure_every_step = probe;
  validate(p);
  auto r = std::make_unique<Run<Dim>>(p, p.out);
  r->quiet = true;
  r->setup();
  r->sys.law = contact_law(p, true);
  std::mt19937_64 g(7);
  for (auto& v : r->sys.v)
    for (int d = 0; d < Dim; ++d) v(d) = uniform(g, -0.5, 0.5);
  const double ratio = r->sys.solid_volume() / r->sys.volume() / phi;
  const double shrink = 1 - (Dim == 2 ? std::sqrt(ratio) : std::cbrt(ratio));
  r->sys.Hdot = -shrink / (300 * r->sys.dt) * r->sys.H;
  for (int k = 0; k < 300; ++k) r->sys.step();
  r->start_loading();
  r->P.max_loading_steps = steps;
  r->load();
  return r;
}

/// The sum of |y_k| over the modes of every touching pair of s, each pair measured as a measured
/// state measures it (contact_input: the solver from the centre line, or the ovals' closed form;
/// measure_contact with the modes), the motion being the total velocities and the spins.
/// `curved` false: the disks' and spheres' rule on the bounding radii instead (a control).
template <int Dim>
double measured_state_checksum(const System<Dim>& s, std::int64_t& pairs, bool curved = true) {
  const Mat<Dim> L = s.Hdot * s.H.inverse();
  StateIncrement<Dim> st;
  set_state_geometry(st, s);  // as the measured states (Run::state_now)
  REQUIRE(st.semi_axes.size() == s.size());
  st.d_cell = L * s.H;  // an image's velocity: u_j + (L H) image
  st.dtheta = s.w;
  for (std::size_t i = 0; i < s.size(); ++i) st.du.push_back(s.v[i] + L * s.x[i]);
  double sum = 0;
  pairs = 0;
  MeasureOptions opt;
  opt.type2 = false;
  opt.modes = true;
  for (const ContactRecord<Dim>& c : st.contacts) {
    ContactInput<Dim> in = contact_input(st, c);
    in.curved = in.curved && curved;
    const ContactMeasures<Dim> m = measure_contact(in, opt);
    CAPTURE(m.status);
    REQUIRE(m.ok());
    sum += m.modes.cwiseAbs().sum();
    ++pairs;
  }
  return sum;
}

/// The probe on a shaped run (see the test below); `tol`: the relative tolerance of its checksum
/// against the measured states' (the solver's warm start against its cold start).
template <int Dim>
void check_shaped_probe(const Params& p, double phi, double tol) {
  const int steps = 40;
  const auto pa = shaped_loading<Dim>(p, false, phi, steps);
  const auto pb = shaped_loading<Dim>(p, true, phi, steps);
  const Run<Dim>& a = *pa;
  const Run<Dim>& b = *pb;
  REQUIRE(b.sys.ellipses);
  // the probe changes nothing: the same trajectory, bitwise
  CHECK(a.sys.x == b.sys.x);
  CHECK(a.sys.v == b.sys.v);
  CHECK(a.sys.w == b.sys.w);
  CHECK(a.sys.angle == b.sys.angle);
  CHECK(a.sys.Lmom == b.sys.Lmom);
  CHECK(a.sys.orient.size() == b.sys.orient.size());
  for (std::size_t i = 0; i < a.sys.orient.size(); ++i)
    CHECK(a.sys.orient[i].coeffs() == b.sys.orient[i].coeffs());
  CHECK(a.sys.stress == b.sys.stress);
  CHECK(a.insitu.steps == 0);
  REQUIRE(b.insitu.steps == steps);
  CHECK(b.insitu.failed == 0);
  CHECK(b.insitu.measured > steps * static_cast<std::int64_t>(b.sys.n_contacts) / 2);
  // the last step's sums are the measured states' decomposition of the same pairs
  InSituSums last;
  probe_every_contact(b.sys, last);
  REQUIRE(b.sys.n_contacts > 40);
  CHECK(last.measured == static_cast<std::int64_t>(b.sys.n_contacts));
  CHECK(last.failed == 0);
  // the shapes' buffers are kept: a second evaluation allocates nothing, the same sums bitwise
  InSituSums twice = last;
  const auto* const bodies0 = twice.work.bodies<Dim>().data();
  const shapes::Oval* const ovals0 = twice.work.ovals.data();
  REQUIRE(bodies0 != nullptr);
  CHECK((ovals0 != nullptr) == b.sys.ovals);
  probe_every_contact(b.sys, twice);
  CHECK(twice.work.bodies<Dim>().data() == bodies0);
  CHECK(twice.work.ovals.data() == ovals0);
  CHECK(twice.measured == 2 * last.measured);
  CHECK(twice.sum_abs == 2 * last.sum_abs);
  std::int64_t pairs = 0, round_pairs = 0;
  const double ref = measured_state_checksum(b.sys, pairs);
  const double round = measured_state_checksum(b.sys, round_pairs, false);
  CHECK(pairs == last.measured);
  WARN(p.shape << " " << (p.axes.empty() ? std::to_string(p.aspect) : p.axes) << ": "
               << last.measured << " pairs, probe checksum " << last.sum_abs
               << ", relative gap to the measured states' " << std::abs(last.sum_abs - ref) / ref
               << " (tolerance " << tol << "); the disks'/spheres' rule: "
               << std::abs(round - ref) / ref);
  CHECK(last.sum_abs == Catch::Approx(ref).epsilon(tol));
  CHECK(std::abs(round - ref) > 1e3 * tol * ref);  // the control: the shapes' geometry matters
}
}  // namespace

#ifdef _OPENMP
TEST_CASE("3D results do not depend on the number of threads (bitwise)", "[dem][threads]") {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    System<3> s = loaded_cloud<3>(1200, 10.0, 5);
    rolling_and_twisting_on(s);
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
    p.out = dem_test::fresh_temp_dir("rollkin_dem_test_" + name);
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
  // the last step's count is exactly the touching pairs, both kinds of them (home, image)
  InSituSums last;
  probe_every_contact(b.sys, last);
  CHECK(last.measured == static_cast<std::int64_t>(b.sys.n_contacts));
  CHECK(last.work.home.back() > 0);
  CHECK(last.work.image.back() > 0);
  // the buffers are kept: a second evaluation with them allocates nothing, the same sums bitwise
  InSituSums twice = last;  // the sums and a copy of the buffers
  const double* const y0 = twice.work.y.data();
  const std::int32_t* const p0 = twice.work.p.data();
  probe_every_contact(b.sys, twice);
  CHECK(twice.work.y.data() == y0);
  CHECK(twice.work.p.data() == p0);
  CHECK(twice.measured == 2 * last.measured);
  CHECK(twice.sum_abs == 2 * last.sum_abs);
  // it walked the force loop's candidates only; over every entry it finds the same pairs in the
  // same order: the same contact list and sums, bitwise
  REQUIRE(walks_candidates(b.sys));
  System<Dim> every = b.sys;
  every.cand.recorded = false;
  REQUIRE_FALSE(walks_candidates(every));
  InSituSums all;
  probe_every_contact(every, all);
  const std::size_t mh = last.work.home.back(), mi = last.work.image.back();
  REQUIRE(all.work.home.back() == mh);
  REQUIRE(all.work.image.back() == mi);
  CHECK(std::equal(all.work.p.begin(), all.work.p.begin() + static_cast<std::ptrdiff_t>(mh), last.work.p.begin()));
  CHECK(std::equal(all.work.q.begin(), all.work.q.begin() + static_cast<std::ptrdiff_t>(mh), last.work.q.begin()));
  CHECK(std::equal(all.work.qi.begin(), all.work.qi.begin() + static_cast<std::ptrdiff_t>(mi), last.work.qi.begin()));
  CHECK(all.measured == last.measured);
  CHECK(all.sum_abs == last.sum_abs);
  // the threads' walk (each block of rows into a room of its own, then moved together) gives
  // the one thread's list too
  REQUIRE_FALSE(b.sys.parallel());
  InSituSums rooms;
  rooms.work.rooms = true;
  probe_every_contact(b.sys, rooms);
  CHECK(rooms.work.home == last.work.home);
  CHECK(rooms.work.image == last.work.image);
  CHECK(std::equal(rooms.work.q.begin(), rooms.work.q.begin() + static_cast<std::ptrdiff_t>(mh), last.work.q.begin()));
  CHECK(std::equal(rooms.work.pi.begin(), rooms.work.pi.begin() + static_cast<std::ptrdiff_t>(mi), last.work.pi.begin()));
  CHECK(std::equal(rooms.work.shift_v.begin(), rooms.work.shift_v.begin() + static_cast<std::ptrdiff_t>(Dim * mi),
                   last.work.shift_v.begin()));
  CHECK(rooms.sum_abs == last.sum_abs);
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

TEST_CASE("the in-situ probe on ellipses, ovals, ellipsoids: the measured states' modes",
          "[dem][insitu][ellipse][oval][ellipsoid]") {
  Params p;
  apply_preset("tiny", p);
  p.dim = 2;
  p.n2 = 80;
  p.phi0_2 = 0.45;
  p.aspect = 1.5;
  p.shape = "ellipse";
  check_shaped_probe<2>(p, 0.72, 1e-11);  // the solver warm against cold
  p.shape = "oval";
  check_shaped_probe<2>(p, 0.72, 1e-13);  // the same closed form: rounding only
  Params q;
  apply_preset("tiny", q);
  q.dim = 3;
  q.n3 = 80;
  q.phi0_3 = 0.3;
  q.shape = "ellipsoid";
  q.axes = "2:1.5:1";
  check_shaped_probe<3>(q, 0.5, 1e-11);
}

TEST_CASE("the same run writes the same checkpoint bytes", "[dem][checkpoint]") {
  auto checkpoint = [](const std::string& name) {
    Params p;  // 2D: History<2>, JSide<2> and the entries all have padding
    apply_preset("tiny", p);
    p.dim = 2;
    p.n2 = 250;
    p.out = dem_test::fresh_temp_dir("rollkin_dem_test_" + name);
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

// Tests of the DEM driver's protocol and its parameters (protocol.hpp, params.hpp,
// checkpoint.hpp): compaction, checkpoints and their integrity, measured states, parameter
// checks. Fast: the whole file runs in seconds in Release.
#include "driver_test_support.hpp"
#include "params_validate.hpp"
#include "protocol.hpp"
#include "run.hpp"
#include "support/catch.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace dem;

namespace {

std::string temp_dir(const std::string& name) {
  return dem_test::fresh_temp_dir("rollkin_dem_test_" + name);
}

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  REQUIRE(f.good());
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void put_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(f.good());
}

/// The message of the exception f throws ("" if it throws none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

/// Tiny 2D parameters (250 disks) writing into a fresh folder.
Params tiny_2d(const std::string& name) {
  Params p;
  apply_preset("tiny", p);
  p.dim = 2;
  p.n2 = 250;
  p.out = temp_dir(name);
  validate(p);
  return p;
}

/// A run placed and checkpointed in out/2d (the state before the compaction).
Run<2> checkpointed_run(const Params& p) {
  std::filesystem::create_directories(p.out + "/2d");
  Run<2> r(p, p.out + "/2d");
  r.quiet = true;
  r.setup();
  r.save_checkpoint();
  return r;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("frictionless compaction reaches p0", "[dem][compaction]",
                       ((int Dim), Dim), 2, 3) {
  Params p;
  apply_preset("tiny", p);
  p.n2 = 250;
  p.n3 = 250;
  p.out = temp_dir("compaction" + std::to_string(Dim));
  validate(p);
  Run<Dim> r(p, p.out);
  r.quiet = true;
  r.setup();
  r.compact();
  REQUIRE(r.phase == Run<Dim>::Loading);
  REQUIRE(r.step < p.compaction_max_steps);
  // at the end of the compaction (start of loading): isotropic stress p0, balanced packing
  const auto& s0 = r.zero.sys;
  for (int d = 0; d < Dim; ++d) CHECK(s0.stress(d, d) / p.p0 == Catch::Approx(1).epsilon(0.02));
  CHECK(r.compaction.back().force_imbalance < p.compaction_tol_imb);
  // the compaction only shrinks the placement cell (validate's final-height bound relies on it)
  for (int d = 0; d < Dim; ++d) CHECK(s0.H(d, d) < std::pow(r.V_place, 1.0 / Dim));
  CHECK(r.void_ratio() < (Dim == 2 ? 0.25 : 0.7));
  CHECK(2.0 * static_cast<double>(r.sys.n_contacts) / static_cast<double>(r.sys.size()) >
        (Dim == 2 ? 3.0 : 4.5));
}

TEMPLATE_TEST_CASE_SIG("checkpoint resume equals an uninterrupted run (bitwise)",
                       "[dem][checkpoint]", ((int Dim), Dim), 2, 3) {
  Params p;
  apply_preset("tiny", p);
  p.n2 = 250;
  p.n3 = 250;
  p.out = temp_dir("checkpoint");
  p.checkpoint_every = 400;
  // rolling (and in 3D twisting) resistance on: their springs are part of the history
  p.mu_roll = 0.1;
  p.k_roll = 5e4;
  p.gamma_roll = 20;
  p.mu_twist = 0.1;
  p.k_twist = 200;
  p.rolling_measure = "type1";
  validate(p);
  Run<Dim> a(p, p.out);
  a.quiet = true;
  a.setup();
  a.compact();
  a.P.max_loading_steps = 600;  // checkpoint written at 400, the run stops at 600
  a.load();
  REQUIRE(a.step == a.load_step0 + 600);
  a.save_checkpoint();  // "killed" here: resume from this file
  Run<Dim> b(p, p.out);
  b.quiet = true;
  b.load_checkpoint();
  // the law and every history came back, rolling springs (and twists) among them
  CHECK(b.sys.law.mu_r == 0.1);
  CHECK(b.sys.law.kr == 5e4);
  CHECK(b.sys.law.mu_tw == 0.1);
  CHECK(b.sys.law.rolling == rollkin::RollingSpringMeasure::type1);
  REQUIRE(a.sys.list.entries.size() == b.sys.list.entries.size());
  int rolled = 0, twisted = 0;
  for (std::size_t k = 0; k < a.sys.list.entries.size(); ++k) {
    const auto& ha = a.sys.list.entries[k].h;
    const auto& hb = b.sys.list.entries[k].h;
    REQUIRE(ha.s.tangential == hb.s.tangential);
    REQUIRE(ha.s.rolling == hb.s.rolling);
    REQUIRE(ha.s.twist == hb.s.twist);
    REQUIRE(ha.s.n == hb.s.n);
    REQUIRE(ha.sliding == hb.sliding);
    rolled += ha.touching && ha.s.rolling.norm() > 0 ? 1 : 0;
    twisted += ha.touching && ha.s.twist != 0 ? 1 : 0;
  }
  CHECK(rolled > 10);
  if (Dim == 3) CHECK(twisted > 10);
  a.P.max_loading_steps = 1500;
  b.P.max_loading_steps = 1500;
  a.load();
  b.load();
  REQUIRE(a.step == b.step);
  CHECK(a.sys.x == b.sys.x);
  CHECK(a.sys.v == b.sys.v);
  CHECK(a.sys.w == b.sys.w);
  CHECK(a.sys.H == b.sys.H);
  REQUIRE(a.history.size() == b.history.size());
  CHECK(std::memcmp(a.history.data(), b.history.data(),
                    a.history.size() * sizeof(HistoryRow)) == 0);
  CHECK(a.peak.strain == b.peak.strain);
}

TEST_CASE("a measured state: increments over d_eps, contacts and counts", "[dem][state]") {
  Params p;
  apply_preset("tiny", p);
  p.n2 = 250;
  p.out = temp_dir("state");
  validate(p);
  Run<2> r(p, p.out);
  r.quiet = true;
  r.setup();
  r.compact();
  const StateIncrement<2> s = r.measure("zero", r.zero.sys, r.zero.step, r.zero.servo_int);
  CHECK(s.d_eps == Catch::Approx(p.d_eps).epsilon(0.05));
  CHECK(s.contacts.size() == r.zero.sys.n_contacts);
  CHECK(s.du.size() == s.x.size());
  const Fabric c = fabric(s.x.size(), s.contacts);
  CHECK(c.effective_particles <= c.particles);
  CHECK(c.effective_particles > c.particles / 2);
  // the mean displacement follows the cell: du ~ d_cell H^-1 x on average (fluctuations are small)
  double err = 0, ref = 0;
  const Mat<2> G = s.d_cell * s.cell.inverse();
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    err += (s.du[i] - G * s.x[i]).norm();
    ref += (G * s.x[i]).norm();
  }
  CHECK(err < ref);
  for (const auto& k : s.contacts) {
    // the image of j touches i
    const Vec<2> l = s.x[static_cast<std::size_t>(k.j)] + s.cell * k.image.cast<double>() -
                     s.x[static_cast<std::size_t>(k.i)];
    REQUIRE(l.norm() < s.radius[static_cast<std::size_t>(k.i)] +
                           s.radius[static_cast<std::size_t>(k.j)]);
    REQUIRE(k.force_n.dot(l) >= 0);  // repulsive on j
  }
}

TEST_CASE("bad parameters are rejected with a clear message", "[dem][params]") {
  auto expect = [](auto mutate, const std::string& what) {
    Params p;
    apply_preset("tiny", p);
    p.out = temp_dir("params");
    mutate(p);
    try {
      validate(p);
      FAIL("accepted bad parameters: expected '" << what << "'");
    } catch (const ParameterError& e) {
      CAPTURE(e.what());
      CHECK(std::string(e.what()).find(what) != std::string::npos);
    }
  };
  expect([](Params& p) { p.kn = 0; }, "normal stiffness");
  expect([](Params& p) { p.kt = -1; }, "tangential stiffness");
  expect([](Params& p) { p.d2_min = -0.5; }, "sizes");
  expect([](Params& p) { p.d3_max = 0; }, "sizes");
  expect([](Params& p) { p.mu = -0.1; }, "friction");
  expect([](Params& p) { p.dt = 1e-2; }, "stability limit");
  expect([](Params& p) { p.dt_factor = 1.5; }, "stability limit");
  expect([](Params& p) { p.out = "/proc/rollkin-not-writable"; }, "not writable");
  expect([](Params& p) { p.threads = -3; }, "threads must be >= 0");
  expect([](Params& p) { p.mu_roll = -0.1; }, "--mu-roll must be finite and >= 0");
  expect([](Params& p) { p.k_roll = std::nan(""); }, "--k-roll must be finite");
  expect([](Params& p) { p.gamma_roll = -1; }, "--gamma-roll");
  expect([](Params& p) { p.mu_twist = HUGE_VAL; }, "--mu-twist must be finite");
  expect([](Params& p) { p.k_twist = -2; }, "--k-twist");
  expect([](Params& p) { p.gamma_twist = -1; }, "--gamma-twist");
  expect([](Params& p) { p.mu_roll = 0.1; }, "--mu-roll > 0 needs a rolling spring");
  expect([](Params& p) { p.mu_twist = 0.1; }, "--mu-twist > 0 needs a twisting spring");
  expect([](Params& p) { p.rolling_measure = "type2"; },
         "--rolling-measure must be one of type3, type1 (got 'type2')");
  expect([](Params& p) { p.transport = "cayley"; }, "--transport must be one of exact, classical");
  expect([](Params& p) { p.twist_arm = "radius"; }, "--twist-arm must be one of contact, reff");
  Params p;
  try {
    apply_preset("seed-4d", p);
    FAIL("accepted an unknown preset");
  } catch (const ParameterError& e) {
    CHECK(std::string(e.what()).find("unknown preset") != std::string::npos);
  }
  // every preset is valid
  for (const char* name : {"quick", "tiny", "seed-2d", "seed-3d"}) {
    Params ok;
    apply_preset(name, ok);
    ok.out = temp_dir("params_ok");
    CAPTURE(name);
    CHECK_NOTHROW(validate(ok));
  }
}

TEST_CASE("a cell that must end thinner than the neighbour cutoff is rejected before any work",
          "[dem][params]") {
  Params p;
  apply_preset("quick", p);  // final strain -0.59
  p.dim = 2;
  p.n2 = 3;
  p.out = temp_dir("thin");
  const std::string msg = error_of([&] { validate(p); });
  CAPTURE(msg);
  CHECK(msg.find("2D: 3 disks are too few for final_strain -0.59") != std::string::npos);
  CHECK(msg.find("neighbour cutoff") != std::string::npos);
  p.dim = 3;
  p.n3 = 4;
  CHECK(error_of([&] { validate(p); }).find("3D: 4 spheres are too few") != std::string::npos);
  // Only runs that must fail are refused: 3 disks to a strain of -0.3 pass the check (their
  // placement cell would be thick enough), and the neighbour list stops them during the
  // loading (the last line of defence), once the compaction has made the cell smaller.
  apply_preset("tiny", p);
  p.dim = 2;
  p.n2 = 3;
  p.final_strain = -0.3;
  p.out = temp_dir("thin");
  REQUIRE_NOTHROW(validate(p));
  Run<2> r(p, p.out);
  r.quiet = true;
  r.setup();
  r.compact();
  REQUIRE(r.phase == Run<2>::Loading);
  CHECK(error_of([&] { r.load(); }).find("cell thinner than the neighbour cutoff") !=
        std::string::npos);
}

TEST_CASE("a damaged checkpoint is refused and left as it is", "[dem][checkpoint]") {
  Params p = tiny_2d("damaged");
  const Run<2> a = checkpointed_run(p);
  const std::string path = a.checkpoint_path();
  std::vector<char> bytes = file_bytes(path);
  REQUIRE(bytes.size() > 10000);
  {
    Run<2> b(p, a.dir);
    REQUIRE_NOTHROW(b.load_checkpoint());  // the file as written loads
    CHECK(b.sys.x == a.sys.x);
  }
  for (std::size_t k = 0; k < 8; ++k) bytes[bytes.size() / 2 + k] ^= '\xff';  // flip 8 bytes
  put_bytes(path, bytes);
  Run<2> b(p, a.dir);
  const std::string msg = error_of([&] { b.load_checkpoint(); });
  CAPTURE(msg);
  CHECK(msg.find(path) != std::string::npos);
  CHECK(msg.find("is damaged (checksum mismatch)") != std::string::npos);
  CHECK(file_bytes(path) == bytes);
  // the same through --resume: refused before any work, the file still as it was
  p.resume = true;
  std::ostringstream tables;
  const std::string resumed = error_of([&] { run_dimension<2>(p, a.dir, tables); });
  CAPTURE(resumed);
  CHECK(resumed.find("is damaged (checksum mismatch)") != std::string::npos);
  CHECK(file_bytes(path) == bytes);
  CHECK(tables.str().empty());
}

TEST_CASE("a truncated checkpoint, a foreign file and other parameters are refused",
          "[dem][checkpoint]") {
  const Params p = tiny_2d("truncated");
  const Run<2> a = checkpointed_run(p);
  const std::string path = a.checkpoint_path();
  const std::vector<char> whole = file_bytes(path);
  const std::vector<char> half(whole.begin(), whole.begin() + static_cast<long>(whole.size() / 2));
  put_bytes(path, half);
  Run<2> b(p, a.dir);
  CHECK(error_of([&] { b.load_checkpoint(); }).find("is truncated") != std::string::npos);
  CHECK(file_bytes(path) == half);
  put_bytes(path, {'n', 'o', 't', ' ', 'o', 'n', 'e', '\n'});
  CHECK(error_of([&] { b.load_checkpoint(); }).find("not a checkpoint") != std::string::npos);
  put_bytes(path, whole);
  Params other = p;
  other.kn = 2e5;
  Run<2> c(other, a.dir);
  CHECK_THROWS_AS(c.load_checkpoint(), ParameterError);
  CHECK(error_of([&] { c.load_checkpoint(); }).find("parameters differ") != std::string::npos);
}

TEST_CASE("size distribution has mean 1 inside the paper's range", "[dem][sizes]") {
  for (auto [a, b] : {std::pair{0.56, 1.7}, std::pair{0.49, 1.35}}) {
    const double alpha = size_exponent(a, b);
    CHECK(power_mean(a, b, alpha) == Catch::Approx(1).epsilon(1e-10));
  }
}

TEST_CASE("the compaction servo's feedthrough is the stress's response to the cell rate in a step",
          "[dem][compaction][servo]") {
  const Params p = tiny_2d("feedthrough");  // disks: cheap (ellipses of aspect 1.5: 0.6 %, 10 s)
  Run<2> r(p, p.out);
  r.quiet = true;
  r.setup();
  r.compact();
  System<2> s = r.zero.sys;  // compacted, at rest
  s.law = contact_law(p, false);  // the compaction's frictionless law
  const Vec<2> feed = servo_feedthrough(s, p.p0);
  for (int d = 0; d < 2; ++d) {
    // one step at the cell rate 0 and at rate 0.01 along axis d: sigma_dd moves by feed(d) x 0.01
    System<2> a = s, b = s;
    a.Hdot.setZero();
    const double rate = 0.01;
    b.Hdot = rate * Vec<2>::Unit(d).asDiagonal() * s.H;
    a.step();
    b.step();
    const double response = (b.stress(d, d) - a.stress(d, d)) / p.p0 / rate;
    CAPTURE(d, feed(d), response);
    CHECK(feed(d) > 0.1);
    // expanding lowers it; to 1 %: a pair at F_n = 0 (no tension) does not follow the rate
    CHECK(-response == Catch::Approx(feed(d)).epsilon(0.01));
  }
}

TEST_CASE("a compaction servo whose gain would make it ring reaches p0",
          "[dem][compaction][servo]") {
  // servo gain 10x the default: 4 k x feed (the servo's loop factor at step frequency) passes 1
  // in the dense packing, as for the spheroids of docs/shapes-study.md. Without the cap of
  // Run::set_rates the compaction does not end: at 60,000 steps sigma_xx, sigma_yy = 1.07,
  // 0.90 p0, imbalance 0.19
  Params p = tiny_2d("servo_ring");
  p.servo_gain = 0.1;
  p.compaction_max_steps = 60000;
  validate(p);
  Run<2> r(p, p.out);
  r.quiet = true;
  r.setup();
  r.compact();
  REQUIRE(r.phase == Run<2>::Loading);
  CHECK(r.step < p.compaction_max_steps);
  CHECK(r.compaction.back().force_imbalance < p.compaction_tol_imb);
  for (int d = 0; d < 2; ++d) CHECK(r.zero.sys.stress(d, d) / p.p0 == Catch::Approx(1).epsilon(0.02));
}

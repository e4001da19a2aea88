// Tests of pass 1's paths that must give the one-pair code's bits: the spheres' step rotations
// computed once per particle (System::compute_forces), the disks' and spheres' law in lanes (the
// queue, rollkin::spring_update_lanes, the results applied in entry order) against
// contact_force one pair at a time, and the VEX and EVEX clones of the disks' and spheres' pass
// (force_pass_vex.hpp) against the generic code. One set-up
// (loaded_cloud.hpp's Pass1Case).
#include "loaded_cloud.hpp"
#include "support/catch.hpp"

#include <cmath>
#include <random>

using namespace dem;
using dem_test::Pass1Case;
using dem_test::same_pass_state;

TEST_CASE("3D: the force loop's step rotations, once per sphere, give the law's per-pair results (bitwise)",
          "[dem][rotations]") {
  // each touching pair's history and j side after System::compute_forces (the bodies' step
  // rotations from its buffer) against the plain contact_force (the law computes both per pair),
  // pair by pair from the same state; spins up to 2,000 (|w| dt up to 0.035: both branches of
  // the rotation's series), across the periodic images, with every transport
  using rollkin::HistoryTransport;
  for (const HistoryTransport tr :
       {HistoryTransport::exact, HistoryTransport::classical, HistoryTransport::project}) {
    System<3> s = dem_test::loaded_cloud<3>(400, 7.0, 13);
    dem_test::rolling_and_twisting_on(s);
    s.law.transport = tr;
    s.prepare();
    for (int k = 0; k < 40; ++k) s.step();  // histories loaded
    std::mt19937_64 g(17);
    for (auto& w : s.w)
      for (int d = 0; d < 3; ++d) w(d) = dem_test::uniform(g, -2000, 2000) / std::sqrt(3.0);
    System<3> ref = s;
    s.compute_forces();
    const Mat<3> L = ref.Hdot * ref.H.inverse();
    std::size_t touching = 0, images = 0, mismatched = 0;
    for (std::size_t i = 0; i < ref.size(); ++i)
      for (auto k = static_cast<std::size_t>(ref.list.row[i]);
           k < static_cast<std::size_t>(ref.list.row[i + 1]); ++k) {
        Entry<3>& e = ref.list.entries[k];
        const auto j = static_cast<std::size_t>(e.j);
        const Vec<3> l = ref.x[j] + ref.H * e.image() - ref.x[i];
        if (!(l.norm() < ref.rad[i] + ref.rad[j])) continue;
        ContactForce<3> c;
        REQUIRE(contact_force<3>(l, ref.rad[i], ref.rad[j], ref.v[j] - ref.v[i] + L * l, ref.w[i],
                                 ref.w[j], e.meff, ref.law.spring(), ref.dt, e.h, c) ==
                rollkin::Status::ok);
        const History<3>& h = s.list.entries[k].h;
        const JSide<3>& js = s.list.jside[static_cast<std::size_t>(e.slot)];
        if (!(h.s.tangential == e.h.s.tangential && h.s.rolling == e.h.s.rolling &&
              h.s.twist == e.h.s.twist && h.s.n == e.h.s.n && h.touching == 1 &&
              h.sliding == e.h.sliding && js.f == c.f && js.t == c.tj))
          ++mismatched;
        ++touching;
        if (e.code != code_of_image<3>(Vec<3>::Zero())) ++images;
      }
    CAPTURE(static_cast<int>(tr));
    CHECK(touching == s.n_contacts);
    CHECK(touching > 300);
    CHECK(images > 20);
    CHECK(mismatched == 0);
  }
}


TEMPLATE_TEST_CASE_SIG("pass 1's disks and spheres in lanes give the one-pair law's bits", "[dem][lanes]",
                       ((int Dim), Dim), 2, 3) {
  // the queue, the lanes (springs_lanes.hpp) and the sums in entry order against contact_force
  // one pair at a time, over 20 passes (the histories carried), rolling and twisting on, and off
  // (compiled out: sliding_only)
  for (const bool on : {true, false}) {
    CAPTURE(on);
    const Pass1Case<Dim> k(on);
    auto lanes = [&](RowsPass<Dim>& pass, auto& out) {
      if (on) pass.template run<true, false>(0, pass.x.size(), k.L, k.shift, out);
      else pass.template run<true, false, false, true>(0, pass.x.size(), k.L, k.shift, out);  // sliding_only
    };
    auto per_pair = [&](RowsPass<Dim>& pass, auto& out) {
      if (on) pass.template run<true, false, false, false, true>(0, pass.x.size(), k.L, k.shift, out);
      else pass.template run<true, false, false, true, true>(0, pass.x.size(), k.L, k.shift, out);
    };
    System<Dim> a = k.s, b = k.s;
    for (int step = 0; step < 20; ++step) {
      const auto oa = k.pass1(a, lanes), ob = k.pass1(b, per_pair);
      REQUIRE(oa.nc > 200);
      CHECK(oa.nc == ob.nc);
      CHECK(oa.sig == ob.sig);
      CHECK(oa.fc == ob.fc);
    }
    CHECK(same_pass_state(a, b));
    // the walks reached the limits the lanes must get right
    std::size_t sliding = 0, rolling = 0;
    for (const Entry<Dim>& e : a.list.entries) {
      sliding += (e.h.sliding & 1) != 0;
      rolling += (e.h.sliding & 2) != 0;
    }
    CHECK(sliding > 0);
    CHECK((rolling > 0) == on);
  }
}

#if ROLLKIN_SIMD_DISPATCH
TEMPLATE_TEST_CASE_SIG("pass 1's VEX and EVEX clones give the generic code's bits", "[dem][vex]", ((int Dim), Dim), 2, 3) {
  if (!rollkin::detail::SimdPaths::get().avx) return;  // the clone needs AVX (force_pass_vex.hpp)
  const Pass1Case<Dim> k(true);
  auto in = [&](PassEncoding e) {
    return [&k, e](RowsPass<Dim>& pass, auto& out) { run_rows<true, false>(pass, e, 0, pass.x.size(), k.L, k.shift, out); };
  };
  // the VEX clone, and the EVEX one where this build, the CPU and ROLLKIN_SIMD give it
  for (const PassEncoding enc : {PassEncoding::vex, pass_encoding()}) {
    CAPTURE(enc == PassEncoding::evex);
    System<Dim> a = k.s, b = k.s;
    const auto oa = k.pass1(a, in(PassEncoding::generic)), ob = k.pass1(b, in(enc));
    REQUIRE(oa.nc > 200);
    CHECK(oa.nc == ob.nc);
    CHECK(oa.sig == ob.sig);
    CHECK(oa.fc == ob.fc);
    CHECK(same_pass_state(a, b));
    for (int step = 0; step < 20; ++step) {  // the histories too: the clone's run continues bitwise
      k.pass1(a, in(PassEncoding::generic));
      k.pass1(b, in(enc));
    }
    CHECK(same_pass_state(a, b));
  }
}
#endif

// Tests of the DEM driver's measures (measure.hpp, through analysis.hpp's adapter): hand-built
// states with known answers (rigid motions, meshing gears, sphere rolling on a sphere, a pair
// across the periodic boundary), read back from the per-contact CSV; the statistics' one-pass
// sums (moment_sums.hpp) against vector_stats.
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "analysis_test_support.hpp"
#include "measure.hpp"
#include "moment_sums.hpp"
#include "support/catch.hpp"

using namespace analysis_test;

// ---------------------------------------------------------------------------------------------

TEST_CASE("analysis 2D: a rigid motion of three touching disks gives zero objective modes",
          "[analysis][dem]") {
  auto s = empty_state<2>(10.0, "rigid");
  // Triangle of disks with small overlaps, plus a rattler without contacts.
  const double r0 = 0.5, r1 = 0.6, r2 = 0.55;
  const double d01 = 1.09, d02 = 1.04, d12 = 1.14;  // overlaps 0.01 each
  const double ax = (d01 * d01 + d02 * d02 - d12 * d12) / (2 * d01);
  add_particle<2>(s, {2.0, 2.0}, r0);
  add_particle<2>(s, {2.0 + d01, 2.0}, r1);
  add_particle<2>(s, {2.0 + ax, 2.0 + std::sqrt(d02 * d02 - ax * ax)}, r2);
  add_particle<2>(s, {7.0, 7.0}, 0.5);
  add_contact<2>(s, 0, 1);
  add_contact<2>(s, 0, 2);
  add_contact<2>(s, 2, 1);
  const Eigen::Vector2d w(1e-3, -2e-3), x0(3.0, 1.0);
  const double omega = 3e-3;
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    const Eigen::Vector2d r = s.x[p] - x0;
    s.du[p] = w + omega * Eigen::Vector2d(-r.y(), r.x());
    s.dtheta[p](0) = omega;
  }
  const std::string dir = fresh_dir("rigid2d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);

  CHECK(sum.dim == 2);
  CHECK(sum.contacts == 3);
  CHECK(sum.particles == 4);
  CHECK(sum.effective_particles == 3);
  CHECK(sum.coordination == Catch::Approx(1.5));
  CHECK(sum.effective_coordination == Catch::Approx(2.0));
  CHECK(sum.not_ok == 0);
  CHECK(sum.type3.count == 3);
  CHECK(sum.type3.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type2.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.t2t3_max == Catch::Approx(0).margin(1e-12));
  CHECK(sum.slow_fraction == Catch::Approx(1.0));
  CHECK(sum.fast_fraction == Catch::Approx(0.0));
  CHECK(sum.twist.count == 0);  // no twist in 2D

  const Csv c = read_csv(dir + "/contacts_rigid.csv");
  REQUIRE(c.rows.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    for (const char* col : {"def_n", "def_t_x", "def_t_y", "type1xn_x", "type1xn_y", "type2_x",
                            "type2_y", "type3_x", "type3_y"})
      CHECK(c.num(k, col) == Catch::Approx(0).margin(1e-14));
    CHECK(c.num(k, "overlap") == Catch::Approx(0.01));
    CHECK(c.rows[k].at("status") == "ok");
  }
  // The particle file carries the coordination of each particle.
  const Csv p = read_csv(dir + "/particles_rigid.csv");
  REQUIRE(p.rows.size() == 4);
  CHECK(p.num(0, "contacts") == 2);
  CHECK(p.num(3, "contacts") == 0);
}

TEST_CASE("analysis 2D: a non-rigid motion is not reported as zero (the rigid test can fail)",
          "[analysis][dem]") {
  auto s = empty_state<2>(10.0, "nonrigid");
  add_particle<2>(s, {2.0, 2.0}, 0.5);
  add_particle<2>(s, {3.0, 2.0}, 0.5);
  add_contact<2>(s, 0, 1);
  s.dtheta[0](0) = 1e-3;  // p rotates alone: rolling + sliding
  const dem::StateSummary sum = dem::analyse_state(s, fresh_dir("nonrigid2d"));
  CHECK(sum.type3.mean_mag > 1e-2);
}

TEST_CASE("analysis 2D: meshing gears of theory 11.1 give Type 3 = -a w and Type 2 = +a w",
          "[analysis][dem]") {
  // p: disk a = 1 at (0,0) ... shifted into the cell; q: disk b = 2 three units to the right.
  auto s = empty_state<2>(20.0, "gears");
  s.d_eps = -0.01;
  s.mean_diameter = 2.0;  // != 1, so a missing D̄ normalisation shows
  add_particle<2>(s, {5.0, 5.0}, 1.0);
  add_particle<2>(s, {8.0, 5.0}, 2.0);
  add_contact<2>(s, 0, 1);
  const double omega = 0.01;
  s.dtheta[0](0) = omega;
  s.dtheta[1](0) = -0.5 * omega;
  const std::string dir = fresh_dir("gears2d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  const Csv c = read_csv(dir + "/contacts_gears.csv");
  REQUIRE(c.rows.size() == 1);
  CHECK(c.num(0, "n_x") == Catch::Approx(1.0));
  CHECK(c.num(0, "xc_x") == Catch::Approx(6.0));  // touching: contact point on p's surface
  CHECK(c.num(0, "def_n") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "def_t_y") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type3_x") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type3_y") == Catch::Approx(-0.01));
  CHECK(c.num(0, "type2_y") == Catch::Approx(+0.01));
  CHECK(c.num(0, "type1xn_y") == Catch::Approx(-0.015));  // dθ^rel (e3 × n)
  CHECK(c.num(0, "type3_rate") == Catch::Approx(0.5));    // 0.01 / (D̄ |dε|) = 0.01 / 0.02
  CHECK(c.num(0, "type2_rate") == Catch::Approx(0.5));
  CHECK(sum.type3.mean_mag == Catch::Approx(0.5));
  CHECK(sum.type3.abs_mean == Catch::Approx(0.5));
  CHECK(sum.type3.std_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type2.mean_mag == Catch::Approx(0.5));
  CHECK(sum.type2.abs_mean == Catch::Approx(0.5));
  CHECK(sum.t2t3_max == Catch::Approx(0).margin(1e-12));
  CHECK(sum.not_ok == 0);
}

TEST_CASE("analysis 2D: statistics of two gear pairs (mean vector, magnitudes, fractions)",
          "[analysis][dem]") {
  auto s = empty_state<2>(20.0, "two");
  s.d_eps = -0.01;
  s.mean_diameter = 1.0;
  add_particle<2>(s, {2.0, 2.0}, 1.0);
  add_particle<2>(s, {5.0, 2.0}, 2.0);
  add_particle<2>(s, {2.0, 10.0}, 1.0);
  add_particle<2>(s, {5.0, 10.0}, 2.0);
  add_contact<2>(s, 0, 1);
  add_contact<2>(s, 2, 3);
  s.dtheta[0](0) = 0.002;  // Type 3 = (0, -0.002): rate 0.2 (slow)
  s.dtheta[1](0) = -0.001;
  s.dtheta[2](0) = -0.07;  // Type 3 = (0, +0.07): rate 7 (fast)
  s.dtheta[3](0) = 0.035;
  const dem::StateSummary sum = dem::analyse_state(s, fresh_dir("two2d"));
  CHECK(sum.type3.count == 2);
  CHECK(sum.type3.abs_mean == Catch::Approx(3.4));  // |((0,-0.2) + (0,7)) / 2|
  CHECK(sum.type3.mean_mag == Catch::Approx(3.6));
  CHECK(sum.type3.std_mag == Catch::Approx(3.4));  // population std of {0.2, 7}
  CHECK(sum.type2.abs_mean == Catch::Approx(3.4));
  CHECK(sum.fast_fraction == Catch::Approx(0.5));
  CHECK(sum.slow_fraction == Catch::Approx(0.5));
  CHECK(sum.effective_particles == 0);  // every particle has one contact
  CHECK(sum.effective_coordination == 0.0);
  CHECK(sum.coordination == Catch::Approx(1.0));
}

TEST_CASE("analysis 2D: overlapping gears - mid-overlap contact point, Type 2 vs Type 3 gap",
          "[analysis][dem]") {
  auto s = empty_state<2>(20.0, "overlap");
  s.d_eps = -0.01;
  const double a = 1.0, b = 2.0, dist = 2.9;  // δ = 0.1
  add_particle<2>(s, {5.0, 5.0}, a);
  add_particle<2>(s, {5.0 + dist, 5.0}, b);
  add_contact<2>(s, 0, 1);
  s.dtheta[0](0) = 0.01;
  s.dtheta[1](0) = -0.005;
  s.du[1] = Eigen::Vector2d(0, 2e-4);  // plus some sliding
  const std::string dir = fresh_dir("overlap2d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  const double delta = a + b - dist;
  const Ref2D ref = ref2d(a, b, a - delta / 2, b - delta / 2, 0.01, -0.005, 2e-4);
  const Csv c = read_csv(dir + "/contacts_overlap.csv");
  CHECK(c.num(0, "overlap") == Catch::Approx(delta));
  CHECK(c.num(0, "xc_x") == Catch::Approx(5.0 + a - delta / 2));
  CHECK(c.num(0, "def_t_y") == Catch::Approx(ref.def_t));
  CHECK(c.num(0, "type3_y") == Catch::Approx(ref.type3));
  CHECK(c.num(0, "type2_y") == Catch::Approx(ref.type2));
  const double gap = std::abs(ref.type2 + ref.type3) / (s.mean_diameter * 0.01);
  REQUIRE(gap > 1e-3);  // O(δ) disagreement, visible
  CHECK(sum.t2t3_max == Catch::Approx(gap));
  CHECK(sum.t2t3_mean == Catch::Approx(gap));
  CHECK(sum.t2t3_rel == Catch::Approx(std::abs(ref.type2 + ref.type3) / std::abs(ref.type3)));
}

TEST_CASE("analysis 3D: sphere rolling on a sphere with twist, theory 11.2 and 11.6",
          "[analysis][dem]") {
  auto s = empty_state<3>(10.0, "roll3d");
  s.d_eps = -1e-3;
  s.mean_diameter = 2.0;  // rolling is divided by D̄|dε|, twist and Type 1 by |dε| only
  add_particle<3>(s, {2.0, 2.0, 2.0}, 1.0);
  add_particle<3>(s, {2.0, 2.0, 3.5}, 0.5);
  add_contact<3>(s, 0, 1);
  const double dx = 1e-3;
  s.du[1] = Eigen::Vector3d(dx, 0, 0);
  s.dtheta[1] = Eigen::Vector3d(0, dx / 0.5, 3e-3);
  const std::string dir = fresh_dir("roll3d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  const Csv c = read_csv(dir + "/contacts_roll3d.csv");
  REQUIRE(c.rows.size() == 1);
  CHECK(c.num(0, "type3_x") == Catch::Approx(dx / 1.5));
  CHECK(c.num(0, "type3_y") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type3_z") == Catch::Approx(0).margin(1e-15));
  CHECK(c.num(0, "type2_x") == Catch::Approx(-dx / 1.5));
  CHECK(c.num(0, "type1xn_x") == Catch::Approx(2e-3));
  CHECK(c.num(0, "twist") == Catch::Approx(3e-3));
  for (const char* col : {"def_n", "def_t_x", "def_t_y", "def_t_z"})
    CHECK(c.num(0, col) == Catch::Approx(0).margin(1e-15));
  CHECK(sum.type3.mean_mag == Catch::Approx(dx / 1.5 / 2e-3));
  CHECK(sum.twist.count == 1);
  CHECK(sum.twist.abs_mean == Catch::Approx(3.0));  // 3e-3 / |dε|
  CHECK(sum.twist.mean_mag == Catch::Approx(3.0));
  CHECK(sum.type1.mean_mag == Catch::Approx(2.0));  // |dθ^rel × n| / |dε|
  CHECK(sum.t2t3_max == Catch::Approx(0).margin(1e-12));
}

TEST_CASE("analysis 3D: rigid rotation of a periodic cell with a boundary contact gives zero modes",
          "[analysis][dem]") {
  auto s = empty_state<3>(10.0, "rigid3d");
  add_particle<3>(s, {9.6, 5.0, 5.0}, 0.5);
  add_particle<3>(s, {0.45, 5.2, 4.9}, 0.4);  // its image at x + 10 e1 touches particle 0
  add_particle<3>(s, {9.6, 5.0, 5.93}, 0.45);
  add_particle<3>(s, {0.4, 5.0, 5.93}, 0.4);
  add_contact<3>(s, 0, 1, Eigen::Vector3i(1, 0, 0));
  add_contact<3>(s, 0, 2);
  add_contact<3>(s, 2, 3, Eigen::Vector3i(1, 0, 0));
  const Eigen::Vector3d w(1e-3, -2e-3, 5e-4), Om(2e-3, -1e-3, 3e-3), x0(1, 2, 3);
  Eigen::Matrix3d Wx;
  Wx << 0, -Om.z(), Om.y(), Om.z(), 0, -Om.x(), -Om.y(), Om.x(), 0;
  s.d_cell = Wx * s.cell;  // the cell rotates with the observer
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    s.du[p] = w + Om.cross(s.x[p] - x0);
    s.dtheta[p] = Om;
  }
  const std::string dir = fresh_dir("rigid3d");
  const dem::StateSummary sum = dem::analyse_state(s, dir);
  CHECK(sum.not_ok == 0);
  CHECK(sum.type3.count == 3);
  CHECK(sum.type3.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type2.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.twist.mean_mag == Catch::Approx(0).margin(1e-12));
  CHECK(sum.type1.mean_mag == Catch::Approx(0).margin(1e-12));
  const Csv c = read_csv(dir + "/contacts_rigid3d.csv");
  for (std::size_t k = 0; k < c.rows.size(); ++k)
    for (const char* col : {"def_n", "def_t_x", "def_t_y", "def_t_z"})
      CHECK(c.num(k, col) == Catch::Approx(0).margin(1e-14));
  // Without the cell's rotation the boundary contacts are deformed (d_cell·image matters).
  s.d_cell.setZero();
  const dem::StateSummary bad = dem::analyse_state(s, fresh_dir("rigid3d_bad"));
  CHECK(bad.type3.mean_mag > 1e-3);
}

TEMPLATE_TEST_CASE_SIG("analysis: a contact across the periodic boundary equals the interior pair",
                       "[analysis][dem]", ((int Dim), Dim), 2, 3) {
  using V = dem::Vec<Dim>;
  using I = Eigen::Matrix<int, Dim, 1>;
  // State A: q's image across the upper x boundary (and, in 3D, the lower z boundary).
  auto a = empty_state<Dim>(10.0, "across");
  a.cell(1, 0) = 0.7;  // a sheared cell: the image shift is cell·image, not box·image
  V xp = V::Constant(5.0), xq = V::Constant(5.0);
  I img = I::Zero();
  xp(0) = 9.7;
  xq(0) = 0.3;
  xq(1) = 5.15 - 0.7;
  img(0) = 1;
  if constexpr (Dim == 3) {
    xp(2) = 0.2;
    xq(2) = 9.9;
    img(2) = -1;
  }
  add_particle<Dim>(a, xp, 0.4);
  add_particle<Dim>(a, xq, 0.3);
  add_contact<Dim>(a, 0, 1, img);
  a.d_cell = -1e-3 * a.cell;
  a.d_cell(1, 1) = 5e-4 * 10.0;
  a.du[0] = V::Constant(1e-4);
  a.du[1] = V::Constant(-2e-4);
  a.dtheta[0] = dem::Rot<Dim>::Constant(3e-4);
  a.dtheta[1] = dem::Rot<Dim>::Constant(-1e-4);
  // State B: the same pair translated into the interior, q's image motion written out.
  auto b = a;
  b.label = "inside";
  const V shift = a.cell * img.template cast<double>();
  const V t = V::Constant(-4.0);
  b.x[0] = a.x[0] + t;
  b.x[1] = a.x[1] + shift + t;
  b.du[1] = a.du[1] + a.d_cell * img.template cast<double>();
  b.contacts[0].image = I::Zero();
  const std::string dir = fresh_dir("periodic" + std::to_string(Dim));
  const dem::StateSummary sa = dem::analyse_state(a, dir);
  const dem::StateSummary sb = dem::analyse_state(b, dir);
  const Csv ca = read_csv(dir + "/contacts_across.csv"),
            cb = read_csv(dir + "/contacts_inside.csv");
  REQUIRE(ca.rows.size() == 1);
  CHECK(ca.num(0, "overlap") == Catch::Approx(0.7 - (shift + xq - xp).norm()));
  CHECK(ca.num(0, "overlap") > 0);
  for (const std::string& col : ca.header) {
    if (col == "status" || col.rfind("image", 0) == 0 || col.rfind("xc", 0) == 0) continue;
    INFO("column " << col);
    CHECK(ca.num(0, col) == Catch::Approx(cb.num(0, col)).margin(1e-15));
  }
  CHECK(ca.num(0, "xc_x") == Catch::Approx(cb.num(0, "xc_x") - t(0)));
  CHECK(sa.type3.mean_mag > 0.01);  // a non-trivial motion
  CHECK(sa.type3.mean_mag == Catch::Approx(sb.type3.mean_mag));
  CHECK(sa.type2.mean_mag == Catch::Approx(sb.type2.mean_mag));
  CHECK(sa.t2t3_max == Catch::Approx(sb.t2t3_max));
  // Dropping the image's cell motion changes the answer: the d_cell·image term is needed.
  auto c = a;
  c.label = "nocell";
  c.d_cell.setZero();
  const dem::StateSummary sc = dem::analyse_state(c, dir);
  CHECK(std::abs(sc.type3.mean_mag - sa.type3.mean_mag) > 1e-3);
  // The contact line goes to the image position, not to the wrapped particle.
  std::size_t np = 0, nc = 0;
  auto arr = read_vtp(dir + "/contacts_across.vtp", np, nc);
  REQUIRE(np == 2);
  REQUIRE(nc == 1);
  const V img_pos = xq + shift;
  for (int k = 0; k < Dim; ++k)
    CHECK(arr["Points"][3 + static_cast<std::size_t>(k)] == Catch::Approx(img_pos(k)));
}


TEST_CASE("measures: hand-filled contact inputs give the gear answers, linearly in the motion",
          "[analysis][measure]") {
  // meshing gears of theory 11.1, filled as a LAMMPS reader would: centres, radii, motion
  dem::ContactInput<2> in;
  in.x_p = dem::Vec<2>(0.0, 0.0);
  in.x_q = dem::Vec<2>(3.0, 0.0);
  in.r_p = 1.0;
  in.r_q = 2.0;
  in.dtheta_p(0) = 0.01;
  in.dtheta_q(0) = -0.005;
  const dem::ContactMeasures<2> m = dem::measure_contact(in);
  REQUIRE(m.ok());
  CHECK(m.x_c.x() == Catch::Approx(1.0));
  CHECK(m.type3.y() == Catch::Approx(-0.01));
  CHECK(m.type2.y() == Catch::Approx(0.01));
  CHECK(m.type1_x_n.y() == Catch::Approx(-0.015));
  CHECK(m.def_n == Catch::Approx(0).margin(1e-15));
  // the same motion as rates, 100 times faster: 100 times the measures
  dem::ContactInput<2> rates = in;
  rates.dtheta_p *= 100;
  rates.dtheta_q *= 100;
  CHECK(dem::measure_contact(rates).type3.y() == Catch::Approx(-1.0));
  // statistics with D̄ = 2 and dε = -0.01: |Type 3| / (D̄ |dε|) = 0.5
  const dem::RollingStats st = dem::rolling_stats<2>({m}, 2.0, -0.01);
  CHECK(st.type3.count == 1);
  CHECK(st.type3.mean_mag == Catch::Approx(0.5));
  CHECK(st.type2.mean_mag == Catch::Approx(0.5));
  CHECK(st.not_ok == 0);
  // fabric of any contact list with indices i, j: 4 particles, 3 contacts, one particle on 3
  struct Pair {
    int i, j;
  };
  const std::vector<Pair> pairs{{0, 1}, {1, 2}, {3, 1}};
  CHECK(dem::contact_counts(4, pairs) == std::vector<int>{1, 3, 1, 1});
  const dem::Fabric f = dem::fabric(4, pairs);
  CHECK(f.contacts == 3);
  CHECK(f.particles == 4);
  CHECK(f.effective_particles == 1);
  CHECK(f.coordination == Catch::Approx(1.5));
  CHECK(f.effective_coordination == Catch::Approx(6.0));
}

// ---------------------------------------------------------------------------------------------

TEMPLATE_TEST_CASE_SIG("moment sums: moment_add_rows (SoA, vectorised) equals moment_add per "
                       "vector and vector_stats, to rounding",
                       "[analysis][dem][moments]", ((int N), N), 1, 2, 3) {
  std::mt19937 rng(20261223);
  std::uniform_real_distribution<double> u(-2.0, 3.0);
  for (const std::ptrdiff_t n : {std::ptrdiff_t(1), std::ptrdiff_t(2), std::ptrdiff_t(37)}) {
    const std::ptrdiff_t stride = n + 3;  // rows with room between them: the stride is used
    std::vector<double> rows(static_cast<std::size_t>(N * stride), 1e300);
    std::vector<Eigen::Matrix<double, N, 1>> vecs(static_cast<std::size_t>(n));
    double by_vector[dem::moment_size<N>] = {}, by_rows[dem::moment_size<N>] = {};
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      for (int c = 0; c < N; ++c) vecs[static_cast<std::size_t>(k)](c) = rows[static_cast<std::size_t>(c * stride + k)] = u(rng);
      dem::moment_add<N>(by_vector, vecs[static_cast<std::size_t>(k)].data());
    }
    dem::moment_add_rows<N>(by_rows, rows.data(), stride, n);
    for (int e = 0; e < dem::moment_size<N>; ++e)
      CHECK(by_rows[e] == Approx(by_vector[e]).epsilon(1e-14).margin(1e-14));
    const dem::VectorStats got = dem::moment_stats<N>(by_rows, 2.0);
    const dem::VectorStats ref = dem::vector_stats<N>(vecs);
    CHECK(got.count == ref.count);
    CHECK(got.abs_mean == Approx(ref.abs_mean / 2.0).epsilon(1e-12));
    CHECK(got.mean_mag == Approx(ref.mean_mag / 2.0).epsilon(1e-12));
    // one pass: Σ|v|²/n − mean², off by about √ε mean where the std is 0 (n = 1; moment_sums.hpp)
    CHECK(got.std_mag == Approx(ref.std_mag / 2.0).epsilon(1e-12).margin(n == 1 ? 1e-7 * got.mean_mag : 0.0));
  }
  double none[dem::moment_size<N>] = {};
  dem::moment_add_rows<N>(none, nullptr, 0, 0);  // no vectors: nothing added
  for (int e = 0; e < dem::moment_size<N>; ++e) CHECK(none[e] == 0.0);
}

TEMPLATE_TEST_CASE_SIG("moment sums: moment_add_rows on the CPU's AVX gives the SSE2 code's bits",
                       "[analysis][dem][moments]", ((int N), N), 1, 2, 3) {
#if DEM_MOMENT_AVX
  if (!dem::moment_avx()) {
    WARN("this CPU has no AVX: the AVX loop is not exercised");
    return;
  }
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> u(-2.0, 3.0), e(-30.0, 30.0);
  for (const std::ptrdiff_t n : {std::ptrdiff_t(3), std::ptrdiff_t(4), std::ptrdiff_t(1001)}) {
    const std::ptrdiff_t stride = n + 5;
    std::vector<double> rows(static_cast<std::size_t>(N * stride));
    for (double& x : rows) x = u(rng) * std::exp2(e(rng));  // magnitudes over 18 decades
    double sse2[dem::moment_size<N>] = {}, avx[dem::moment_size<N>] = {};
    dem::moment_add_rows<N>(sse2, rows.data(), stride, n, false);
    dem::moment_add_rows<N>(avx, rows.data(), stride, n);
    CAPTURE(n);
    CHECK(std::memcmp(sse2, avx, sizeof sse2) == 0);
  }
#else
  SUCCEED("not an x86-64 build without -mavx: one loop only");
#endif
}

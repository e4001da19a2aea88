// Tests of the measured states of ellipse runs (analysis.hpp, measure_contact.hpp on the
// contact solver's geometry): at every contact Type 3 is the closed form of eq. (11) with the
// ellipses' own curvatures (computed here from the parametric form, not by the library), the
// shape diagnostics of the table behave as theory §3.6 and §4 say for disks and for ellipses,
// and the per-state files carry the shapes (CSV columns, VTK tensors for ParaView's glyphs).
#include "analysis.hpp"
#include "analysis_test_support.hpp"
#include "driver_test_support.hpp"
#include "params_validate.hpp"
#include "placement.hpp"
#include "protocol.hpp"
#include "support/catch.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace dem;

namespace {

std::string measures_dir(const std::string& name) {
  return dem_test::fresh_temp_dir("rollkin_dem_measures_" + name);
}

/// A measured state of a small frictional packing: 80 particles of the shape placed as the
/// driver does, compressed for 300 steps with friction on, then one measured increment
/// (Run::measure, as the driver's zero/peak/steady states).
StateIncrement<2> sheared_state(const std::string& shape, double aspect) {
  Params p;
  apply_preset("tiny", p);
  p.dim = 2;
  p.n2 = 80;
  p.shape = shape;
  p.aspect = aspect;
  p.phi0_2 = 0.45;
  p.out = measures_dir("state_" + shape);
  validate(p);
  Run<2> r(p, p.out);
  r.quiet = true;
  r.setup();
  r.sys.law = contact_law(p, true);  // friction on
  std::mt19937_64 g(11);
  for (auto& v : r.sys.v) v = Vec<2>(uniform01(g) - 0.5, uniform01(g) - 0.5);
  for (auto& w : r.sys.w) w(0) = 4 * (uniform01(g) - 0.5);
  const double shrink = 1 - std::sqrt(r.sys.solid_volume() / r.sys.volume() / 0.72);
  r.sys.Hdot = -shrink / (300 * r.sys.dt) * r.sys.H;
  for (int k = 0; k < 300; ++k) r.sys.step();
  r.phase = Run<2>::Loading;
  r.H0v = r.sys.H(1, 1);
  return r.measure("m", r.sys, r.step, r.servo_int);
}

/// Curvature of the ellipse (a, b) at the body-frame surface point X: κ = ab/(a² s² + b² c²)^{3/2}
/// with X = (a c, b s) (the parametric form).
double ellipse_curvature(const Vec<2>& X, const Vec<2>& ab) {
  const double c = X(0) / ab(0), s = X(1) / ab(1);
  const double t = ab(0) * ab(0) * s * s + ab(1) * ab(1) * c * c;
  return ab.prod() / (t * std::sqrt(t));
}

/// Per-contact curvatures of the state's contact k, at the solver's surface points
/// x^p = x^c + ½δ n and x^q = x^c − ½δ n (δ = n·(x^p − x^q); disks: 1/r).
std::pair<double, double> curvatures(const StateIncrement<2>& s, const ContactRecord<2>& c,
                                     const ContactMeasures<2>& m) {
  const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
  if (s.semi_axes.empty()) return {1 / s.radius[i], 1 / s.radius[j]};
  const Vec<2> xp = m.x_c + 0.5 * m.overlap * m.n, xq = m.x_c - 0.5 * m.overlap * m.n;
  return {ellipse_curvature(s.orientation[i].transpose() * (xp - m.x_p), s.semi_axes[i]),
          ellipse_curvature(s.orientation[j].transpose() * (xq - m.x_q), s.semi_axes[j])};
}

/// The sums behind the table's ratio and the bound on its distance from 1 (see the test).
struct RatioSums {
  double t3 = 0, t1 = 0, coupling = 0, worst_closed_form = 0, worst_normal_angle = 0;
  long contacts = 0;
};

RatioSums ratio_sums(const StateIncrement<2>& s, const std::vector<ContactMeasures<2>>& ms) {
  RatioSums r;
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const ContactMeasures<2>& m = ms[k];
    REQUIRE(m.ok());
    const auto [kp, kq] = curvatures(s, s.contacts[k], m);
    const double r_eff = 1 / (kp + kq);
    // eq. (11) in 2D with K = −κ t tᵀ: T3 = R_eff (dθ^rel × n) + ½ (κq − κp)/(κp + κq) dū
    const Vec<2> coupling = 0.5 * (kq - kp) / (kp + kq) * m.def_t;
    const Vec<2> closed = r_eff * m.type1_x_n + coupling;
    const double scale = r_eff * m.type1_x_n.norm() + m.def_t.norm() + 1e-300;
    r.worst_closed_form = std::max(r.worst_closed_form, (m.type3 - closed).norm() / scale);
    CHECK(m.r_eff == Catch::Approx(r_eff).epsilon(1e-8));
    r.t3 += m.type3.norm();
    r.t1 += m.r_eff * m.type1_x_n.norm();
    r.coupling += coupling.norm();
    const Vec<2> line = (m.x_q - m.x_p).normalized();
    r.worst_normal_angle =
        std::max(r.worst_normal_angle, std::atan2(std::abs(line(0) * m.n(1) - line(1) * m.n(0)), line.dot(m.n)));
    ++r.contacts;
  }
  return r;
}

}  // namespace

TEST_CASE("ellipse measured states: Type 3 is eq. (11) with the ellipses' curvatures, and the "
          "shape diagnostics part from the disks'",
          "[dem][ellipse][measures]") {
  const StateIncrement<2> d = sheared_state("disk", 1), e = sheared_state("ellipse", 2);
  REQUIRE(d.semi_axes.empty());
  REQUIRE(e.semi_axes.size() == e.x.size());
  std::vector<ContactMeasures<2>> md, me;
  for (const auto& c : d.contacts) md.push_back(measure_contact(contact_input(d, c)));
  for (const auto& c : e.contacts) me.push_back(measure_contact(contact_input(e, c)));
  const RatioSums rd = ratio_sums(d, md), re = ratio_sums(e, me);
  const StateSummary sd = summarise(d, md), se = summarise(e, me);
  WARN("disks: " << rd.contacts << " contacts, Type 3 against the closed form " << rd.worst_closed_form
       << ", ratio " << sd.t3_t1_ratio << " (sliding coupling " << rd.coupling / rd.t1
       << "), angle T2 vs -T3 " << sd.t2t3_angle << " deg");
  WARN("ellipses (aspect 2): " << re.contacts << " contacts, Type 3 against the closed form "
       << re.worst_closed_form << ", normal off the centre line by up to " << re.worst_normal_angle
       << " rad, ratio " << se.t3_t1_ratio << " (sliding coupling " << re.coupling / re.t1
       << "), angle T2 vs -T3 " << se.t2t3_angle << " deg");
  CHECK(rd.contacts > 40);
  CHECK(re.contacts > 40);
  CHECK(se.not_ok == 0);
  // the general path on the solver's geometry: eq. (11) with independent curvatures
  CHECK(rd.worst_closed_form < 1e-9);
  CHECK(re.worst_closed_form < 1e-7);
  CHECK(re.worst_normal_angle > 0.1);  // the solver's normal, not the centre line
  CHECK(rd.worst_normal_angle < 1e-12);
  // the table's ratio is Σ|T3| / Σ R_eff|T1 × n| ...
  CHECK(sd.t3_t1_ratio == Catch::Approx(rd.t3 / rd.t1).epsilon(1e-12));
  CHECK(se.t3_t1_ratio == Catch::Approx(re.t3 / re.t1).epsilon(1e-12));
  // ... and in 2D it leaves 1 only by the sliding coupling (triangle inequality), disks or not
  CHECK(std::abs(rd.t3 - rd.t1) <= rd.coupling * (1 + 1e-9));
  CHECK(std::abs(re.t3 - re.t1) <= re.coupling * (1 + 1e-9));
  // Type 2 is −Type 3 for disks up to O(δ/ρ) (theory §4.1); for ellipses with centroid
  // references it is not (theory §4): their angle
  CHECK(sd.t2t3_angle < 0.01);
  CHECK(se.t2t3_angle > 1.0);
  CHECK(se.t2t3_rel > 10 * sd.t2t3_rel);
}

TEST_CASE("ellipse measured states: the files carry the shapes, disks' files do not",
          "[dem][ellipse][measures]") {
  using analysis_test::read_csv;
  using analysis_test::read_vtp;
  const StateIncrement<2> e = sheared_state("ellipse", 1.5);
  const std::string dir = measures_dir("files");
  const StateSummary r = analyse_state<2>(e, dir);
  CHECK(r.not_ok == 0);
  const analysis_test::Csv pc = read_csv(dir + "/particles_m.csv");
  const analysis_test::Csv cc = read_csv(dir + "/contacts_m.csv");
  REQUIRE(pc.rows.size() == e.x.size());
  REQUIRE(cc.rows.size() == e.contacts.size());
  std::size_t np = 0, nc = 0;
  const auto pv = read_vtp(dir + "/particles_m.vtp", np, nc);
  REQUIRE(pv.count("shape_tensor") == 1);
  REQUIRE(pv.count("orientation") == 1);
  REQUIRE(pv.count("major_axis") == 1);
  for (std::size_t k = 0; k < e.x.size(); ++k) {
    const double angle = std::atan2(e.orientation[k](1, 0), e.orientation[k](0, 0));
    CHECK(pc.num(k, "angle") == Catch::Approx(angle).margin(1e-8));
    CHECK(pc.num(k, "semi_axis_x") == Catch::Approx(e.semi_axes[k](0)));
    CHECK(pc.num(k, "semi_axis_y") == Catch::Approx(e.semi_axes[k](1)));
    // the shape tensor (ParaView's Tensor Glyph) has the semi-axes along the body axes
    Eigen::Matrix3d T;
    for (int a = 0; a < 9; ++a) T(a / 3, a % 3) = pv.at("shape_tensor").at(9 * k + static_cast<std::size_t>(a));
    const Eigen::Vector3d ax(e.orientation[k](0, 0), e.orientation[k](1, 0), 0);
    CHECK((T * ax - e.semi_axes[k](0) * ax).norm() < 1e-8);
    // the quaternion (w, x, y, z) of a rotation about e3 by the angle
    CHECK(pv.at("orientation").at(4 * k) == Catch::Approx(std::cos(angle / 2)).margin(1e-8));
    CHECK(std::abs(pv.at("orientation").at(4 * k + 3)) == Catch::Approx(std::abs(std::sin(angle / 2))).margin(1e-8));
  }
  for (std::size_t k = 0; k < cc.rows.size(); ++k) CHECK(cc.num(k, "r_eff") > 0);
  // the ovals' arc radii are the ovals' only (test_oval_driver.cpp)
  CHECK(std::find(pc.header.begin(), pc.header.end(), "r1") == pc.header.end());
  CHECK(pv.count("r1") == 0);
  // a disk state writes none of them
  const StateIncrement<2> d = sheared_state("disk", 1);
  const std::string dd = measures_dir("files_disk");
  analyse_state<2>(d, dd);
  const analysis_test::Csv dp = read_csv(dd + "/particles_m.csv");
  CHECK(std::find(dp.header.begin(), dp.header.end(), "angle") == dp.header.end());
  CHECK(read_csv(dd + "/contacts_m.csv").rows.at(0).count("r_eff") == 0);
  CHECK(read_vtp(dd + "/particles_m.vtp", np, nc).count("shape_tensor") == 0);
}

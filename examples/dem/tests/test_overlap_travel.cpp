// Tests of the contact-point travel of overlapping bodies (rollkin::overlap_travel, theory
// §3.6.1) against finite motions: at δ = 0 it is rollkin::contact_travel's tangential part; for
// overlapping ellipses/ellipsoids under small finite rigid motions it matches the travel of the
// solver's surface points in each body's frame to second order, where the touching-surface
// travel misses by a term of order δ/ρ.
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <rollkin/rolling.hpp>

#include "shapes/ellipsoid_contact.hpp"
#include "support/catch.hpp"

using namespace dem;
using namespace dem::shapes;

namespace {

template <int Dim>
Mat<Dim> rotation_by(const Rot<Dim>& w) {
  if constexpr (Dim == 2) {
    const double c = std::cos(w(0)), s = std::sin(w(0));
    return (Mat<2>() << c, -s, s, c).finished();
  } else {
    const double a = w.norm();
    return a > 0 ? Mat<3>(Eigen::AngleAxisd(a, w / a).toRotationMatrix()) : Mat<3>::Identity();
  }
}

template <int Dim>
Vec<Dim> gaussian_vec(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Vec<Dim> v;
  for (int i = 0; i < Dim; ++i) v(i) = g(rng);
  return v;
}

/// A random overlapping pair: q placed so that its point with outward normal −n sits δ inside
/// p's point with normal n (semi-axes 0.5..1.5).
template <int Dim>
std::pair<Ellipsoid<Dim>, Ellipsoid<Dim>> overlapping_pair(std::mt19937& rng, double delta) {
  std::uniform_real_distribution<double> u(0.5, 1.5);
  Ellipsoid<Dim> p, q;
  for (auto* e : {&p, &q}) {
    for (int i = 0; i < Dim; ++i) e->semi_axes(i) = u(rng);
    Rot<Dim> w;
    for (int i = 0; i < w.size(); ++i) w(i) = 3 * (u(rng) - 1);
    e->R = rotation_by<Dim>(w);
  }
  const Vec<Dim> n = gaussian_vec<Dim>(rng).normalized();
  const Support<Dim> sp = support<Dim>(p.support_matrix(), n);
  const Support<Dim> sq = support<Dim>(q.support_matrix(), Vec<Dim>(-n));
  q.centre = p.centre + sp.offset - delta * n - sq.offset;
  return {p, q};
}

template <int Dim>
rollkin::Contact<double, Dim> library_contact(const Ellipsoid<Dim>& p, const Ellipsoid<Dim>& q,
                                              const EllipsoidContact<Dim>& c) {
  return rollkin::make_contact(p.centre, q.centre, c.x_c, c.n, c.K_p, c.K_q).value();
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("overlap travel: at zero overlap it is rollkin's contact travel",
                       "[shapes][travel]", ((int Dim), Dim), 2, 3) {
  std::mt19937 rng(18101);
  for (int k = 0; k < 30; ++k) {
    const auto [p, q] = overlapping_pair<Dim>(rng, 1e-9);  // δ = 0 up to rounding could be a gap
    const auto c = ellipsoid_contact(p, q);
    REQUIRE(c.touching());
    const auto rc = library_contact(p, q, c);
    const rollkin::PairMotion<double, Dim> m{
        gaussian_vec<Dim>(rng), gaussian_vec<Dim>(rng),
        Rot<Dim>(gaussian_vec<Dim>(rng).template head<Rot<Dim>::RowsAtCompileTime>()),
        Rot<Dim>(gaussian_vec<Dim>(rng).template head<Rot<Dim>::RowsAtCompileTime>())};
    const auto lib = rollkin::contact_travel(rc, m).value();
    const auto mine = rollkin::overlap_travel(rc, m, 0.0).value();
    const Mat<Dim> P = Mat<Dim>::Identity() - c.n * c.n.transpose();
    CHECK((mine.dr_p - P * lib.dr_p).norm() < 1e-11 * (1 + lib.dr_p.norm()));
    CHECK((mine.dr_q - P * lib.dr_q).norm() < 1e-11 * (1 + lib.dr_q.norm()));
  }
}

TEMPLATE_TEST_CASE_SIG(
    "overlap travel: finite rigid motions of overlapping bodies, second order, the touching "
    "form misses by O(delta/rho)",
    "[shapes][travel]", ((int Dim), Dim), 2, 3) {
  std::mt19937 rng(18102);
  const double delta = 0.03;
  double worst_overlap_form[2] = {0, 0}, mean_touching_form = 0, worst_touching_form = 0;
  for (int k = 0; k < 40; ++k) {
    CAPTURE(k);
    const auto [p, q] = overlapping_pair<Dim>(rng, delta);
    const auto c = ellipsoid_contact(p, q);
    REQUIRE(c.touching());
    REQUIRE(c.overlap == Catch::Approx(delta).margin(1e-10));
    const auto rc = library_contact(p, q, c);
    const Vec<Dim> du_p = gaussian_vec<Dim>(rng), du_q = gaussian_vec<Dim>(rng);
    Rot<Dim> dth_p, dth_q;
    for (int i = 0; i < dth_p.size(); ++i) {
      dth_p(i) = gaussian_vec<Dim>(rng)(0);
      dth_q(i) = gaussian_vec<Dim>(rng)(0);
    }
    const rollkin::PairMotion<double, Dim> m{du_p, du_q, dth_p, dth_q};
    const auto predicted = rollkin::overlap_travel(rc, m, c.overlap).value();
    const auto touching = rollkin::contact_travel(rc, m).value();
    const Mat<Dim> P = Mat<Dim>::Identity() - c.n * c.n.transpose();
    const double scale = predicted.dr_p.norm() + predicted.dr_q.norm();
    REQUIRE(scale > 0.1);
    int level = 0;
    for (const double eps : {1e-4, 5e-5}) {
      auto pm = p, qm = q;
      pm.centre += eps * du_p;
      qm.centre += eps * du_q;
      pm.R = rotation_by<Dim>(Rot<Dim>(eps * dth_p)) * p.R;
      qm.R = rotation_by<Dim>(Rot<Dim>(eps * dth_q)) * q.R;
      const auto cm = ellipsoid_contact(pm, qm, c.n);
      REQUIRE(cm.touching());
      // the surface points' travel in each body's frame, back in the old global axes
      const Vec<Dim> dr_p =
          p.R * (pm.R.transpose() * (cm.x_p - pm.centre) - p.R.transpose() * (c.x_p - p.centre)) /
          eps;
      const Vec<Dim> dr_q =
          q.R * (qm.R.transpose() * (cm.x_q - qm.centre) - q.R.transpose() * (c.x_q - q.centre)) /
          eps;
      const double err = ((dr_p - predicted.dr_p).norm() + (dr_q - predicted.dr_q).norm()) / scale;
      const double err_touching =
          ((dr_p - P * touching.dr_p).norm() + (dr_q - P * touching.dr_q).norm()) / scale;
      CAPTURE(eps, err, err_touching);
      worst_overlap_form[level] = std::max(worst_overlap_form[level], err);
      if (level == 1) mean_touching_form += err_touching / 40;
      worst_touching_form = std::max(worst_touching_form, err_touching);
      CHECK(err < 2e-3);
      ++level;
    }
  }
  CAPTURE(worst_overlap_form[0], worst_overlap_form[1], mean_touching_form, worst_touching_form);
  WARN("overlap form: worst " << worst_overlap_form[0] << " (eps 1e-4), " << worst_overlap_form[1]
                              << " (5e-5); touching form: mean " << mean_touching_form << ", worst "
                              << worst_touching_form);
  // halving the motion halves the overlap form's (second-order) remainder ...
  CHECK(worst_overlap_form[0] / worst_overlap_form[1] == Catch::Approx(2.0).margin(0.3));
  // ... while the touching form keeps an error of order δ/ρ, far above it
  CHECK(mean_touching_form > 10 * worst_overlap_form[1]);
  CHECK(worst_touching_form > 1e-2);
}

TEST_CASE("overlap travel: bad input", "[shapes][travel]") {
  const Vec<3> z = Vec<3>::Zero(), n = Vec<3>::UnitZ();
  const auto rc =
      rollkin::make_contact(z, Vec<3>(2 * n), n, n, rollkin::plane_curvature<double, 3>(),
                            rollkin::plane_curvature<double, 3>())
          .value();
  const rollkin::PairMotion<double, 3> m{z, Vec<3>::UnitX(), z, z};
  CHECK(rollkin::overlap_travel(rc, m, 0.01).status() == rollkin::Status::singular_curvature_sum);
  const auto sc = rollkin::make_contact(z, Vec<3>(2 * n), n, n, rollkin::sphere_curvature(1.0, n),
                                        rollkin::sphere_curvature(1.0, n))
                      .value();
  CHECK(rollkin::overlap_travel(sc, m, std::nan("")).status() == rollkin::Status::non_finite_input);
  CHECK(rollkin::overlap_travel(sc, m, 0.01).status() == rollkin::Status::ok);
}

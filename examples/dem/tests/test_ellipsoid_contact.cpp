// Tests of the ellipse/ellipsoid contact solver (shapes/ellipsoid_contact.hpp): spheres and
// axis-aligned pairs against closed forms, constructed random contacts with a known normal and
// overlap, the normal normal to both surfaces, p <-> q relabelling, rigid-motion invariance,
// 2D = 3D embedding, the statuses of separated, too deep, unconverged and invalid input, the
// early stop for pairs apart (stop_when_separated) and curvature_at_normal = the library's K.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <rollkin/contact.hpp>
#include <rollkin/curvature.hpp>

#include "shapes/ellipsoid_contact.hpp"
#include "support/catch.hpp"

using namespace dem;
using namespace dem::shapes;

namespace {

template <int Dim>
Mat<Dim> random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  if constexpr (Dim == 2) {
    const double a = std::atan2(g(rng), g(rng));
    return (Mat<2>() << std::cos(a), -std::sin(a), std::sin(a), std::cos(a)).finished();
  } else {
    return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  }
}

template <int Dim>
Vec<Dim> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Vec<Dim> v;
  for (int i = 0; i < Dim; ++i) v(i) = g(rng);
  return v.normalized();
}

template <int Dim>
Ellipsoid<Dim> make_body(const Vec<Dim>& centre, const Mat<Dim>& R, const Vec<Dim>& A) {
  Ellipsoid<Dim> e;
  e.centre = centre;
  e.R = R;
  e.semi_axes = A;
  return e;
}

/// Test-side closed forms, written from the body-frame implicit surface F = X·M X − 1,
/// M = diag(A⁻²): the point with outward normal m (body frame) is X = M⁻¹ m / √(mᵀ M⁻¹ m).
template <int Dim>
Vec<Dim> point_with_normal(const Ellipsoid<Dim>& e, const Vec<Dim>& n_global) {
  const Vec<Dim> m = e.R.transpose() * n_global;
  const Vec<Dim> A2 = e.semi_axes.cwiseProduct(e.semi_axes);
  const Vec<Dim> X = A2.cwiseProduct(m) / std::sqrt(A2.dot(m.cwiseProduct(m)));
  return e.centre + e.R * X;
}
/// Level F + 1 = |X/A|² of a global point, and the outward unit normal ∇F/|∇F| there.
template <int Dim>
double level(const Ellipsoid<Dim>& e, const Vec<Dim>& x) {
  return (e.R.transpose() * (x - e.centre)).cwiseQuotient(e.semi_axes).squaredNorm();
}
template <int Dim>
Vec<Dim> implicit_normal(const Ellipsoid<Dim>& e, const Vec<Dim>& x) {
  const Vec<Dim> X = e.R.transpose() * (x - e.centre);
  const Vec<Dim> A2 = e.semi_axes.cwiseProduct(e.semi_axes);
  return (e.R * X.cwiseQuotient(A2)).normalized();
}

/// A random pair touching with overlap delta along the random normal n: q is placed so that
/// its point with outward normal −n sits at p's point with normal n, moved by −δ n.
template <int Dim>
struct Constructed {
  Ellipsoid<Dim> p, q;
  Vec<Dim> n;
  double delta;
};
template <int Dim>
Constructed<Dim> constructed_pair(std::mt19937& rng, double max_aspect, double max_delta) {
  std::uniform_real_distribution<double> u(0, 1);
  const auto axes = [&] {
    Vec<Dim> A;
    for (int i = 0; i < Dim; ++i) A(i) = 0.5 * (1 + (max_aspect - 1) * u(rng));
    return A;
  };
  Constructed<Dim> c;
  c.p = make_body<Dim>(random_unit<Dim>(rng), random_rotation<Dim>(rng), axes());
  c.q = make_body<Dim>(Vec<Dim>::Zero(), random_rotation<Dim>(rng), axes());
  c.n = random_unit<Dim>(rng);
  c.delta = max_delta * u(rng);
  const Vec<Dim> target = point_with_normal(c.p, c.n) - c.delta * c.n;
  c.q.centre = target - point_with_normal(c.q, Vec<Dim>(-c.n));  // q's centre is still 0 here
  return c;
}

template <int Dim>
double max_abs(const Mat<Dim>& m) {
  return m.cwiseAbs().maxCoeff();
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("ellipsoid contact: spheres and disks against the closed form",
                       "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  std::mt19937 rng(18001);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 50; ++k) {
    const double rp = 0.5 + u(rng), rq = 0.5 + u(rng), delta = 0.1 * u(rng) * std::min(rp, rq);
    const Vec<Dim> n = random_unit<Dim>(rng), cp = random_unit<Dim>(rng);
    const auto p = make_body<Dim>(cp, random_rotation<Dim>(rng), Vec<Dim>::Constant(rp));
    const auto q = make_body<Dim>(cp + (rp + rq - delta) * n, random_rotation<Dim>(rng),
                                  Vec<Dim>::Constant(rq));
    const auto c = ellipsoid_contact(p, q);
    REQUIRE(c.status == ContactStatus::touching);
    CHECK((c.n - n).norm() < 1e-13);
    CHECK(c.overlap == Catch::Approx(delta).margin(1e-13));
    CHECK((c.x_p - (cp + rp * n)).norm() < 1e-13);
    CHECK((c.x_q - (q.centre - rq * n)).norm() < 1e-13);
    CHECK((c.x_c - 0.5 * (c.x_p + c.x_q)).norm() < 1e-15);
    CHECK(max_abs<Dim>(c.K_p - rollkin::sphere_curvature(rp, n)) < 1e-12);
    CHECK(max_abs<Dim>(c.K_q - rollkin::sphere_curvature(rq, n)) < 1e-12);
    CHECK(c.iterations == 0);  // the centre line is the common normal
  }
}

TEMPLATE_TEST_CASE_SIG("ellipsoid contact: axis-aligned tip-to-tip and side-by-side",
                       "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  // p: semi-axes (2, 1, 0.5); q: (1.5, 0.75, 0.6); both axis-aligned; overlap 0.01.
  Vec<Dim> Ap, Aq;
  if constexpr (Dim == 2) {
    Ap << 2, 1;
    Aq << 1.5, 0.75;
  } else {
    Ap << 2, 1, 0.5;
    Aq << 1.5, 0.75, 0.6;
  }
  const double delta = 0.01;
  const Mat<Dim> I = Mat<Dim>::Identity();
  const auto p = make_body<Dim>(Vec<Dim>::Zero(), I, Ap);
  // On an axis-aligned ellipsoid at the end of axis i, the normal curvature along axis j is
  // A_i / A_j²: K = −Σ_{j≠i} (A_i/A_j²) e_j e_jᵀ.
  const auto tip_K = [&](const Vec<Dim>& A, int i) {
    Mat<Dim> K = Mat<Dim>::Zero();
    for (int j = 0; j < Dim; ++j)
      if (j != i) K(j, j) = -A(i) / (A(j) * A(j));
    return K;
  };
  for (int axis = 0; axis < 2; ++axis) {  // 0: tip-to-tip along x, 1: side-by-side along y
    CAPTURE(axis);
    const Vec<Dim> e = Vec<Dim>::Unit(axis);
    const auto q = make_body<Dim>((Ap(axis) + Aq(axis) - delta) * e, I, Aq);
    const auto c = ellipsoid_contact(p, q);
    REQUIRE(c.status == ContactStatus::touching);
    CHECK((c.n - e).norm() < 1e-14);
    CHECK(c.overlap == Catch::Approx(delta).margin(1e-14));
    CHECK((c.x_p - Ap(axis) * e).norm() < 1e-14);
    CHECK((c.x_q - (Ap(axis) - delta) * e).norm() < 1e-14);
    CHECK(max_abs<Dim>(c.K_p - tip_K(Ap, axis)) < 1e-13);
    CHECK(max_abs<Dim>(c.K_q - tip_K(Aq, axis)) < 1e-13);
  }
  // q turned by 90° about e3 (its long axis along y) against p's tip: q's side (semi-axis 0.75
  // now along x) meets p's tip.
  Mat<Dim> Rz = Mat<Dim>::Identity();
  Rz.template topLeftCorner<2, 2>() << 0, -1, 1, 0;
  const auto q = make_body<Dim>((Ap(0) + Aq(1) - delta) * Vec<Dim>::Unit(0), Rz, Aq);
  const auto c = ellipsoid_contact(p, q);
  REQUIRE(c.status == ContactStatus::touching);
  CHECK((c.n - Vec<Dim>::Unit(0)).norm() < 1e-14);
  CHECK(c.overlap == Catch::Approx(delta).margin(1e-14));
  CHECK(max_abs<Dim>(c.K_q - Rz * tip_K(Aq, 1) * Rz.transpose()) < 1e-13);
}

TEMPLATE_TEST_CASE_SIG(
    "ellipsoid contact: random constructed contacts (aspect up to 3) from the centre line",
    "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  std::mt19937 rng(18002);
  int max_iterations = 0;
  for (int k = 0; k < 300; ++k) {
    CAPTURE(k);
    const auto s = constructed_pair<Dim>(rng, 3.0, 0.02);
    const auto c = ellipsoid_contact(s.p, s.q);
    REQUIRE(c.status == ContactStatus::touching);
    max_iterations = std::max(max_iterations, c.iterations);
    CHECK((c.n - s.n).norm() < 1e-9);
    CHECK(c.overlap == Catch::Approx(s.delta).margin(1e-11));
    // each point on its own surface, with n (p) and −n (q) its outward normal
    CHECK(level(s.p, c.x_p) == Catch::Approx(1.0).margin(1e-12));
    CHECK(level(s.q, c.x_q) == Catch::Approx(1.0).margin(1e-12));
    CHECK((implicit_normal(s.p, c.x_p) - c.n).norm() < 1e-9);
    CHECK((implicit_normal(s.q, c.x_q) + c.n).norm() < 1e-9);
    // x^q − x^p along n (the common normal), and the contact point between them
    const double L = std::max(s.p.bounding_radius(), s.q.bounding_radius());
    CHECK(c.residual <= 1e-11);
    CHECK((c.x_q - c.x_p - c.n.dot(c.x_q - c.x_p) * c.n).norm() <= 1e-11 * L);
    // the library accepts the geometry (curvatures tangent, symmetric, negative)
    const auto rc = rollkin::make_contact(s.p.centre, s.q.centre, c.x_c, c.n, c.K_p, c.K_q);
    CHECK(rc.status() == rollkin::Status::ok);
    CHECK((c.K_p * c.n).norm() < 1e-12);
    CHECK(Eigen::SelfAdjointEigenSolver<Mat<Dim>>(c.K_p).eigenvalues().maxCoeff() < 1e-12);
  }
  CHECK(max_iterations <= 15);
}

TEMPLATE_TEST_CASE_SIG("ellipsoid contact: the solver's radii are the pseudo-inverse of -K",
                       "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  std::mt19937 rng(18003);
  for (int k = 0; k < 20; ++k) {
    const auto s = constructed_pair<Dim>(rng, 3.0, 0.0);
    const Support<Dim> sp = support<Dim>(s.p.support_matrix(), s.n);
    const auto lib = rollkin::ellipsoid_at_normal(s.p.semi_axes, s.p.R, s.n).value();
    CHECK((sp.offset - lib.point).norm() < 1e-13);
    CHECK(sp.h == Catch::Approx(sp.offset.dot(s.n)).epsilon(1e-14));
    const Mat<Dim> nn = s.n * s.n.transpose();
    const Mat<Dim> inverse = (-lib.K + nn).inverse() - nn;
    CHECK(max_abs<Dim>(inverse - sp.radii) < 1e-11);
  }
}

TEMPLATE_TEST_CASE_SIG("ellipsoid contact: curvature_at_normal is ellipsoid_at_normal's K bitwise",
                       "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  std::mt19937 rng(18008);
  for (int k = 0; k < 50; ++k) {
    const auto s = constructed_pair<Dim>(rng, 3.0, 0.0);
    const Mat<Dim> lib = rollkin::ellipsoid_at_normal(s.p.semi_axes, s.p.R, s.n).value().K;
    const Mat<Dim> own = curvature_at_normal(s.p, s.n);
    CHECK((own.array() == lib.array()).all());
  }
}

TEMPLATE_TEST_CASE_SIG("ellipsoid contact: stop_when_separated rejects only pairs apart",
                       "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  // Seeded random poses with overlaps from -0.05 (apart by 5 % of the semi-axis) to +0.01, from
  // the centre line and from a warm normal off by ~0.05 rad. Every pair the early stop rejects
  // is apart: the gap along its normal, computed here from the surface points, is positive and
  // at most the exact gap. Every other pair comes out bitwise as without the early stop.
  std::mt19937 rng(18009);
  std::uniform_real_distribution<double> u(0, 1);
  ContactSolverOptions stop;
  stop.stop_when_separated = true;
  int rejected = 0, touching = 0, apart_not_rejected = 0;
  for (int k = 0; k < 200; ++k) {
    CAPTURE(k);
    auto s = constructed_pair<Dim>(rng, 2.0, 0.0);
    const double delta = -0.05 + 0.06 * u(rng);
    s.q.centre -= delta * s.n;  // the constructed pair has δ = 0 along s.n
    const Vec<Dim> warm = k % 2 ? Vec<Dim>((s.n + 0.05 * random_unit<Dim>(rng)).normalized())
                                : Vec<Dim>::Zero();
    const auto exact = ellipsoid_contact(s.p, s.q, warm);
    const auto early = ellipsoid_contact(s.p, s.q, warm, stop);
    REQUIRE((exact.status == ContactStatus::touching || exact.status == ContactStatus::separated));
    CHECK(exact.status == (delta >= 0 ? ContactStatus::touching : ContactStatus::separated));
    if (early.status == ContactStatus::separated && early.iterations < exact.iterations) {
      ++rejected;
      REQUIRE(exact.status == ContactStatus::separated);
      const Vec<Dim> x_p = point_with_normal(s.p, early.n);
      const Vec<Dim> x_q = point_with_normal(s.q, Vec<Dim>(-early.n));
      const double gap = early.n.dot(x_q - x_p);  // the gap along the early normal
      CHECK(gap > 0);
      CHECK(gap == Catch::Approx(-early.overlap).margin(1e-13));
      CHECK(-early.overlap <= -exact.overlap + 1e-13);  // a lower bound of the exact gap
    } else {
      apart_not_rejected += exact.status == ContactStatus::separated;
      touching += exact.touching();
      CHECK(early.status == exact.status);
      CHECK(early.iterations == exact.iterations);
      CHECK((early.n.array() == exact.n.array()).all());
      CHECK(early.overlap == exact.overlap);
      CHECK((early.K_p.array() == exact.K_p.array()).all());
      CHECK((early.K_q.array() == exact.K_q.array()).all());
    }
  }
  CHECK(rejected > 40);  // the early stop saves iterations on most pairs apart
  CHECK(touching > 20);
  WARN(rejected << " pairs rejected early, " << apart_not_rejected
                << " apart at the same iteration count, " << touching << " touching");
  // touching at one point (δ = 0) is a contact, a gap of 1e-12 is not
  Vec<Dim> A = Vec<Dim>::Constant(0.5);
  A(0) = 3;
  const Mat<Dim> I = Mat<Dim>::Identity();
  const auto p = make_body<Dim>(Vec<Dim>::Zero(), I, A);
  CHECK(ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(1), I, A), Vec<Dim>::Zero(), stop)
            .status == ContactStatus::touching);
  CHECK(ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(1) * (1 + 1e-12), I, A),
                          Vec<Dim>::Zero(), stop)
            .status == ContactStatus::separated);
}

TEMPLATE_TEST_CASE_SIG("ellipsoid contact: p <-> q flips n, a rigid motion of both moves it",
                       "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  std::mt19937 rng(18004);
  for (int k = 0; k < 50; ++k) {
    CAPTURE(k);
    const auto s = constructed_pair<Dim>(rng, 2.5, 0.02);
    const auto c = ellipsoid_contact(s.p, s.q);
    REQUIRE(c.touching());
    const auto r = ellipsoid_contact(s.q, s.p);
    REQUIRE(r.touching());
    CHECK((r.n + c.n).norm() < 1e-11);
    CHECK(r.overlap == Catch::Approx(c.overlap).margin(1e-13));
    CHECK((r.x_p - c.x_q).norm() < 1e-12);
    CHECK((r.x_q - c.x_p).norm() < 1e-12);
    CHECK(max_abs<Dim>(r.K_p - c.K_q) < 1e-10);
    CHECK(max_abs<Dim>(r.K_q - c.K_p) < 1e-10);

    const Mat<Dim> Q = random_rotation<Dim>(rng);
    const Vec<Dim> t = 3.0 * random_unit<Dim>(rng);
    auto mp = s.p, mq = s.q;
    for (auto* b : {&mp, &mq}) {
      b->centre = Q * b->centre + t;
      b->R = Q * b->R;
    }
    const auto m = ellipsoid_contact(mp, mq);
    REQUIRE(m.touching());
    CHECK((m.n - Q * c.n).norm() < 1e-11);
    CHECK(m.overlap == Catch::Approx(c.overlap).margin(1e-12));
    CHECK((m.x_c - (Q * c.x_c + t)).norm() < 1e-11);
    CHECK(max_abs<Dim>(m.K_p - Q * c.K_p * Q.transpose()) < 1e-10);
    CHECK(max_abs<Dim>(m.K_q - Q * c.K_q * Q.transpose()) < 1e-10);
  }
}

TEST_CASE("ellipsoid contact: 2D ellipses = the planar section of 3D ellipsoids",
          "[shapes][contact]") {
  std::mt19937 rng(18005);
  for (int k = 0; k < 30; ++k) {
    const auto s = constructed_pair<2>(rng, 3.0, 0.02);
    const auto embed = [](const Ellipsoid<2>& e) {
      Mat<3> R = Mat<3>::Identity();
      R.topLeftCorner<2, 2>() = e.R;
      return make_body<3>(Vec<3>(e.centre(0), e.centre(1), 0), R,
                          Vec<3>(e.semi_axes(0), e.semi_axes(1), 0.8));
    };
    const auto c2 = ellipsoid_contact(s.p, s.q);
    const auto c3 = ellipsoid_contact(embed(s.p), embed(s.q));
    REQUIRE(c2.touching());
    REQUIRE(c3.touching());
    CHECK((c3.n.head<2>() - c2.n).norm() < 1e-11);
    CHECK(std::abs(c3.n(2)) < 1e-12);
    CHECK(c3.overlap == Catch::Approx(c2.overlap).margin(1e-12));
    CHECK((c3.K_p.topLeftCorner<2, 2>() - c2.K_p).cwiseAbs().maxCoeff() < 1e-10);
  }
}

TEMPLATE_TEST_CASE_SIG("ellipsoid contact: separated, too deep, not converged, invalid input",
                       "[shapes][contact]", ((int Dim), Dim), 2, 3) {
  const Mat<Dim> I = Mat<Dim>::Identity();
  Vec<Dim> A = Vec<Dim>::Constant(0.5);
  A(0) = 3;  // long along x
  const auto p = make_body<Dim>(Vec<Dim>::Zero(), I, A);
  SECTION("bounding spheres apart") {
    const auto c = ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(0) * 6.5, I, A));
    CHECK(c.status == ContactStatus::separated);
    CHECK(c.overlap == Catch::Approx(-0.5));
  }
  SECTION("bounding spheres overlapping, bodies apart: the exact gap") {
    const auto c = ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(1) * 1.5, I, A));
    CHECK(c.status == ContactStatus::separated);
    CHECK(c.overlap == Catch::Approx(-0.5).margin(1e-12));
    CHECK((c.n - Vec<Dim>::Unit(1)).norm() < 1e-12);
  }
  SECTION("just touching (δ = 0) is a contact; a gap of 1e-12 is not") {
    const auto c = ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(1) * 1.0, I, A));
    CHECK(c.status == ContactStatus::touching);
    const auto g = ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(1) * (1 + 1e-12), I, A));
    CHECK(g.status == ContactStatus::separated);
  }
  SECTION("too deep: the overlap passes half the summed radii of curvature") {
    // tip-to-tip: each tip's radius of curvature is 0.5²/3 = 1/12; limit 0.5 · 2/12 = 1/12
    const auto shallow = ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(0) * (6 - 0.08), I, A));
    CHECK(shallow.status == ContactStatus::touching);
    const auto deep = ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(0) * (6 - 0.09), I, A));
    CHECK(deep.status == ContactStatus::too_deep);
    // concentric spheres: every direction is a common normal
    const auto s = make_body<Dim>(Vec<Dim>::Zero(), I, Vec<Dim>::Ones());
    CHECK(ellipsoid_contact(s, s).status == ContactStatus::too_deep);
    // Crossed ellipsoids about one centre: in 3D the small radii across both (1/12 + 1/2 along
    // z) make δ = 3.4 too deep. In 2D the radius sum along y is 18 + 1/12, and the common normal
    // is well defined: the status is about conditioning, not size (a DEM code caps δ itself).
    Mat<Dim> Rz = I;
    Rz.template topLeftCorner<2, 2>() << 0, -1, 1, 0;
    const auto crossed = ellipsoid_contact(p, make_body<Dim>(Vec<Dim>::Unit(0) * 0.1, Rz, A));
    CHECK(crossed.overlap == Catch::Approx(3.4).margin(1e-12));
    CHECK(crossed.status == (Dim == 3 ? ContactStatus::too_deep : ContactStatus::touching));
  }
  SECTION("from the antipodal warm start: the contact, or too deep at a stationary minimum") {
    // For ellipsoids the antipodal normal is not stationary and the ascent finds the contact.
    std::mt19937 rng(18007);
    for (int k = 0; k < 20; ++k) {
      const auto s = constructed_pair<Dim>(rng, 3.0, 0.01);
      const auto c = ellipsoid_contact(s.p, s.q, Vec<Dim>(-s.n));
      CHECK(c.status == ContactStatus::touching);
      CHECK((c.n - s.n).norm() < 1e-9);
    }
    // For spheres it is a stationary minimum of the gap, where δ exceeds the radius sum
    // (−Hess = Ρ − δ P is not positive): too deep, never a contact.
    const auto a = make_body<Dim>(Vec<Dim>::Zero(), I, Vec<Dim>::Constant(1.0));
    const auto b = make_body<Dim>(Vec<Dim>::Unit(0) * 1.99, I, Vec<Dim>::Constant(1.0));
    CHECK(ellipsoid_contact(a, b).status == ContactStatus::touching);
    const auto m = ellipsoid_contact(a, b, Vec<Dim>(-Vec<Dim>::Unit(0)));
    CHECK(m.status == ContactStatus::too_deep);
    CHECK(m.overlap == Catch::Approx(3.99));
  }
  SECTION("not converged within the iteration limit") {
    std::mt19937 rng(18006);
    const auto s = constructed_pair<Dim>(rng, 3.0, 0.01);
    ContactSolverOptions opt;
    opt.max_iterations = 1;
    const auto c = ellipsoid_contact(s.p, s.q, Vec<Dim>::Zero(), opt);
    CHECK(c.status == ContactStatus::not_converged);
    CHECK(c.residual > opt.tolerance);
    // warm-started at the answer it converges at once
    opt.max_iterations = 2;
    const auto w = ellipsoid_contact(s.p, s.q, s.n, opt);
    CHECK(w.status == ContactStatus::touching);
  }
  SECTION("invalid input") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto bad = p;
    bad.semi_axes(1) = 0;
    CHECK(ellipsoid_contact(p, bad).status == ContactStatus::invalid_shape);
    bad = p;
    bad.centre(0) = nan;
    CHECK(ellipsoid_contact(bad, p).status == ContactStatus::invalid_shape);
    bad = p;
    bad.R *= 1.01;  // not a rotation
    CHECK(ellipsoid_contact(p, bad).status == ContactStatus::invalid_shape);
    const double inf = std::numeric_limits<double>::infinity();
    for (const double v : {nan, inf, -inf}) {
      bad = p;
      bad.R(Dim - 1, 0) = v;
      CHECK(ellipsoid_contact(p, bad).status == ContactStatus::invalid_shape);
      bad = p;
      bad.semi_axes(Dim - 1) = v;
      CHECK(ellipsoid_contact(bad, p).status == ContactStatus::invalid_shape);
    }
    bad = p;
    bad.R(Dim - 1, 0) = 2e-9;  // RᵀR − I off by 2e-9 (tolerance 1e-9); 5e-10 passes
    CHECK(ellipsoid_contact(p, bad).status == ContactStatus::invalid_shape);
    bad.R(Dim - 1, 0) = 5e-10;
    CHECK(ellipsoid_contact(p, bad).status != ContactStatus::invalid_shape);
    bad = p;
    bad.R(0, 0) = -1;  // a reflection
    if constexpr (Dim == 3) bad.R(1, 1) = 1;
    CHECK(ellipsoid_contact(p, bad).status == ContactStatus::invalid_shape);
    const auto q = make_body<Dim>(Vec<Dim>::Unit(1) * 0.9, I, A);
    CHECK(ellipsoid_contact(p, q, Vec<Dim>(Vec<Dim>::Unit(1) * 2.0)).status ==
          ContactStatus::invalid_shape);
    CHECK(ellipsoid_contact(p, q, Vec<Dim>::Constant(nan)).status == ContactStatus::invalid_shape);
  }
}

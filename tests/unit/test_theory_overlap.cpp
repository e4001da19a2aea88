// theory.md §4, "Overlapping spheres": Type 2 against Type 3 for two spheres (disks) with the
// centres as reference points and the contact point anywhere on the branch segment,
// r^p = a n, r^q = b n (a > 0 > b, a − b = ℓ). With w = dθ^rel × n and d = P du^def:
//   −Type 2 vector = (a|b|/ℓ) w + (a + b)/(2ℓ) d,   Type 3 = R* w + ½(ρp − ρq)/(ρp + ρq) d.
// Checked against the library for the two placements in use, the proportional point
// r^p = ρp l/(ρp + ρq) and the mid-overlap point r^p = (ρp − δ/2) n of the example driver,
// and for the example quoted in theory.md (ρp = 1, ρq = 2, δ = 0.01).
#include "support/instantiations.hpp"
#include "support/random_geometry.hpp"

namespace {

enum class Placement { proportional, mid_overlap, touching };

/// w × r for a rotation w (3D vector, 2D scalar about e3) and a vector r.
template <class S, int D>
V<S, D> rot_times(const Rt<S, D>& w, const V<S, D>& r) {
  if constexpr (D == 2) {
    return w(0) * V<S, D>(-r(1), r(0));
  } else {
    return w.cross(r);
  }
}

/// The closed-form coefficients of theory.md §4 for radii rp, rq, overlap delta and a placement.
struct Coefficients {
  double a, b, ell;          // r^p·n, r^q·n (b < 0), ℓ = a − b
  double roll2, slide2;      // −Type 2: a|b|/ℓ, (a + b)/(2ℓ)
  double roll3, slide3;      // Type 3: R*, ½(ρp − ρq)/(ρp + ρq)
};

Coefficients coefficients(double rp, double rq, double delta, Placement where) {
  Coefficients k{};
  k.ell = rp + rq - delta;
  k.a = where == Placement::proportional ? rp * k.ell / (rp + rq) : rp - delta / 2;
  k.b = k.a - k.ell;
  k.roll2 = k.a * (-k.b) / k.ell;
  k.slide2 = (k.a + k.b) / (2 * k.ell);
  k.roll3 = rp * rq / (rp + rq);
  k.slide3 = 0.5 * (rp - rq) / (rp + rq);
  return k;
}

/// Spheres of radii rp, rq (K = −P/ρ), centres on the line x0 + s n at distance ℓ, contact
/// point at x0 + a n.
template <class S, int D>
rk::Contact<S, D> overlapping_pair(const Vd<D>& x0, const Vd<D>& n, double rp, double rq,
                                   const Coefficients& k) {
  const Vd<D> xq = x0 + k.ell * n, xc = x0 + k.a * n;
  return rk::make_contact(x0.template cast<S>(), xq.template cast<S>(), xc.template cast<S>(),
                          n.template cast<S>(), rk::sphere_curvature(S(rp), n.template cast<S>()),
                          rk::sphere_curvature(S(rq), n.template cast<S>()))
      .value();
}

/// A motion with the given parts: pure rolling (d = 0), pure sliding (w = 0) or general.
enum class Kind { rolling, sliding, general };

template <class S, int D>
rk::PairMotion<S, D> motion_of(Kind kind, const rk::Contact<S, D>& c, Rng& g) {
  rk::PairMotion<S, D> m = random_motion<S, D>(g, 1e-3);
  if (kind == Kind::rolling) {  // du^q chosen so that du^def = 0: dv^q = dv^p
    m.du_q = m.du_p + rot_times<S, D>(m.dth_p, c.r_p()) - rot_times<S, D>(m.dth_q, c.r_q());
  } else if (kind == Kind::sliding) {  // no rotation, a tangential relative translation
    m.dth_p.setZero();
    m.dth_q.setZero();
    m.du_q = m.du_p + c.projector() * (m.du_q - m.du_p);
  }
  return m;
}

template <class S, int D>
void check_placement(Placement where, double rp, double rq, double delta, Rng& g) {
  const Coefficients k = coefficients(rp, rq, delta, where);
  const Vd<D> n = random_unit<D>(g), x0 = g.vector<Vd<D>>();
  const auto c = overlapping_pair<S, D>(x0, n, rp, rq, k);
  const double tl = tol<S>();
  for (Kind kind : {Kind::rolling, Kind::sliding, Kind::general}) {
    CAPTURE(static_cast<int>(kind));
    const auto m = motion_of<S, D>(kind, c, g);
    const V<S, D> w = rk::rolling_type1_cross_n(c, m);
    const V<S, D> d = c.projector() * rk::deformation(c, m);
    const auto t3 = rk::rolling_type3(c, m);
    const auto t2 = rk::rolling_type2_vector(c, m);
    REQUIRE(t3.ok());
    REQUIRE(t2.ok());
    const double scale = 1e-3 * (rp + rq);
    const V<S, D> want3 = S(k.roll3) * w + S(k.slide3) * d;
    const V<S, D> want2 = -(S(k.roll2) * w + S(k.slide2) * d);
    H4_CHECK_NEAR(t3.value(), want3, tl, tl * scale);
    H4_CHECK_NEAR(t2.value(), want2, tl, tl * scale);
    // The statement that §4 used to make for every placement, −T2 = α R* w + (sliding of T3),
    // holds for the proportional point only; the mid-overlap point departs from it in both parts.
    const double alpha = k.ell / (rp + rq);
    const V<S, D> old_claim = -(S(alpha * k.roll3) * w + S(k.slide3) * d);
    const double gap = static_cast<double>((t2.value() - old_claim).norm());
    if (where == Placement::proportional) {
      H4_CHECK_NEAR(t2.value(), old_claim, tl, tl * scale);
    } else if (kind != Kind::general) {
      // the departure predicted by the coefficients; where it is resolvable, it is there
      const double predicted =
          kind == Kind::rolling ? std::abs(k.roll2 - alpha * k.roll3) * static_cast<double>(w.norm())
                                : std::abs(k.slide2 - k.slide3) * static_cast<double>(d.norm());
      if (predicted > 5 * tl * (scale + static_cast<double>(t2.value().norm())))
        CHECK(gap > 0.5 * predicted);
    }
  }
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("theory 4: overlapping spheres, Type 2 and Type 3 coefficients for the "
                       "proportional and the mid-overlap contact point",
                       "[theory][type2][type3][overlap]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(20261216);
  SECTION("the example of theory.md: rho_p = 1, rho_q = 2, delta = 0.01") {
    for (Placement where : {Placement::proportional, Placement::mid_overlap}) {
      CAPTURE(static_cast<int>(where));
      check_placement<S, D>(where, 1.0, 2.0, 0.01, g);
    }
    // the quoted ratios, to the printed digits
    const Coefficients prop = coefficients(1, 2, 0.01, Placement::proportional);
    const Coefficients mid = coefficients(1, 2, 0.01, Placement::mid_overlap);
    CHECK(prop.roll2 / prop.roll3 == Catch::Approx(0.99667).margin(5e-6));  // α = ℓ/(ρp+ρq)
    CHECK(prop.slide2 / prop.slide3 == Catch::Approx(1.0).margin(1e-12));
    CHECK(mid.roll2 / mid.roll3 == Catch::Approx(0.99583).margin(5e-6));
    CHECK(mid.slide2 / mid.slide3 == Catch::Approx(3.0 / 2.99).margin(1e-12));  // (ρp+ρq)/ℓ
    CHECK(mid.slide2 / mid.slide3 == Catch::Approx(1.00334).margin(5e-6));
  }
  SECTION("random radii and overlaps up to 5 % of the smaller radius") {
    for (int trial = 0; trial < 10; ++trial) {
      CAPTURE(trial);
      const double rp = 0.5 + 1.5 * (g.uniform() + 1) / 2, rq = 0.5 + 1.5 * (g.uniform() + 1) / 2;
      const double delta = 0.05 * std::min(rp, rq) * (g.uniform() + 1) / 2;
      for (Placement where : {Placement::proportional, Placement::mid_overlap}) {
        CAPTURE(static_cast<int>(where));
        check_placement<S, D>(where, rp, rq, delta, g);
      }
    }
  }
  SECTION("equal radii: the two placements coincide, the sliding parts vanish") {
    const Coefficients prop = coefficients(1.5, 1.5, 0.02, Placement::proportional);
    const Coefficients mid = coefficients(1.5, 1.5, 0.02, Placement::mid_overlap);
    CHECK(prop.a == Catch::Approx(mid.a).margin(1e-15));
    CHECK(mid.slide2 == Catch::Approx(0.0).margin(1e-15));
    check_placement<S, D>(Placement::mid_overlap, 1.5, 1.5, 0.02, g);
  }
  SECTION("touching (delta = 0): the coefficients agree, T2 = -T3") {
    const Coefficients k = coefficients(1.0, 2.0, 0.0, Placement::touching);
    CHECK(k.roll2 == Catch::Approx(k.roll3).margin(1e-15));
    CHECK(k.slide2 == Catch::Approx(k.slide3).margin(1e-15));
    check_placement<S, D>(Placement::touching, 1.0, 2.0, 0.0, g);
  }
  SECTION("lever lengths as the curvature radii restore T2 = -T3 for any placement") {
    const Coefficients k = coefficients(1.0, 2.0, 0.05, Placement::mid_overlap);
    const Vd<D> n = random_unit<D>(g), x0 = g.vector<Vd<D>>();
    const auto c = overlapping_pair<S, D>(x0, n, k.a, -k.b, k);  // K^p = −P/a, K^q = −P/|b|
    const auto m = random_motion<S, D>(g, 1e-3);
    const auto t3 = rk::rolling_type3(c, m);
    const auto t2 = rk::rolling_type2_vector(c, m);
    REQUIRE(t3.ok());
    REQUIRE(t2.ok());
    H4_CHECK_NEAR(t2.value(), (-t3.value()).eval(), tol<S>(), tol<S>() * 3e-3);
  }
}

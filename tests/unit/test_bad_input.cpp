// Property file, bad input and undefined measures (status.hpp policy): every Status; NaN/Inf in
// each input of make_contact and make_motion; zero and non-unit normals; coincident reference
// points; non-tangent curvatures; Type 2 directions parallel to the branch vector or not unit; singular
// curvature sums with their pseudo-inverse fallback (value checked); curvature helpers; the
// exception of Checked::value(); and no NaN in any value_or_fallback().
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

#include "support/instantiations.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "support/catch.hpp"

// ---- helpers local to this file (anonymous namespace: no clash with other test files) ----
#include "support/random_geometry.hpp"

namespace {
constexpr const auto& kAllStatuses = rk::all_statuses;  // the one list (status.hpp)

template <class T>
bool finite_value(const T& x) {
  const Eigen::VectorXd v = rk::check::flatten(x);
  return v.allFinite();
}
template <class S, int D>
bool finite_value(const rk::Contact<S, D>& c) {
  return c.x_p().allFinite() && c.x_q().allFinite() && c.x_c().allFinite() && c.n().allFinite() &&
         c.K_p().allFinite() && c.K_q().allFinite() && c.curvature_sum_inverse().allFinite();
}
template <class S, int D>
bool finite_value(const rk::PairMotion<S, D>& m) {
  return m.vector().allFinite();
}
template <class S, int D>
bool finite_value(const rk::SurfacePoint<S, D>& p) {
  return p.point.allFinite() && p.normal.allFinite() && p.K.allFinite();
}
template <class S, int D>
bool finite_value(const rk::ContactTravel<S, D>& t) {
  return t.dr_p.allFinite() && t.dr_q.allFinite();
}
template <class S, int D>
bool finite_value(const rk::Modes<S, D>& m) {
  return m.y.allFinite();
}

/// A checked result must have the expected status, a finite fallback, and value() must throw
/// rollkin::Error carrying that status (or return it when ok).
template <class T>
void check_checked(const rk::Checked<T>& r, rk::Status expected) {
  CHECK(r.status() == expected);
  CHECK(r.ok() == (expected == rk::Status::ok));
  CHECK(static_cast<bool>(r) == r.ok());
  CHECK(finite_value(r.value_or_fallback()));
  CHECK(std::string(r.message()) == rk::describe(expected));
  if (expected == rk::Status::ok) {
    CHECK_NOTHROW(r.value());
  } else {
    CHECK_THROWS_AS(r.value(), rk::Error);
    try {
      (void)r.value();
      FAIL("value() did not throw");
    } catch (const rk::Error& e) {
      CHECK(e.status() == expected);
      CHECK(std::string(e.what()).find(rk::describe(expected)) != std::string::npos);
      CHECK(std::string(e.what()).rfind("rollkin", 0) == 0);
    }
  }
}

template <class S>
S nan_() {
  return std::numeric_limits<S>::quiet_NaN();
}
template <class S>
S inf_() {
  return std::numeric_limits<S>::infinity();
}

/// A valid contact: sphere p (radius 1) at the origin side, sphere q (radius 0.5), normal n.
template <class S, int D>
struct Good {
  V<S, D> n = random_unit_fixed();
  V<S, D> xc = V<S, D>::Constant(S(0.1));
  V<S, D> xp = xc - n;
  V<S, D> xq = xc + S(0.5) * n;
  Mt<S, D> Kp = rk::sphere_curvature(S(1), n);
  Mt<S, D> Kq = rk::sphere_curvature(S(0.5), n);
  static V<S, D> random_unit_fixed() {
    V<S, D> v = V<S, D>::Zero();
    v(0) = S(0.6);
    v(1) = S(0.8);
    return v;
  }
  rk::Checked<rk::Contact<S, D>> make() const { return rk::make_contact(xp, xq, xc, n, Kp, Kq); }
};
}  // namespace

TEST_CASE("bad input: every Status has a distinct description and Error carries it",
          "[bad_input][status]") {
  for (const auto s : kAllStatuses) {
    CAPTURE(static_cast<int>(s));
    for (const auto t : kAllStatuses)
      if (s != t) CHECK(std::strcmp(rk::describe(s), rk::describe(t)) != 0);
    check_checked(rk::Checked<double>(1.5, s), s);
    const rk::Error e(s, "where_it_happened");
    CHECK(e.status() == s);
    CHECK(std::string(e.what()).find("where_it_happened") != std::string::npos);
    CHECK(std::string(e.what()).find(rk::describe(s)) != std::string::npos);
    const std::invalid_argument& base = e;  // catchable as std::invalid_argument
    CHECK(std::string(base.what()) == e.what());
  }
  CHECK(rk::Checked<double>(1.5, rk::Status::ok).value() == 1.5);
  CHECK(rk::Checked<double>(2.5, rk::Status::singular_curvature_sum).value_or_fallback() == 2.5);
}

TEMPLATE_TEST_CASE_SIG("bad input: make_contact", "[bad_input][contact]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  const Good<S, D> good;
  check_checked(good.make(), rk::Status::ok);
  const S bad_values[] = {nan_<S>(), inf_<S>(), -inf_<S>()};
  for (const S bad : bad_values) {
    for (int i = 0; i < D; ++i) {
      CAPTURE(bad, i);
      for (int which = 0; which < 4; ++which) {  // x_p, x_q, x_c, n
        Good<S, D> g = good;
        V<S, D>* v[] = {&g.xp, &g.xq, &g.xc, &g.n};
        (*v[which])(i) = bad;
        CAPTURE(which);
        check_checked(g.make(), rk::Status::non_finite_input);
      }
      for (int j = 0; j < D; ++j) {
        Good<S, D> g1 = good, g2 = good;
        g1.Kp(i, j) = bad;
        g2.Kq(i, j) = bad;
        check_checked(g1.make(), rk::Status::non_finite_input);
        check_checked(g2.make(), rk::Status::non_finite_input);
      }
    }
  }
  {  // zero and non-unit normals (tolerance √ε)
    Good<S, D> g = good;
    g.n.setZero();
    check_checked(g.make(), rk::Status::zero_normal);
    g.n = S(1.01) * good.n;
    check_checked(g.make(), rk::Status::non_unit_normal);
    g.n = S(0.5) * good.n;
    check_checked(g.make(), rk::Status::non_unit_normal);
    const S within = S(1) + S(0.25) * std::sqrt(Eigen::NumTraits<S>::epsilon());
    g.n = within * good.n;
    check_checked(g.make(), rk::Status::ok);
  }
  {  // coincident reference points
    Good<S, D> g = good;
    g.xq = g.xp;
    check_checked(g.make(), rk::Status::coincident_reference_points);
  }
  {  // K not symmetric, K n != 0 (either body); a symmetric tangent K is fine
    const V<S, D> t = rk::tangent_basis(good.n).t1();
    Good<S, D> g = good;
    g.Kp += S(0.3) * t * good.n.transpose();  // K n != 0, not symmetric
    check_checked(g.make(), rk::Status::curvature_not_tangent);
    g = good;
    g.Kq += S(0.3) * good.n * good.n.transpose();  // symmetric, K n != 0
    check_checked(g.make(), rk::Status::curvature_not_tangent);
    if constexpr (D == 3) {
      const auto b = rk::tangent_basis(good.n);
      g = good;
      g.Kp += S(0.3) * b.t1() * b.t2().transpose();  // tangent but not symmetric
      check_checked(g.make(), rk::Status::curvature_not_tangent);
      g = good;
      g.Kq += S(0.3) * (b.t1() * b.t2().transpose() + b.t2() * b.t1().transpose());  // ok
      check_checked(g.make(), rk::Status::ok);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("bad input: make_motion and non-finite motions", "[bad_input][motion]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const auto c = Good<S, D>().make().value();
  const V<S, D> u1 = V<S, D>::Constant(S(0.1)), u2 = V<S, D>::Constant(S(-0.2));
  const Rt<S, D> w1 = Rt<S, D>::Constant(S(0.3)), w2 = Rt<S, D>::Constant(S(0.4));
  check_checked(rk::make_motion(u1, u2, w1, w2), rk::Status::ok);
  CHECK(rk::make_motion(u1, u2, w1, w2).value().vector() ==
        (rk::PairMotion<S, D>{u1, u2, w1, w2}.vector()));
  for (const S bad : {nan_<S>(), inf_<S>(), -inf_<S>()}) {
    for (int which = 0; which < 4; ++which) {
      for (int i = 0; i < (which < 2 ? D : rk::rot_dim(D)); ++i) {
        CAPTURE(bad, which, i);
        V<S, D> a = u1, b = u2;
        Rt<S, D> p = w1, q = w2;
        if (which == 0) a(i) = bad;
        if (which == 1) b(i) = bad;
        if (which == 2) p(i) = bad;
        if (which == 3) q(i) = bad;
        const auto r = rk::make_motion(a, b, p, q);
        check_checked(r, rk::Status::non_finite_input);
        CHECK(r.value_or_fallback().vector().isZero());
        if constexpr (D == 2) {  // scalar-rotation overload
          check_checked(rk::make_motion(a, b, p(0), q(0)), rk::Status::non_finite_input);
        }
        // measures that take a motion directly report it too (value 0, never NaN)
        const rk::PairMotion<S, D> m{a, b, p, q};
        CHECK_FALSE(m.finite());
        check_checked(rk::rolling_type3(c, m), rk::Status::non_finite_input);
        check_checked(rk::contact_travel(c, m), rk::Status::non_finite_input);
        check_checked(rk::rolling_type2(c, m, rk::tangent_basis(c.n()).t1()), rk::Status::non_finite_input);
        check_checked(rk::rolling_type2_vector(c, m), rk::Status::non_finite_input);
        check_checked(rk::decompose(c, m), rk::Status::non_finite_input);
        CHECK(rk::decompose(c, m).value_or_fallback().y.isZero());
      }
    }
  }
  if constexpr (D == 2) check_checked(rk::make_motion(u1, u2, S(0.3), S(0.4)), rk::Status::ok);
  // non-finite mode coordinates
  rk::Modes<S, D> modes;
  modes.basis = rk::tangent_basis(c.n());
  modes.y(1) = nan_<S>();
  check_checked(rk::reconstruct(c, modes), rk::Status::non_finite_input);
}

TEMPLATE_TEST_CASE_SIG("bad input: Type 2 directions", "[bad_input][type2]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const Good<S, D> good;
  const auto c = good.make().value();  // spheres, centre reference points: l ∥ n
  Rng g(0xbad2u);
  const auto m = random_motion<S, D>(g);
  const V<S, D> t = rk::tangent_basis(c.n()).t1();
  check_checked(rk::rolling_type2(c, m, t), rk::Status::ok);
  check_checked(rk::rolling_type2(c, m, c.n()), rk::Status::direction_parallel_to_branch);
  check_checked(rk::rolling_type2(c, m, V<S, D>(-c.n())), rk::Status::direction_parallel_to_branch);
  CHECK(rk::rolling_type2(c, m, c.n()).value_or_fallback() == S(0));
  check_checked(rk::rolling_type2_normal(c, m), rk::Status::direction_parallel_to_branch);
  check_checked(rk::rolling_type2(c, m, V<S, D>(S(2) * t)), rk::Status::non_unit_normal);
  check_checked(rk::rolling_type2(c, m, V<S, D>(S(0.9) * t)), rk::Status::non_unit_normal);
  check_checked(rk::rolling_type2(c, m, V<S, D>::Zero()), rk::Status::zero_normal);
  V<S, D> tn = t;
  tn(0) = nan_<S>();
  check_checked(rk::rolling_type2(c, m, tn), rk::Status::non_finite_input);
  // nearly parallel but above the √ε threshold is still defined
  const S eps = S(100) * std::sqrt(Eigen::NumTraits<S>::epsilon());
  const V<S, D> tnear = (c.n() + eps * t).normalized();
  check_checked(rk::rolling_type2(c, m, tnear), rk::Status::ok);

  // Type 2 vector when the branch vector lies in the tangent plane (off-centre reference
  // points): the geometric t1 = unit(P l) is parallel to l → that term falls back to 0, the
  // other term (3D) is still right.
  const V<S, D> xp = c.x_c() - S(0.7) * t, xq = c.x_c() + S(0.6) * t;
  const auto cl = rk::make_contact(xp, xq, c.x_c(), c.n(), c.K_p(), c.K_q()).value();
  const auto v = rk::rolling_type2_vector(cl, m);
  check_checked(v, rk::Status::direction_parallel_to_branch);
  // a failed direction does not hide a non-finite motion (checked only when a term failed)
  rk::PairMotion<S, D> mn = m;
  mn.du_p(0) = nan_<S>();
  check_checked(rk::rolling_type2_vector(cl, mn), rk::Status::non_finite_input);
  const auto gb = rk::geometric_tangent_basis(cl);
  if constexpr (D == 3) {
    const S t2 = rk::rolling_type2(cl, m, gb.t2()).value();
    H4_CHECK_NEAR(v.value_or_fallback(), V<S, D>(t2 * gb.t2()), 10 * tol<S>(), 10 * tol<S>());
  } else {
    CHECK(v.value_or_fallback().isZero());
  }
}

// Singular curvature sums: flat–flat, parallel cylinders, a sphere in a cup of the same radius
// (3D), flat–flat and a disk in a hole of the same radius (2D). Status singular_curvature_sum,
// finite pseudo-inverse fallback: zero for A = 0; for parallel cylinders the rolling along the
// curved direction is the sphere-like value of theory §3.6 and 0 along the axis.
TEMPLATE_TEST_CASE_SIG("bad input: singular curvature sums", "[bad_input][type3]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const V<S, D> n = Good<S, D>::random_unit_fixed();
  const V<S, D> xc = V<S, D>::Constant(S(-0.3));
  const double rp = 1.3, rq = 0.8;
  const V<S, D> xp = xc - S(rp) * n, xq = xc + S(rq) * n;
  const V<S, D> d = rk::tangent_basis(n).t1();  // curved direction (3D cylinders: axis t2)
  struct Case {
    const char* name;
    Mt<S, D> Kp, Kq;
    bool cylinders;
  };
  std::vector<Case> cases{
      {"flat-flat", rk::plane_curvature<S, D>(), rk::plane_curvature<S, D>(), false},
      {"conforming sphere in cup", rk::cup_curvature(S(rq), n), rk::sphere_curvature(S(rq), n), false}};
  if constexpr (D == 3)
    cases.push_back({"parallel cylinders", Mt<S, D>(-d * d.transpose() / S(rp)),
                     Mt<S, D>(-d * d.transpose() / S(rq)), true});
  Rng g(0x51u + static_cast<unsigned>(D));
  for (const auto& cs : cases) {
    CAPTURE(cs.name);
    const auto cc = rk::make_contact(xp, xq, xc, n, cs.Kp, cs.Kq);
    check_checked(cc, rk::Status::ok);  // the geometry is valid; only Type 3 is undefined
    const auto c = cc.value();
    CHECK(c.type3_status() == rk::Status::singular_curvature_sum);
    CHECK(c.curvature_sum_inverse().allFinite());
    for (int k = 0; k < 10; ++k) {
      const auto m = random_motion<S, D>(g);
      const auto u = rk::rolling_type3(c, m);
      check_checked(u, rk::Status::singular_curvature_sum);
      check_checked(rk::contact_travel(c, m), rk::Status::singular_curvature_sum);
      check_checked(rk::decompose(c, m), rk::Status::singular_curvature_sum);
      check_checked(rk::decompose(c, m, {rk::RollingCoordinates::type1, rk::RigidCoordinates::contact_mean}),
                    rk::Status::ok);
      check_checked(rk::decomposition_matrix(c), rk::Status::singular_curvature_sum);
      check_checked(rk::reconstruction_matrix(c, rk::tangent_basis(n)), rk::Status::singular_curvature_sum);
      check_checked(rk::reconstruct(c, rk::decompose(c, m).value_or_fallback()),
                    rk::Status::singular_curvature_sum);
      // Type 1, twist, deformation and Type 2 remain available
      check_checked(rk::rolling_type2(c, m, d), rk::Status::ok);
      const auto rc = ref(c);
      const auto rm = ref(m);
      const Vd<D> dbar = rc.P() * ref_def(rc, rm);
      const Vd<D> wxn = rxv(Rd<D>(rm.dtq - rm.dtp), rc.n);
      const Vd<D> dd = d.template cast<double>();
      if (cs.cylinders) {
        // along the curved direction: R*(dθ^rel × n)·d + ½(ρp−ρq)/(ρp+ρq) dū·d; along the axis 0
        const double expect = rp * rq / (rp + rq) * wxn.dot(dd) + 0.5 * (rp - rq) / (rp + rq) * dbar.dot(dd);
        H4_CHECK_NEAR(u.value_or_fallback(), Vd<D>(expect * dd), 10 * tol<S>(), 10 * tol<S>());
      } else {
        H4_CHECK_NEAR(u.value_or_fallback(), V<S, D>::Zero().eval(), 0.0, 10 * tol<S>());
      }
    }
  }
}

TEMPLATE_TEST_CASE_SIG("bad input: curvature helpers", "[bad_input][curvature]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  const V<S, D> n = Good<S, D>::random_unit_fixed();
  const V<S, D> xc = V<S, D>::Zero(), xp = xc - n, xq = xc + n;
  const Mt<S, D> Kgood = rk::sphere_curvature(S(1), n);
  // sphere/cup with a bad radius: NaN entries, which make_contact reports
  for (const S r : {S(0), S(-1), nan_<S>(), inf_<S>()}) {
    CAPTURE(r);
    const Mt<S, D> K = rk::sphere_curvature(r, n);
    CHECK(K.array().isNaN().all());
    CHECK(rk::cup_curvature(r, n).array().isNaN().all());
    check_checked(rk::make_contact(xp, xq, xc, n, K, Kgood), rk::Status::non_finite_input);
    check_checked(rk::make_contact(xp, xq, xc, n, Kgood, rk::cup_curvature(r, n)),
                  rk::Status::non_finite_input);
  }
  // implicit surface F = |x|² − ρ²: ∇F = 2x, ∇²F = 2I → −P/ρ; zero gradient; NaN
  {
    const S rho = S(1.7);
    const V<S, D> x = rho * n;
    const auto K = rk::implicit_surface_curvature(V<S, D>(S(2) * x), Mt<S, D>(S(2) * Mt<S, D>::Identity()));
    check_checked(K, rk::Status::ok);
    H4_CHECK_NEAR(K.value(), Mt<S, D>(-(Mt<S, D>::Identity() - n * n.transpose()) / rho), tol<S>(), tol<S>());
    check_checked(rk::implicit_surface_curvature(V<S, D>::Zero(), Mt<S, D>::Identity()),
                  rk::Status::invalid_size);
    V<S, D> gn = x;
    gn(0) = nan_<S>();
    check_checked(rk::implicit_surface_curvature(gn, Mt<S, D>::Identity()), rk::Status::non_finite_input);
    Mt<S, D> Hn = Mt<S, D>::Identity();
    Hn(0, 0) = inf_<S>();
    check_checked(rk::implicit_surface_curvature(x, Hn), rk::Status::non_finite_input);
  }
  // ellipsoids
  V<S, D> A = V<S, D>::Constant(S(1));
  A(0) = S(2);
  const Mt<S, D> R = Mt<S, D>::Identity();
  V<S, D> X = V<S, D>::Zero();
  X(0) = S(2);  // on the surface
  check_checked(rk::ellipsoid_at_point(A, R, X), rk::Status::ok);
  check_checked(rk::ellipsoid_at_normal(A, R, n), rk::Status::ok);
  for (const S bad : {S(0), S(-1)}) {
    V<S, D> Ab = A;
    Ab(D - 1) = bad;
    check_checked(rk::ellipsoid_at_point(Ab, R, X), rk::Status::invalid_size);
    check_checked(rk::ellipsoid_at_normal(Ab, R, n), rk::Status::invalid_size);
  }
  {
    V<S, D> An = A;
    An(0) = nan_<S>();
    check_checked(rk::ellipsoid_at_point(An, R, X), rk::Status::non_finite_input);
    check_checked(rk::ellipsoid_at_normal(An, R, n), rk::Status::non_finite_input);
    V<S, D> Xn = X;
    Xn(1) = inf_<S>();
    check_checked(rk::ellipsoid_at_point(A, R, Xn), rk::Status::non_finite_input);
    Mt<S, D> Rn = R;
    Rn(0, 1) = nan_<S>();
    check_checked(rk::ellipsoid_at_point(A, Rn, X), rk::Status::non_finite_input);
    check_checked(rk::ellipsoid_at_normal(A, Rn, n), rk::Status::non_finite_input);
    V<S, D> nn = n;
    nn(0) = nan_<S>();
    check_checked(rk::ellipsoid_at_normal(A, R, nn), rk::Status::non_finite_input);
  }
  check_checked(rk::ellipsoid_at_point(A, R, V<S, D>(S(1.01) * X)), rk::Status::point_not_on_surface);
  check_checked(rk::ellipsoid_at_point(A, R, V<S, D>::Zero()), rk::Status::point_not_on_surface);
  check_checked(rk::ellipsoid_at_normal(A, R, V<S, D>::Zero()), rk::Status::zero_normal);
  check_checked(rk::ellipsoid_at_normal(A, R, V<S, D>(S(1.1) * n)), rk::Status::non_unit_normal);
  if constexpr (D == 2) {
    check_checked(rk::ellipse_at_parameter(S(2), S(1), S(0.3), S(0.7)), rk::Status::ok);
    check_checked(rk::ellipse_at_parameter(S(0), S(1), S(0.3), S(0.7)), rk::Status::invalid_size);
    check_checked(rk::ellipse_at_parameter(S(2), S(-1), S(0.3), S(0.7)), rk::Status::invalid_size);
    check_checked(rk::ellipse_at_parameter(S(2), S(1), nan_<S>(), S(0.7)), rk::Status::non_finite_input);
    // κ = ab/(a² sin²s + b² cos²s)^{3/2}, K = −κ t tᵀ (theory §1)
    const double a = 2, b = 1, s = 0.7;
    const auto sp = rk::ellipse_at_parameter(S(a), S(b), S(0), S(s)).value();
    const double kappa = a * b / std::pow(a * a * std::sin(s) * std::sin(s) + b * b * std::cos(s) * std::cos(s), 1.5);
    const Vd<2> t = perp2(sp.normal.template cast<double>());
    H4_CHECK_NEAR(sp.K, Md<2>(-kappa * t * t.transpose()), 10 * tol<S>(), 10 * tol<S>());
  }
}

// No NaN ever escapes through value_or_fallback(): random mixes of bad and good input.
TEMPLATE_TEST_CASE_SIG("bad input: no NaN in any fallback", "[bad_input]", ((typename S, int D), S, D),
                       ROLLKIN_TEST_CONFIGS) {
  Rng g(0xfa11u + static_cast<unsigned>(D));
  const S specials[] = {nan_<S>(), inf_<S>(), -inf_<S>(), S(0), S(1e30), S(-1e-30)};
  for (int k = 0; k < 200; ++k) {
    Good<S, D> b;
    b.xp += S(0.1) * g.vector<Vd<D>>().template cast<S>();
    V<S, D>* vs[] = {&b.xp, &b.xq, &b.xc, &b.n};
    const int which = static_cast<int>((g.uniform() + 1) * 3);  // 0..5
    const int i = static_cast<int>((g.uniform() + 1) * 0.5 * D) % D;
    const S sp = specials[static_cast<unsigned>(k) % 6u];
    if (which < 4) (*vs[which])(i) = sp;
    else if (which == 4) b.Kp(i, i) = sp;
    else b.Kq(i, 0) = sp;
    const auto cc = b.make();
    CHECK(finite_value(cc.value_or_fallback()));
    const auto c = cc.value_or_fallback();  // a valid contact or the finite placeholder
    auto m = random_motion<S, D>(g);
    if (k % 3 == 0) m.dth_q(0) = sp;
    CHECK(finite_value(rk::rolling_type3(c, m).value_or_fallback()));
    CHECK(finite_value(rk::contact_travel(c, m).value_or_fallback()));
    CHECK(finite_value(rk::rolling_type2_vector(c, m).value_or_fallback()));
    CHECK(finite_value(rk::decompose(c, m).value_or_fallback()));
    CHECK(finite_value(rk::decomposition_matrix(c).value_or_fallback()));
    CHECK(finite_value(rk::reconstruction_matrix(c, rk::tangent_basis(c.n())).value_or_fallback()));
    CHECK(finite_value(rk::rolling_type2(c, m, c.n()).value_or_fallback()));
    CHECK(finite_value(rk::make_motion(m.du_p, m.du_q, m.dth_p, m.dth_q).value_or_fallback()));
  }
}

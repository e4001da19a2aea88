// Transport of contact histories (include/rollkin/transport.hpp; theory §2, §10.1).
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>
#include <rollkin/transport.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"
#include "support/configs.hpp"

namespace {
namespace rk = rollkin;
using Rng = rk::check::Random;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

template <class S, int D>
rk::Vec<S, D> unit(Rng& g) {
  for (;;) {
    const Eigen::Matrix<double, D, 1> v = g.vector<Eigen::Matrix<double, D, 1>>();
    if (v.norm() > 0.25) return (v / v.norm()).template cast<S>();
  }
}
M3 rot(const V3& phi) { return rk::rotation_matrix<double, 3>(phi); }
V3 logm(const M3& R) { return rk::rotation_increment(M3::Identity().eval(), R); }
}  // namespace

TEMPLATE_TEST_CASE_SIG("frame_rotation is the least rotation from n_old to n_new", "[transport]",
                       ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Rng g(11);
  const double tol = 1000 * static_cast<double>(rk::Tolerance<S>::epsilon());
  for (int k = 0; k < 40; ++k) {
    const rk::Vec<S, D> a = unit<S, D>(g), b = unit<S, D>(g);
    if (a.dot(b) < S(-0.9)) continue;
    const auto f = rk::frame_rotation(a, b);
    REQUIRE(f.ok());
    const rk::Mat<S, D> R = f.value().R;
    CHECK(static_cast<double>((R * a - b).norm()) <= tol);
    CHECK(static_cast<double>((R.transpose() * R - rk::Mat<S, D>::Identity()).norm()) <= tol);
    CHECK(static_cast<double>(R.determinant()) == Catch::Approx(1.0).margin(tol));
    // least: the rotation angle is the angle between the normals, acos(a·b), i.e. tr R =
    // 1 + 2 cos (3D) or 2 cos (2D) of that angle.
    const double c = static_cast<double>(a.dot(b));
    CHECK(static_cast<double>(R.trace()) == Catch::Approx(D == 3 ? 1 + 2 * c : 2 * c).margin(10 * tol));
    // a tangent vector lands in the new tangent plane with its length
    rk::Vec<S, D> xi = unit<S, D>(g);
    xi -= xi.dot(a) * a;
    const auto t = rk::transport_tangential(f.value(), xi);
    REQUIRE(t.ok());
    CHECK(static_cast<double>(std::abs(t.value().dot(b))) <= tol);
    CHECK(static_cast<double>(t.value().norm()) == Catch::Approx(static_cast<double>(xi.norm())).margin(tol));
  }
}

TEST_CASE("in 2D a tangent scalar along perp n needs no transport", "[transport]") {
  Rng g(5);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d a = unit<double, 2>(g), b = unit<double, 2>(g);
    const double s = g.uniform();
    const Eigen::Vector2d xi = s * Eigen::Vector2d(-a(1), a(0));
    const auto f = rk::frame_rotation(a, b).value();
    CHECK((rk::transport_tangential(f, xi).value() - s * Eigen::Vector2d(-b(1), b(0))).norm() <= 1e-15);
    // and the step-rotation form reduces to it
    const auto fe = rk::frame_rotation(a, b, Eigen::Matrix<double, 1, 1>(0.3), Eigen::Matrix<double, 1, 1>(-1.2)).value();
    CHECK((fe.R - f.R).norm() == 0.0);
  }
}

TEST_CASE("frame_rotation with the mean spin follows a rigidly rotating pair to second order", "[transport]") {
  // A pair rotating rigidly by Q = exp(phi) over a step: n_new = Q n_old, spin = phi·n. The
  // frame rotation differs from Q by O(h^3) per step (global O(h^2)); the step-rotation form is
  // Q itself.
  Rng g(21);
  const V3 n0 = unit<double, 3>(g), w = g.vector<V3>();
  double prev = 0;
  for (int k = 0; k < 4; ++k) {
    const double h = 0.1 / std::pow(2.0, k);
    const M3 Q = rot(h * w);
    const V3 n1 = Q * n0;
    const auto f = rk::frame_rotation(n0, n1, (h * w).dot(n1)).value();
    const double err = (f.R - Q).norm();
    if (k > 0) CHECK(prev / err == Catch::Approx(8.0).epsilon(0.05));
    prev = err;
    const auto fe = rk::frame_rotation(n0, n1, (h * w).eval(), (h * w).eval()).value();
    CHECK((fe.R - Q).norm() <= 1e-15);
  }
  // also for a large rigid rotation (1.3 rad): the step-rotation form is exact at any step
  const M3 Q = rot(1.3 * w.normalized());
  const V3 big = 1.3 * w.normalized();
  CHECK((rk::frame_rotation(n0, (Q * n0).eval(), big, big).value().R - Q).norm() <= 1e-14);
}

TEST_CASE("the step-rotation frame is exactly objective and symmetric in p and q", "[transport]") {
  // Observer 2 sees R' = Q1 R Q0^T for arbitrary (large) body rotations, normals and observer
  // rotations Q0 (start of the step) and Q1 (end), with increments from the log map.
  Rng g(31);
  for (int k = 0; k < 30; ++k) {
    const V3 ap = 0.8 * g.vector<V3>(), aq = 0.8 * g.vector<V3>();
    const V3 n0 = unit<double, 3>(g);
    const V3 n1 = (n0 + 0.5 * unit<double, 3>(g)).normalized();
    const M3 Q0 = rot(2.0 * g.vector<V3>()), Q1 = rot(2.0 * g.vector<V3>());
    const auto f = rk::frame_rotation(n0, n1, ap, aq);
    REQUIRE(f.ok());
    const V3 ap2 = logm(Q1 * rot(ap) * Q0.transpose()), aq2 = logm(Q1 * rot(aq) * Q0.transpose());
    const auto f2 = rk::frame_rotation((Q0 * n0).eval(), (Q1 * n1).eval(), ap2, aq2);
    REQUIRE(f2.ok());
    CHECK((f2.value().R - Q1 * f.value().R * Q0.transpose()).norm() <= 1e-13);
    // p <-> q: n -> -n, increments exchanged: the same rotation
    CHECK((rk::frame_rotation((-n0).eval(), (-n1).eval(), aq, ap).value().R - f.value().R).norm() <= 1e-13);
    CHECK((f.value().R * n0 - n1).norm() <= 1e-14);
    // to first order it is the mean-spin frame
    const double h = 1e-4;
    const V3 bp = h * ap, bq = h * aq;
    const V3 m1 = (rot(0.5 * (bp + bq)) * n0).normalized();
    const auto e = rk::frame_rotation(n0, m1, bp, bq).value();
    const auto s = rk::frame_rotation(n0, m1, (0.5 * (bp + bq)).dot(m1)).value();
    CHECK((e.R - s.R).norm() <= 1e-3 * h);
  }
}

TEST_CASE("relative_rotation_increment is exactly objective and flips under relabelling", "[transport]") {
  Rng g(41);
  for (int k = 0; k < 30; ++k) {
    const V3 ap = 0.9 * g.vector<V3>(), aq = 0.9 * g.vector<V3>();
    const M3 Q0 = rot(2.0 * g.vector<V3>()), Q1 = rot(2.0 * g.vector<V3>());
    const V3 r = rk::relative_rotation_increment<double, 3>(ap, aq);
    const V3 r2 = rk::relative_rotation_increment<double, 3>(logm(Q1 * rot(ap) * Q0.transpose()),
                                                             logm(Q1 * rot(aq) * Q0.transpose()));
    CHECK((r2 - Q1 * r).norm() <= 1e-13);
    CHECK((rk::relative_rotation_increment<double, 3>(aq, ap) + r).norm() <= 1e-14);
    // its rotation is the relative rotation of the step: exp(r) ΔR^p = ΔR^q ... to first order;
    // exactly, ΔR^pᵀ ΔR^q = exp(ΔR^pᵀ r)
    CHECK((rot(rot(ap).transpose() * r) - rot(ap).transpose() * rot(aq)).norm() <= 1e-13);
    const double h = 1e-5;
    CHECK((rk::relative_rotation_increment<double, 3>((h * ap).eval(), (h * aq).eval()) - h * (aq - ap)).norm() <=
          h * h * 2.0);
  }
  CHECK((rk::relative_rotation_increment<double, 2>(Eigen::Matrix<double, 1, 1>(0.2), Eigen::Matrix<double, 1, 1>(0.5)) -
         Eigen::Matrix<double, 1, 1>(0.3)).norm() <= 1e-16);
}

TEST_CASE("finite_deformation is exactly objective and zero for a finite rigid motion", "[transport]") {
  Rng g(51);
  for (int k = 0; k < 30; ++k) {
    const V3 n = unit<double, 3>(g), xc = g.vector<V3>();
    const V3 xp = xc - 1.2 * n + 0.2 * g.vector<V3>(), xq = xc + 0.7 * n + 0.2 * g.vector<V3>();
    const M3 K = M3::Zero();
    const auto c = rk::make_contact(xp, xq, xc, n, K, K).value();
    // a finite rigid motion of the pair: x -> Q x + b for both bodies
    const M3 Q = rot(1.5 * g.vector<V3>());
    const V3 b = g.vector<V3>(), phi = logm(Q);
    const rk::PairMotion<double, 3> rigid{(Q * xp + b - xp).eval(), (Q * xq + b - xq).eval(), phi, phi};
    CHECK(rk::finite_deformation(c, rigid).norm() <= 1e-14);
    // a general motion seen by a second observer with rotations Q0, Q1 and translations
    const rk::PairMotion<double, 3> m{0.1 * g.vector<V3>(), 0.1 * g.vector<V3>(), 0.5 * g.vector<V3>(),
                                      0.5 * g.vector<V3>()};
    const M3 Q0 = rot(2.0 * g.vector<V3>()), Q1 = rot(2.0 * g.vector<V3>());
    const V3 c0 = g.vector<V3>(), c1 = g.vector<V3>();
    const auto c2 = rk::make_contact((Q0 * xp + c0).eval(), (Q0 * xq + c0).eval(), (Q0 * xc + c0).eval(),
                                     (Q0 * n).eval(), K, K)
                        .value();
    const auto move = [&](const V3& x0, const V3& du) { return (Q1 * (x0 + du) + c1 - Q0 * x0 - c0).eval(); };
    const rk::PairMotion<double, 3> m2{move(xp, m.du_p), move(xq, m.du_q),
                                       logm(Q1 * rot(m.dth_p) * Q0.transpose()),
                                       logm(Q1 * rot(m.dth_q) * Q0.transpose())};
    CHECK((rk::finite_deformation(c2, m2) - Q1 * rk::finite_deformation(c, m)).norm() <= 1e-13);
    // to first order it is eq. (1)
    const double h = 1e-5;
    const rk::PairMotion<double, 3> small{h * m.du_p, h * m.du_q, h * m.dth_p, h * m.dth_q};
    CHECK((rk::finite_deformation(c, small) - rk::deformation(c, small)).norm() <= 10 * h * h);
  }
}

TEST_CASE("transport statuses for bad input", "[transport]") {
  const V3 n(0, 0, 1), m(0, 1, 0);
  CHECK(rk::frame_rotation(V3(0, 0, 1.1), m).status() == rk::Status::non_unit_normal);
  CHECK(rk::frame_rotation(n, V3::Zero().eval()).status() == rk::Status::zero_normal);
  CHECK(rk::frame_rotation(n, V3(NAN, 0, 1)).status() == rk::Status::non_finite_input);
  const auto opp = rk::frame_rotation(n, V3(0, 0, -1));
  CHECK(opp.status() == rk::Status::opposite_normals);
  CHECK(opp.value_or_fallback().R == M3::Identity());
  CHECK(rk::frame_rotation(n, m, NAN).status() == rk::Status::non_finite_input);
  CHECK(rk::frame_rotation(n, m, V3(NAN, 0, 0), V3::Zero().eval()).status() == rk::Status::non_finite_input);
  // a half turn of the mean body rotation onto the opposite normal
  CHECK(rk::frame_rotation(n, n, V3(M_PI, 0, 0), V3(M_PI, 0, 0)).status() == rk::Status::opposite_normals);
  const auto f = rk::frame_rotation(n, m).value();
  const auto bad = rk::transport_tangential(f, V3(1, 0, 0.1));
  CHECK(bad.status() == rk::Status::not_tangent);
  CHECK((bad.value_or_fallback() - f.R * V3(1, 0, 0)).norm() <= 1e-15);
  CHECK(rk::transport_tangential(f, V3(NAN, 0, 0)).status() == rk::Status::non_finite_input);
  CHECK(rk::transport_rolling(f, V3(1, 2, 0)).ok());
  const auto tw = rk::transport_twist(f, V3(0, 0, 0.3));
  REQUIRE(tw.ok());
  CHECK((tw.value() - 0.3 * m).norm() <= 1e-16);
  CHECK(rk::transport_twist(f, V3(0.1, 0, 0.3)).status() == rk::Status::not_tangent);
  CHECK((rk::transport(f, n) - m).norm() <= 1e-16);
}

TEST_CASE("a transported spring keeps its length over many steps, a projected one does not", "[transport]") {
  // The normal turns steadily by 1e-2 rad per step about a tangent axis, for 300 steps (3 rad).
  // LAMMPS-style projection shrinks the spring by cos(1e-2) per step; transport keeps it.
  const V3 axis(1, 0, 0);
  V3 n(0, 0, 1), xi(0, 1, 0), pj = xi;
  for (int k = 0; k < 300; ++k) {
    const V3 n1 = rot(1e-2 * axis) * n;
    xi = rk::transport_tangential(rk::frame_rotation(n, n1).value(), xi).value();
    pj -= pj.dot(n1) * n1;
    n = n1;
  }
  CHECK(std::abs(xi.norm() - 1) <= 1e-13);
  CHECK(std::abs(xi.dot(n)) <= 1e-13);
  CHECK(pj.norm() == Catch::Approx(std::pow(std::cos(1e-2), 300)).epsilon(1e-12));
}

TEST_CASE("frame_spin is the normal part of the mean rotation about the mid-step normal", "[transport]") {
  const V3 n0(0, 0, 1), n1 = V3(0, 0.6, 0.8);
  const rk::PairMotion<double, 3> m{V3::Zero(), V3::Zero(), V3(0.1, 0, 0.2), V3(0, 0.3, 0.4)};
  CHECK(rk::frame_spin(n0, n1, m) == Catch::Approx(0.5 * (0.3 * 0.6 + 0.6 * 1.8) / std::sqrt(0.36 + 3.24)).epsilon(1e-15));
}

TEST_CASE("transport works with autodiff scalars: d(R xi)/d(spin) = n x R xi", "[transport][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using VA = Eigen::Matrix<AD, 3, 1>;
  const VA n0(AD(0), AD(0), AD(1)), n1(AD(0), AD(0.6), AD(0.8));
  const AD spin(0.3, 1, 0);
  const auto f = rk::frame_rotation(n0, n1, spin);
  REQUIRE(f.ok());
  const VA t = rk::transport_tangential(f.value(), VA(AD(1), AD(0), AD(0))).value();
  V3 val, der;
  for (int i = 0; i < 3; ++i) {
    val(i) = t(i).value();
    der(i) = t(i).derivatives()(0);
  }
  CHECK((der - V3(0, 0.6, 0.8).cross(val)).norm() <= 1e-15);
  CHECK(rk::frame_rotation(n0, n1, VA(AD(0.1), AD(0.2), AD(0)), VA(AD(0), AD(0.3), AD(0.1))).ok());
}

TEST_CASE("the step rotations' series agree with the closed forms to rounding", "[transport]") {
  // quat_of's series (|φ| < 0.01) and rotvec_of's (sin(|φ|/2) < 0.01) on both sides of their
  // thresholds: a term too few would miss by 1e-13 or more
  Rng g(43);
  for (const double a : {1e-3, 5e-3, 9.99e-3, 1.01e-2, 1.99e-2}) {
    for (int k = 0; k < 5; ++k) {
      const V3 axis = unit<double, 3>(g), phi = a * axis;
      CHECK((rot(phi) - Eigen::AngleAxisd(a, axis).toRotationMatrix()).cwiseAbs().maxCoeff() <= 1e-15);
      // log(exp(φ)): the quaternion of φ and back
      CHECK((rk::relative_rotation_increment<double, 3>(V3::Zero(), phi) - phi).norm() <= 1e-15 * a);
    }
  }
}

TEMPLATE_TEST_CASE("the per-component products of the step arithmetic are Eigen's expressions", "[transport]", float,
                   double) {
  // detail::cross3, dot_of, norm2, mat_apply (types.hpp) replace Eigen's cross, dot, squaredNorm
  // and R * v in the law's loop; on x86-64's SSE2 code they sum in Eigen's order, bitwise (so
  // the driver's results did not change when they came in), elsewhere to rounding.
  using S = TestType;
  namespace d = rk::detail;
  Rng g(20261224);
  for (int k = 0; k < 200; ++k) {
    Eigen::Matrix<S, 3, 3> R;
    for (int c = 0; c < 3; ++c) R.col(c) = g.vector<V3>().template cast<S>();
    const Eigen::Matrix<S, 2, 2> R2 = R.template topLeftCorner<2, 2>();
    const rk::Vec<S, 3> a = g.vector<V3>().template cast<S>(), b = g.vector<V3>().template cast<S>();
    const Eigen::Matrix<S, 4, 1> q = g.vector<Eigen::Vector4d>().template cast<S>();
    const rk::Vec<S, 2> a2 = a.template head<2>(), b2 = b.template head<2>();
#if defined(EIGEN_VECTORIZE_SSE2) && !defined(EIGEN_VECTORIZE_AVX) && !defined(__FMA__)
    const S tol = 0;
#else
    const S tol = 8 * std::numeric_limits<S>::epsilon();
#endif
    CHECK((d::cross3<S>(a, b) - a.cross(b)).cwiseAbs().maxCoeff() <= tol);
    CHECK(std::abs(d::dot_of<S, 3>(a, b) - a.dot(b)) <= tol);
    CHECK(std::abs(d::dot_of<S, 2>(a2, b2) - a2.dot(b2)) <= tol);
    CHECK(std::abs(d::norm2<S, 3>(a) - a.squaredNorm()) <= tol);
    CHECK(std::abs(d::norm2<S, 4>(q) - q.squaredNorm()) <= tol);
    CHECK((d::mat_apply<S, 3>(R, a) - R * a).cwiseAbs().maxCoeff() <= tol);
    CHECK((d::mat_apply<S, 2>(R2, a2) - R2 * a2).cwiseAbs().maxCoeff() <= tol);
  }
}

TEMPLATE_TEST_CASE("vec_of and quat_vec store their entries in order, bitwise, on every path", "[transport]",
                   float, double) {
  // detail::vec_of (types.hpp) and quat_vec (detail/rotations.hpp) build the step arithmetic's
  // vectors as packets in registers where Eigen's code loads them as packets (SSE2 double, a
  // float 4-vector): the entries must land in their places unchanged (signed zeros, a NaN among
  // them), as Eigen's constructor puts them
  using S = TestType;
  namespace d = rk::detail;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S x[4] = {S(1.5), S(-0.0), nan, S(-3e-7)};
  const auto same_bits = [](const auto& u, const auto& v) {
    return std::memcmp(u.data(), v.data(), sizeof(S) * std::size_t(u.size())) == 0;
  };
  for (int r = 0; r < 4; ++r) {  // each entry in each place
    const S a = x[r], b = x[(r + 1) % 4], c = x[(r + 2) % 4], e = x[(r + 3) % 4];
    CHECK(same_bits(d::vec_of<S>(a, b), Eigen::Matrix<S, 2, 1>(a, b)));
    CHECK(same_bits(d::vec_of<S>(a, b, c), Eigen::Matrix<S, 3, 1>(a, b, c)));
    CHECK(same_bits(d::vec_of<S>(a, b, c, e), Eigen::Matrix<S, 4, 1>(a, b, c, e)));
    CHECK(same_bits(d::quat_vec<S>(Eigen::Matrix<S, 4, 1>(a, b, c, e)), Eigen::Matrix<S, 3, 1>(b, c, e)));
  }
}

// "Never a silent NaN" for finite inputs that overflow (status.hpp; theory §9): a seeded sweep of
// random and degenerate contacts, motions, mode coordinates, directions and surfaces whose
// magnitudes span 10^±305 (double) or 10^±35 (float), in 2D and 3D. For every function that
// returns Checked<T> — make_contact, make_motion, make_tangent_basis, rolling_type2/_vector/
// _normal, rolling_type3, contact_travel, decompose (every option), reconstruct, the matrix
// functions and the curvature helpers — value_or_fallback() must be finite and ok() must imply
// a finite value; a Contact must store a finite (K^p+K^q)⁺ whatever its type3_status().
#include <cmath>
#include <limits>
#include <map>
#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>
#include <sstream>
#include <string>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

namespace {

namespace rk = rollkin;

template <class T>
bool finite_value(const T& x) {
  return rk::check::flatten(x).allFinite();
}
template <class S, int D>
bool finite_value(const rk::Contact<S, D>& c) {
  return finite_value(c.x_p()) && finite_value(c.x_q()) && finite_value(c.x_c()) &&
         finite_value(c.n()) && finite_value(c.K_p()) && finite_value(c.K_q()) &&
         finite_value(c.curvature_sum_inverse());
}
template <class S, int D>
bool finite_value(const rk::PairMotion<S, D>& m) {
  return m.finite();
}
template <class S, int D>
bool finite_value(const rk::ContactTravel<S, D>& t) {
  return finite_value(t.dr_p) && finite_value(t.dr_q);
}
template <class S, int D>
bool finite_value(const rk::Modes<S, D>& m) {
  return finite_value(m.y) && finite_value(m.basis.matrix);
}
template <class S, int D>
bool finite_value(const rk::TangentBasis<S, D>& b) {
  return finite_value(b.matrix);
}
template <class S, int D>
bool finite_value(const rk::SurfacePoint<S, D>& p) {
  return finite_value(p.point) && finite_value(p.normal) && finite_value(p.K);
}

/// Seeded inputs of every size, and the tally of checked results that break the contract.
template <class S, int D>
struct Sweep {
  using V = rk::Vec<S, D>;
  using M = rk::Mat<S, D>;
  using R = rk::Rot<S, D>;
  static constexpr int kExp = std::numeric_limits<S>::max_exponent10 - 3;  // 305 / 35

  rk::check::Random g;
  long results = 0;                      // checked results examined
  std::map<std::string, long> failures;  // function: broken results
  std::string first;                     // the first broken result

  explicit Sweep(std::uint64_t seed) : g(seed) {}

  /// 10^u, u uniform in (−kExp, kExp), with a random sign when `sign`.
  S magnitude(bool sign = false) {
    const S m = S(std::pow(10.0, kExp * g.uniform()));
    return sign && g.uniform() < 0 ? -m : m;
  }
  V vec() { return V(g.template vector<V>() * magnitude()); }
  V unit() {
    V v = g.template vector<V>();
    while (v.squaredNorm() < S(0.04)) v = g.template vector<V>();
    return V(v / std::sqrt(v.squaredNorm()));
  }
  M rotation() {
    if constexpr (D == 2) {
      const S a = S(3 * g.uniform());
      M Q;
      Q << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
      return Q;
    } else {
      const Eigen::Matrix<S, 4, 1> q = g.template vector<Eigen::Matrix<S, 4, 1>>();
      return Eigen::Quaternion<S>(q(0), q(1), q(2), q(3) + S(2)).normalized().toRotationMatrix();
    }
  }

  template <class T>
  void check(const char* function, const rk::Checked<T>& r) {
    ++results;
    const bool fallback_finite = finite_value(r.value_or_fallback());
    const bool ok_finite = !r.ok() || finite_value(r.value());
    if (fallback_finite && ok_finite) return;
    ++failures[function];
    if (first.empty())
      first = std::string(function) + ", status " + rk::status_name(r.status()) +
              (fallback_finite ? "" : ", non-finite value_or_fallback()") +
              (ok_finite ? "" : ", ok with a non-finite value");
  }
  template <class T>
  void check_plain(const char* function, const T& value) {  // a Contact's stored inverse
    check(function, rk::Checked<T>(value, rk::Status::ok));
  }

  /// One random or degenerate geometry (kind 0..7) and everything computed on it.
  void trial(int kind) {
    const V n = unit();
    const V t = rk::tangent_basis(n).t1();  // a unit tangent
    V xc = vec(), xp, xq;
    const S rp = magnitude(), rq = magnitude();
    M Kp = rk::sphere_curvature(rp, n), Kq = rk::sphere_curvature(rq, n);
    switch (kind) {
      case 1: {  // ellipsoids of any size
        const V Ap = V(V::Constant(S(1.5)) + g.template vector<V>()) * magnitude();
        const V Aq = V(V::Constant(S(1.5)) + g.template vector<V>()) * magnitude();
        const auto sp = rk::ellipsoid_at_normal(Ap, rotation(), n);
        const auto sq = rk::ellipsoid_at_normal(Aq, rotation(), V(-n));
        check("ellipsoid_at_normal", sp);
        check("ellipsoid_at_normal", sq);
        Kp = sp.value_or_fallback().K;
        Kq = sq.value_or_fallback().K;
        break;
      }
      case 2:  // flat on flat
        Kp.setZero();
        Kq.setZero();
        break;
      case 3:  // parallel cylinders
        Kp = -t * t.transpose() / rp;
        Kq = -t * t.transpose() / rq;
        break;
      case 4:  // conforming: sphere in a cup of the same radius
        Kp = rk::cup_curvature(rq, n);
        break;
      case 5:  // symmetric tangent K of independent sizes
        if constexpr (D == 3) {
          const V t2 = n.cross(t);
          Kp = magnitude(true) * t * t.transpose() + magnitude(true) * t2 * t2.transpose();
          Kq = magnitude(true) * (t * t2.transpose() + t2 * t.transpose());
        } else {
          Kp = magnitude(true) * t * t.transpose();
          Kq = magnitude(true) * t * t.transpose();
        }
        break;
      default:
        break;
    }
    if (kind == 6) {  // reference points far apart on either side: differences overflow
      xp = V(-V::Constant(magnitude())) + unit() * magnitude();
      xq = V(V::Constant(magnitude())) + unit() * magnitude();
    } else {
      xp = V(xc - magnitude() * n + vec());
      xq = V(xc + magnitude() * n + vec());
    }
    if (kind == 7) xc = V(xc * magnitude());

    const auto cc = rk::make_contact(xp, xq, xc, n, Kp, Kq);
    check("make_contact", cc);
    const rk::Contact<S, D> c = cc.value_or_fallback();
    check_plain("Contact::curvature_sum_inverse", c.curvature_sum_inverse());

    const auto mm = rk::make_motion(vec(), vec(), R(g.template vector<R>() * magnitude()),
                                    R(g.template vector<R>() * magnitude()));
    check("make_motion", mm);
    const rk::PairMotion<S, D> m = mm.value_or_fallback();

    check("rolling_type3", rk::rolling_type3(c, m));
    check("contact_travel", rk::contact_travel(c, m));
    check("rolling_type2", rk::rolling_type2(c, m, t));
    check("rolling_type2", rk::rolling_type2(c, m, unit()));
    check("rolling_type2_normal", rk::rolling_type2_normal(c, m));
    check("rolling_type2_vector", rk::rolling_type2_vector(c, m));
    const rk::TangentBasis<S, D> basis = rk::tangent_basis(c.n());
    const rk::RollingCoordinates rollings[] = {rk::RollingCoordinates::type3,
                                               rk::RollingCoordinates::type1};
    const rk::RigidCoordinates rigids[] = {rk::RigidCoordinates::contact_mean,
                                           rk::RigidCoordinates::branch};
    for (const auto rolling : rollings) {
      check("objective_coordinate_matrix", rk::objective_coordinate_matrix(c, basis, rolling));
      for (const auto rigid : rigids) {
        const rk::DecompositionOptions o{rolling, rigid};
        const auto md = rk::decompose(c, m, o);
        check("decompose", md);
        check("reconstruct", rk::reconstruct(c, md.value_or_fallback()));
        rk::Modes<S, D> modes = md.value_or_fallback();
        for (int i = 0; i < modes.y.size(); ++i) modes.y(i) = S(g.uniform()) * magnitude();
        check("reconstruct", rk::reconstruct(c, modes));
        check("decomposition_matrix", rk::decomposition_matrix(c, basis, o));
        if (kind % 2 == 0) check("reconstruction_matrix", rk::reconstruction_matrix(c, basis, o));
      }
    }
    check("make_tangent_basis", rk::make_tangent_basis(n, t));
    check("make_tangent_basis",
          rk::make_tangent_basis(n, V(t * (S(1) + S(1e-3) * S(g.uniform())))));
    check("implicit_surface_curvature",
          rk::implicit_surface_curvature(vec(), M(g.template vector<M>() * magnitude())));
    const V A = V(V::Constant(S(1.5)) + g.template vector<V>()) * magnitude();
    check("ellipsoid_at_point", rk::ellipsoid_at_point(A, rotation(), V(A.cwiseProduct(unit()))));
    if constexpr (D == 2)
      check("ellipse_at_parameter", rk::ellipse_at_parameter(magnitude(), magnitude(),
                                                             magnitude(true), S(3 * g.uniform())));
  }

  std::string summary() const {
    std::ostringstream os;
    os << results << " checked results; broken:";
    for (const auto& [f, k] : failures) os << " " << f << " " << k << ";";
    os << "\n  first: " << first;
    return os.str();
  }
  long broken() const {
    long k = 0;
    for (const auto& f : failures) k += f.second;
    return k;
  }
};

}  // namespace

TEMPLATE_TEST_CASE_SIG("overflow: finite inputs of any magnitude never give a silent Inf or NaN",
                       "[overflow][status]", ((typename S, int D), S, D), ROLLKIN_TEST_CONFIGS) {
  Sweep<S, D> sweep(0x0f10u + 16u * static_cast<unsigned>(D) + sizeof(S));
  for (int k = 0; k < 16000 / rollkin_test_sweep_divisor; ++k) sweep.trial(k % 8);
  INFO(sweep.summary());
  CHECK(sweep.results > 400000 / rollkin_test_sweep_divisor);
  CHECK(sweep.broken() == 0);
}

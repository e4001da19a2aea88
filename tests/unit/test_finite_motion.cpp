// Property file, finite motions: the finite-increment method of theory §10 checked against
// contact travel and Type 3 rolling (theory §3.6).
//
// Two ellipses (2D) or two ellipsoids (3D; unequal semi-axes, general orientations) are moved
// along smooth prescribed paths τ ∈ [0, 1] while staying in contact:
//   (a) with slip: p's translation and rotation and q's rotation are prescribed, q's centre is
//       c_q = c_p + s(τ) u(τ) along a prescribed rotating direction u, and s(τ) is solved so the
//       bodies touch — an arbitrary motion with rolling, sliding and (3D) twist;
//   (b) without slip: p's motion and q's rotation are prescribed and q's centre follows the
//       no-slip ODE ċ_q = v_p(x_c) − ω_q × (x_c − c_q) (the material points at the contact have
//       the same velocity), integrated with RK4 on a grid much finer than the tested steps.
// At every sample the TRUE contact is located geometrically, independently of the library:
// the normal n with X_q(−n) = X_p(n), X(m) the support point of the ellipsoid (Newton on
// (n, s)). The material coordinates ξ = Rᵀ(x_c − c) of the contact point on each body are
// the truth. For a step h (N = 1/h steps), the library is given mid-step geometry (n, x_c,
// K^p, K^q from rollkin::ellipsoid_at_normal) and the increments m = [Δc_p, Δc_q,
// log(R_p' R_pᵀ), log(R_q' R_qᵀ)]; its contact travel δr^p, δr^q (and, without slip, Type 3),
// rotated back into each body frame with the mid-step rotation, must match Δξ^p, Δξ^q step by
// step. The accumulated error Σ_k |Δξ_k − R_midᵀ δr_k| must fall as h² (ratio ≈ 4 when h is
// halved). A flipped sign of K (or K^p ↔ K^q) makes the errors O(1) and non-convergent; the
// tests check that too, so they can fail if the sign convention were wrong.

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>
#include <rollkin/rollkin.hpp>
#include <vector>

#include "support/catch.hpp"
#include "support/instantiations.hpp"

namespace {
namespace finite_motion_test {

using rollkin::Mat;
using rollkin::Rot;
using rollkin::Vec;

constexpr double kPi = 3.14159265358979323846;

// ---- small geometric helpers (double; D = 2 or 3) -------------------------------------------

/// ω × r, with ω a scalar about e3 in 2D.
template <int D>
Vec<double, D> cross(const Rot<double, D>& w, const Vec<double, D>& r) {
  if constexpr (D == 2) {
    return w(0) * Vec<double, 2>(-r(1), r(0));
  } else {
    return w.cross(r);
  }
}

/// log of a rotation matrix: angle (2D) or rotation vector (3D, Eigen::AngleAxis).
template <int D>
Rot<double, D> rotation_log(const Mat<double, D>& R) {
  if constexpr (D == 2) {
    return Rot<double, 2>(std::atan2(R(1, 0), R(0, 0)));
  } else {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
  }
}

Mat<double, 2> rot2(double a) {
  Mat<double, 2> R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}
Mat<double, 3> rot3(double a, const Vec<double, 3>& axis) {
  return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
}

/// Support point (body frame) of the ellipsoid with semi-axes A for the outward normal m
/// (body frame): the maximiser of m·X over the surface, X = A² ∘ m / √(Σ A_i² m_i²).
template <int D>
Vec<double, D> support(const Vec<double, D>& A, const Vec<double, D>& m) {
  const Vec<double, D> A2 = A.cwiseProduct(A);
  return A2.cwiseProduct(m) / std::sqrt(A2.dot(m.cwiseProduct(m)));
}

/// A scalar path f(τ) = f0 + f1 τ + f2 sin(π τ) + f3 τ², with its derivative.
struct ScalarPath {
  double f0 = 0, f1 = 0, f2 = 0, f3 = 0;
  double value(double t) const { return f0 + f1 * t + f2 * std::sin(kPi * t) + f3 * t * t; }
  double rate(double t) const { return f1 + f2 * kPi * std::cos(kPi * t) + 2 * f3 * t; }
};

/// A smooth rotation path with its spatial angular velocity ω = vee(Ṙ Rᵀ):
/// 2D R = rot(α(τ)) R0; 3D R = Exp(α(τ) a) Exp(β(τ) b) R0.
template <int D>
struct RotationPath {
  Mat<double, D> R0 = Mat<double, D>::Identity();
  ScalarPath alpha, beta;
  Vec<double, 3> a = Vec<double, 3>::UnitZ(), b = Vec<double, 3>::UnitX();

  Mat<double, D> R(double t) const {
    if constexpr (D == 2) {
      return rot2(alpha.value(t)) * R0;
    } else {
      return rot3(alpha.value(t), a) * rot3(beta.value(t), b) * R0;
    }
  }
  Rot<double, D> omega(double t) const {
    if constexpr (D == 2) {
      return Rot<double, 2>(alpha.rate(t));
    } else {
      return alpha.rate(t) * a.normalized() +
             beta.rate(t) * (rot3(alpha.value(t), a) * b.normalized());
    }
  }
};

/// A smooth translation path c(τ) = c0 + v τ + w sin(π τ), with its derivative.
template <int D>
struct TranslationPath {
  Vec<double, D> c0 = Vec<double, D>::Zero(), v = Vec<double, D>::Zero(), w = Vec<double, D>::Zero();
  Vec<double, D> c(double t) const { return c0 + v * t + w * std::sin(kPi * t); }
  Vec<double, D> rate(double t) const { return v + w * (kPi * std::cos(kPi * t)); }
};

template <int D>
struct Scenario {
  Vec<double, D> Ap, Aq;       ///< semi-axes
  TranslationPath<D> cp;       ///< centre of p
  RotationPath<D> Rp, Rq;      ///< orientations
  RotationPath<D> u;           ///< (a) direction of c_q − c_p: u(τ) = R_u(τ) e1
  Vec<double, D> n0;           ///< initial contact normal (global)
  bool rolling = false;        ///< (b): q's centre follows the no-slip ODE
};

/// One configuration with its true (geometric) contact.
template <int D>
struct Sample {
  Vec<double, D> cp, cq, n, xc;
  Mat<double, D> Rp, Rq;
  double s = 0;  ///< (a) |c_q − c_p| along u
};

/// The true contact: solves X_q(−n) − X_p(n) = 0 for the normal n and the position
/// c_q = base + s e of q (D equations, D unknowns: D−1 tangent coordinates of n, and s)
/// by Newton's method with a central-difference Jacobian. n_guess, s_guess: starting point.
template <int D>
bool solve_contact(const Scenario<D>& sc, const Vec<double, D>& cp, const Mat<double, D>& Rp,
                   const Mat<double, D>& Rq, const Vec<double, D>& base, const Vec<double, D>& e,
                   Vec<double, D>& n, double& s) {
  using V = Vec<double, D>;
  auto residual = [&](const V& nn, double ss) {
    const V Xp = cp + Rp * support<D>(sc.Ap, Rp.transpose() * nn);
    const V Xq = base + ss * e + Rq * support<D>(sc.Aq, -(Rq.transpose() * nn));
    return V(Xq - Xp);
  };
  for (int it = 0; it < 60; ++it) {
    const V F = residual(n, s);
    if (F.template lpNorm<Eigen::Infinity>() < 1e-14) return true;
    const auto T = rollkin::tangent_basis(n).matrix;
    auto at = [&](const V& z) {
      const V nn = (n + T * z.template head<D - 1>()).normalized();
      return residual(nn, s + z(D - 1));
    };
    Mat<double, D> J;
    const double eps = 1e-7;
    for (int j = 0; j < D; ++j) {
      V dz = V::Zero();
      dz(j) = eps;
      J.col(j) = (at(dz) - at(V(-dz))) / (2 * eps);
    }
    const V dz = J.fullPivLu().solve(V(-F));
    n = (n + T * dz.template head<D - 1>()).normalized();
    s += dz(D - 1);
  }
  return residual(n, s).template lpNorm<Eigen::Infinity>() < 1e-12;
}

/// The no-slip velocity of q's centre (b), for q's centre cq (projected onto contact first:
/// a smooth field that equals the exact one on the contact manifold). Updates n.
template <int D>
Vec<double, D> rolling_rate(const Scenario<D>& sc, double t, const Vec<double, D>& cq,
                            Vec<double, D>& n, bool& ok) {
  const Vec<double, D> cp = sc.cp.c(t);
  const Mat<double, D> Rp = sc.Rp.R(t), Rq = sc.Rq.R(t);
  double s = 0;
  const Vec<double, D> e = n;
  ok = solve_contact<D>(sc, cp, Rp, Rq, cq, e, n, s) && ok;
  const Vec<double, D> cq_on = cq + s * e;
  const Vec<double, D> xc = cp + Rp * support<D>(sc.Ap, Rp.transpose() * n);
  const Vec<double, D> vp = sc.cp.rate(t) + cross<D>(sc.Rp.omega(t), Vec<double, D>(xc - cp));
  return vp - cross<D>(sc.Rq.omega(t), Vec<double, D>(xc - cq_on));
}

/// True configurations and contacts at τ_j = j/M, j = 0..M.
template <int D>
std::vector<Sample<D>> trajectory(const Scenario<D>& sc, int M, bool& ok) {
  using V = Vec<double, D>;
  std::vector<Sample<D>> out;
  out.reserve(static_cast<std::size_t>(M + 1));
  ok = true;
  // initial contact from the initial normal (exact)
  Sample<D> s0;
  s0.cp = sc.cp.c(0);
  s0.Rp = sc.Rp.R(0);
  s0.Rq = sc.Rq.R(0);
  s0.n = sc.n0.normalized();
  s0.xc = s0.cp + s0.Rp * support<D>(sc.Ap, s0.Rp.transpose() * s0.n);
  s0.cq = s0.xc - s0.Rq * support<D>(sc.Aq, -(s0.Rq.transpose() * s0.n));
  s0.s = (s0.cq - s0.cp).norm();
  Sample<D> cur = s0;
  out.push_back(cur);
  const int sub = 4;  // RK4 sub-steps per sample in the rolling case
  for (int j = 1; j <= M; ++j) {
    const double t1 = double(j) / M;
    Sample<D> nx;
    nx.cp = sc.cp.c(t1);
    nx.Rp = sc.Rp.R(t1);
    nx.Rq = sc.Rq.R(t1);
    nx.n = cur.n;
    if (!sc.rolling) {
      const V e = sc.u.R(t1) * V::Unit(0);
      nx.s = cur.s;
      ok = solve_contact<D>(sc, nx.cp, nx.Rp, nx.Rq, nx.cp, e, nx.n, nx.s) && ok;
      nx.cq = nx.cp + nx.s * e;
    } else {
      V cq = cur.cq;
      V n = cur.n;
      const double H = 1.0 / (double(M) * sub);
      for (int k = 0; k < sub; ++k) {
        const double t = double(j - 1) / M + k * H;
        const V k1 = rolling_rate<D>(sc, t, cq, n, ok);
        const V k2 = rolling_rate<D>(sc, t + H / 2, V(cq + H / 2 * k1), n, ok);
        const V k3 = rolling_rate<D>(sc, t + H / 2, V(cq + H / 2 * k2), n, ok);
        const V k4 = rolling_rate<D>(sc, t + H, V(cq + H * k3), n, ok);
        cq += H / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      // project back onto exact contact (removes the O(H^4) drift of the gap)
      double s = 0;
      const V e = n;
      ok = solve_contact<D>(sc, nx.cp, nx.Rp, nx.Rq, cq, e, n, s) && ok;
      nx.cq = cq + s * e;
      nx.n = n;
    }
    nx.xc = nx.cp + nx.Rp * support<D>(sc.Ap, nx.Rp.transpose() * nx.n);
    out.push_back(nx);
    cur = nx;
  }
  return out;
}

enum class KMode { correct, flipped, swapped };

struct Errors {
  bool ok = true;           ///< all statuses ok, all contacts found
  double travel_p = 0;      ///< Σ |Δξ^p − R_pᵀ δr^p|
  double travel_q = 0;      ///< Σ |Δξ^q − R_qᵀ δr^q|
  double type3_p = 0;       ///< Σ |Δξ^p − R_pᵀ du^roll,3|
  double type3_q = 0;       ///< Σ |Δξ^q − R_qᵀ du^roll,3|
  double path_p = 0;        ///< max_k |ξ^p(τ_k) − ξ^p(0) − Σ_{j<k} R_pᵀ δr^p_j|
  double path_q = 0;
  double slip = 0;          ///< Σ |dū^def − P(Δv^q − Δv^p)| (relative material displacement)
  double slip_travel = 0;   ///< Σ |dū^def − P(R_p Δξ^p − R_q Δξ^q)|
  double type3_mean = 0;    ///< Σ |du^roll,3 − ½ P(R_p Δξ^p + R_q Δξ^q)| (mean travel, eq. 11)
  double relabelled = 0;    ///< Σ of the travel errors computed with p ↔ q relabelled (theory §7)
  double slip_len_true = 0, slip_len = 0;   ///< Σ |P(Δv^q − Δv^p)|, Σ |dū^def|
  double len_p_true = 0, len_q_true = 0;    ///< Σ |Δξ|: distance travelled over each surface
  double len_p = 0, len_q = 0;              ///< Σ |δr| (formula)
  double len_type3 = 0;                     ///< Σ |du^roll,3|
  double normal_def = 0;                    ///< Σ |n·du^def|
  double K_point_mismatch = 0;              ///< ellipsoid_at_normal point vs the tracked x_c
};

/// Compares the library with the true contact motion for N steps, sampled from a trajectory
/// computed at M = 2 N_max points (so that every step has a mid-step sample).
template <int D>
Errors evaluate(const Scenario<D>& sc, const std::vector<Sample<D>>& traj, int N,
                KMode mode = KMode::correct) {
  using V = Vec<double, D>;
  using Mt = Mat<double, D>;
  const int M = static_cast<int>(traj.size()) - 1;
  const int stride = M / N;  // even
  Errors e;
  V sum_p = V::Zero(), sum_q = V::Zero();
  const V xi_p0 = traj[0].Rp.transpose() * (traj[0].xc - traj[0].cp);
  const V xi_q0 = traj[0].Rq.transpose() * (traj[0].xc - traj[0].cq);
  for (int k = 0; k < N; ++k) {
    const Sample<D>& a = traj[static_cast<std::size_t>(k * stride)];
    const Sample<D>& m = traj[static_cast<std::size_t>(k * stride + stride / 2)];
    const Sample<D>& b = traj[static_cast<std::size_t>((k + 1) * stride)];
    // truth: material coordinates of the contact point on each body
    const V xi_pa = a.Rp.transpose() * (a.xc - a.cp), xi_pb = b.Rp.transpose() * (b.xc - b.cp);
    const V xi_qa = a.Rq.transpose() * (a.xc - a.cq), xi_qb = b.Rq.transpose() * (b.xc - b.cq);
    const V dxi_p = xi_pb - xi_pa, dxi_q = xi_qb - xi_qa;

    // mid-step geometry for the library
    const auto sp = rollkin::ellipsoid_at_normal(sc.Ap, m.Rp, m.n);
    const auto sq = rollkin::ellipsoid_at_normal(sc.Aq, m.Rq, V(-m.n));
    if (!sp.ok() || !sq.ok()) {
      e.ok = false;
      return e;
    }
    e.K_point_mismatch = std::max({e.K_point_mismatch, (m.cp + sp.value().point - m.xc).norm(),
                                   (m.cq + sq.value().point - m.xc).norm()});
    Mt Kp = sp.value().K, Kq = sq.value().K;
    if (mode == KMode::flipped) {
      Kp = -Kp;
      Kq = -Kq;
    } else if (mode == KMode::swapped) {
      std::swap(Kp, Kq);
    }
    const auto cc = rollkin::make_contact(m.cp, m.cq, m.xc, m.n, Kp, Kq);
    if (!cc.ok()) {
      e.ok = false;
      return e;
    }
    const auto& c = cc.value();
    // increments: translations of the centres, rotation increments log(R_{k+1} R_kᵀ)
    const auto mm = rollkin::make_motion(V(b.cp - a.cp), V(b.cq - a.cq),
                                         rotation_log<D>(Mt(b.Rp * a.Rp.transpose())),
                                         rotation_log<D>(Mt(b.Rq * a.Rq.transpose())));
    if (!mm.ok()) {
      e.ok = false;
      return e;
    }
    const auto& mo = mm.value();
    const auto tr = rollkin::contact_travel(c, mo);
    const auto u3 = rollkin::rolling_type3(c, mo);
    if (!tr.ok() || !u3.ok()) e.ok = false;
    const V Fp = m.Rp.transpose() * tr.value_or_fallback().dr_p;
    const V Fq = m.Rq.transpose() * tr.value_or_fallback().dr_q;
    e.travel_p += (dxi_p - Fp).norm();
    e.travel_q += (dxi_q - Fq).norm();
    e.type3_p += (dxi_p - m.Rp.transpose() * u3.value_or_fallback()).norm();
    e.type3_q += (dxi_q - m.Rq.transpose() * u3.value_or_fallback()).norm();
    sum_p += Fp;
    sum_q += Fq;
    e.path_p = std::max(e.path_p, (xi_pb - xi_p0 - sum_p).norm());
    e.path_q = std::max(e.path_q, (xi_qb - xi_q0 - sum_q).norm());

    // relative displacement of the two material points that are at the contact at mid-step
    const V xi_pm = m.Rp.transpose() * (m.xc - m.cp), xi_qm = m.Rq.transpose() * (m.xc - m.cq);
    const V dvp = (b.cp + b.Rp * xi_pm) - (a.cp + a.Rp * xi_pm);
    const V dvq = (b.cq + b.Rq * xi_qm) - (a.cq + a.Rq * xi_qm);
    const Mt P = c.projector();
    const V slide = rollkin::tangential_deformation(c, mo);
    e.slip += (slide - P * (dvq - dvp)).norm();
    e.slip_travel += (slide - P * (m.Rp * dxi_p - m.Rq * dxi_q)).norm();
    e.type3_mean += (u3.value_or_fallback() - P * (m.Rp * dxi_p + m.Rq * dxi_q) / 2).norm();
    // the same step with the labels exchanged: "p" is now q, its travel must be Δξ^q
    const auto trs = rollkin::contact_travel(rollkin::swapped(c), rollkin::swapped(mo));
    if (!trs.ok()) e.ok = false;
    e.relabelled += (dxi_q - m.Rq.transpose() * trs.value_or_fallback().dr_p).norm() +
                    (dxi_p - m.Rp.transpose() * trs.value_or_fallback().dr_q).norm();
    e.slip_len_true += (P * (dvq - dvp)).norm();
    e.slip_len += slide.norm();
    e.len_p_true += dxi_p.norm();
    e.len_q_true += dxi_q.norm();
    e.len_p += Fp.norm();
    e.len_q += Fq.norm();
    e.len_type3 += u3.value_or_fallback().norm();
    e.normal_def += std::abs(rollkin::normal_deformation(c, mo));
  }
  return e;
}

// ---- the scenarios ---------------------------------------------------------------------------

template <int D>
Scenario<D> make_scenario(bool rolling);

template <>
Scenario<2> make_scenario<2>(bool rolling) {
  Scenario<2> sc;
  sc.Ap = Vec<double, 2>(1.0, 0.6);
  sc.Aq = Vec<double, 2>(0.75, 0.45);
  sc.cp.c0 = Vec<double, 2>(0.3, -0.2);
  sc.cp.v = Vec<double, 2>(0.4, 0.25);
  sc.cp.w = Vec<double, 2>(-0.1, 0.15);
  sc.Rp.R0 = rot2(0.4);
  sc.Rp.alpha = rolling ? ScalarPath{0.0, 0.5, 0.2, 0.0} : ScalarPath{0.0, -0.4, 0.2, 0.0};
  sc.Rq.R0 = rot2(-1.1);
  sc.Rq.alpha = rolling ? ScalarPath{0.0, -1.3, 0.3, 0.2} : ScalarPath{0.0, 1.1, -0.4, 0.0};
  sc.n0 = Vec<double, 2>(std::cos(0.7), std::sin(0.7));
  sc.rolling = rolling;
  if (!rolling) {
    // u(0) must point from c_p to c_q of the initial contact
    const Vec<double, 2> xc = sc.cp.c(0) + sc.Rp.R(0) * support<2>(sc.Ap, sc.Rp.R(0).transpose() * sc.n0);
    const Vec<double, 2> cq = xc - sc.Rq.R(0) * support<2>(sc.Aq, -(sc.Rq.R(0).transpose() * sc.n0));
    const Vec<double, 2> d = (cq - sc.cp.c(0)).normalized();
    sc.u.R0 = rot2(std::atan2(d(1), d(0)));
    sc.u.alpha = ScalarPath{0.0, 0.9, 0.3, 0.0};
  }
  return sc;
}

template <>
Scenario<3> make_scenario<3>(bool rolling) {
  Scenario<3> sc;
  sc.Ap = Vec<double, 3>(1.0, 0.7, 0.5);
  sc.Aq = Vec<double, 3>(0.85, 0.55, 0.4);
  sc.cp.c0 = Vec<double, 3>(0.1, -0.3, 0.2);
  sc.cp.v = Vec<double, 3>(0.3, 0.2, -0.25);
  sc.cp.w = Vec<double, 3>(0.1, -0.1, 0.15);
  sc.Rp.R0 = rot3(0.7, Vec<double, 3>(1, 2, 3));
  sc.Rp.a = Vec<double, 3>(0.3, -0.5, 1.0);
  sc.Rp.b = Vec<double, 3>(1.0, 0.4, 0.2);
  sc.Rp.alpha = ScalarPath{0.0, 0.5, 0.2, 0.0};
  sc.Rp.beta = ScalarPath{0.0, -0.3, 0.0, 0.2};
  sc.Rq.R0 = rot3(-1.2, Vec<double, 3>(-2, 1, 0.5));
  sc.Rq.a = Vec<double, 3>(-0.4, 1.0, 0.3);
  sc.Rq.b = Vec<double, 3>(0.2, 0.1, 1.0);
  if (rolling) {
    sc.Rq.alpha = ScalarPath{0.0, 1.2, -0.3, 0.0};
    sc.Rq.beta = ScalarPath{0.0, 0.5, 0.2, -0.3};
  } else {
    sc.Rq.alpha = ScalarPath{0.0, -0.9, 0.3, 0.0};
    sc.Rq.beta = ScalarPath{0.0, 0.6, 0.0, 0.3};
  }
  sc.n0 = Vec<double, 3>(0.5, 0.6, -0.62).normalized();
  sc.rolling = rolling;
  if (!rolling) {
    const Mat<double, 3> Rp0 = sc.Rp.R(0), Rq0 = sc.Rq.R(0);
    const Vec<double, 3> xc = sc.cp.c(0) + Rp0 * support<3>(sc.Ap, Rp0.transpose() * sc.n0);
    const Vec<double, 3> cq = xc - Rq0 * support<3>(sc.Aq, -(Rq0.transpose() * sc.n0));
    const Vec<double, 3> d = (cq - sc.cp.c(0)).normalized();
    // R0 maps e1 to d
    sc.u.R0 = Eigen::Quaterniond::FromTwoVectors(Vec<double, 3>::UnitX(), d).toRotationMatrix();
    sc.u.a = Vec<double, 3>(0.2, 1.0, -0.3);
    sc.u.b = Vec<double, 3>(1.0, 0.0, 0.5);
    sc.u.alpha = ScalarPath{0.0, 0.8, 0.2, 0.0};
    sc.u.beta = ScalarPath{0.0, -0.4, 0.0, 0.3};
  }
  return sc;
}

constexpr int kN0 = 16;  // steps h = 1/16, 1/32, 1/64

template <int D>
struct Study {
  Errors e[3];     // N = kN0, 2 kN0, 4 kN0
  Errors flipped;  // K -> −K at the finest step
  Errors swapped;  // K^p <-> K^q at the finest step
  bool traj_ok = false;
};

template <int D>
Study<D> run(bool rolling) {
  const Scenario<D> sc = make_scenario<D>(rolling);
  Study<D> st;
  const std::vector<Sample<D>> traj = trajectory<D>(sc, 2 * 4 * kN0, st.traj_ok);
  for (int i = 0; i < 3; ++i) st.e[i] = evaluate<D>(sc, traj, kN0 << i);
  st.flipped = evaluate<D>(sc, traj, 4 * kN0, KMode::flipped);
  st.swapped = evaluate<D>(sc, traj, 4 * kN0, KMode::swapped);
  return st;
}

/// e(h)/e(h/2) ≈ 4 for h, h/2, h/4.
#define FM_CHECK_SECOND_ORDER(member)                         \
  do {                                                        \
    const double r1 = st.e[0].member / st.e[1].member;        \
    const double r2 = st.e[1].member / st.e[2].member;        \
    INFO(#member " = " << st.e[0].member << ", " << st.e[1].member << ", " << st.e[2].member \
                       << "; ratios " << r1 << ", " << r2);   \
    CHECK(r1 > 3.0);                                          \
    CHECK(r1 < 5.0);                                          \
    CHECK(r2 > 3.0);                                          \
    CHECK(r2 < 5.0);                                          \
  } while (false)

template <int D>
void check_with_slip() {
  const Study<D> st = run<D>(false);
  REQUIRE(st.traj_ok);
  for (const Errors& e : st.e) REQUIRE(e.ok);
  const Errors& f = st.e[2];
  INFO("travelled over p " << f.len_p_true << ", over q " << f.len_q_true << ", sliding "
                           << f.slip_len_true << ", mean travel (Type 3) " << f.len_type3);
  // the motion is a genuine mix: travel over both surfaces, rolling, and sliding of the
  // same order (so δr^p and δr^q differ by O(1))
  CHECK(f.len_p_true > 0.3);
  CHECK(f.len_q_true > 0.3);
  CHECK(f.len_type3 > 0.3);
  CHECK(f.slip_len_true > 0.3);
  CHECK(f.K_point_mismatch < 1e-12);

  // contact travel over each surface converges as h^2 and is small
  FM_CHECK_SECOND_ORDER(travel_p);
  FM_CHECK_SECOND_ORDER(travel_q);
  FM_CHECK_SECOND_ORDER(slip);
  FM_CHECK_SECOND_ORDER(slip_travel);
  FM_CHECK_SECOND_ORDER(type3_mean);
  FM_CHECK_SECOND_ORDER(relabelled);
  CHECK(f.type3_mean < 1e-3 * f.len_type3);
  CHECK(f.travel_p < 1e-3 * f.len_p_true);
  CHECK(f.travel_q < 1e-3 * f.len_q_true);
  CHECK(f.path_p < 1e-3 * f.len_p_true);
  CHECK(f.path_q < 1e-3 * f.len_q_true);
  // integrated tangential deformation = relative material displacement (sliding distance)
  CHECK(f.slip < 1e-3 * f.slip_len_true);
  CHECK(std::abs(f.slip_len - f.slip_len_true) < 1e-3 * f.slip_len_true);
  CHECK(std::abs(f.len_p - f.len_p_true) < 1e-3 * f.len_p_true);
  CHECK(std::abs(f.len_q - f.len_q_true) < 1e-3 * f.len_q_true);
  // the bodies stay in contact: the normal deformation of each step is O(h^3)
  CHECK(f.normal_def < 1e-3 * f.slip_len_true);

  // discrimination: the opposite curvature sign, or K^p and K^q exchanged, is O(1) wrong
  REQUIRE(st.flipped.ok);
  REQUIRE(st.swapped.ok);
  INFO("flipped K: travel errors " << st.flipped.travel_p << ", " << st.flipped.travel_q
                                   << "; swapped K: " << st.swapped.travel_p << ", "
                                   << st.swapped.travel_q);
  CHECK(st.flipped.travel_p > 100 * f.travel_p);
  CHECK(st.flipped.travel_q > 100 * f.travel_q);
  CHECK(st.flipped.travel_p + st.flipped.travel_q > 0.1 * (f.len_p_true + f.len_q_true));
  CHECK(st.swapped.travel_p + st.swapped.travel_q > 100 * (f.travel_p + f.travel_q));
}

template <int D>
void check_without_slip() {
  const Study<D> st = run<D>(true);
  REQUIRE(st.traj_ok);
  for (const Errors& e : st.e) REQUIRE(e.ok);
  const Errors& f = st.e[2];
  INFO("travelled over p " << f.len_p_true << ", over q " << f.len_q_true << ", Type 3 "
                           << f.len_type3 << ", sliding " << f.slip_len_true);
  CHECK(f.len_p_true > 0.3);
  CHECK(f.K_point_mismatch < 1e-12);
  // no slip: the step deformation is O(h^3) (sum O(h^2)), tiny against the rolling distance
  CHECK(f.slip_len_true < 1e-3 * f.len_p_true);
  CHECK(f.slip_len < 1e-3 * f.len_p_true);
  CHECK(f.normal_def < 1e-3 * f.len_p_true);
  // both surfaces are traversed by the same distance, = the integrated |Type 3| (theory §3.6)
  CHECK(std::abs(f.len_p_true - f.len_q_true) < 1e-3 * f.len_p_true);
  CHECK(std::abs(f.len_type3 - f.len_p_true) < 1e-3 * f.len_p_true);
  // integrated Type 3 and contact travel match the true material travel on each body, O(h^2)
  FM_CHECK_SECOND_ORDER(type3_p);
  FM_CHECK_SECOND_ORDER(type3_q);
  FM_CHECK_SECOND_ORDER(travel_p);
  FM_CHECK_SECOND_ORDER(travel_q);
  FM_CHECK_SECOND_ORDER(relabelled);
  CHECK(f.type3_p < 1e-3 * f.len_p_true);
  CHECK(f.type3_q < 1e-3 * f.len_q_true);
  CHECK(f.path_p < 1e-3 * f.len_p_true);
  CHECK(f.path_q < 1e-3 * f.len_q_true);
  // discrimination: the opposite curvature sign is O(1) wrong
  REQUIRE(st.flipped.ok);
  INFO("flipped K: Type 3 errors " << st.flipped.type3_p << ", " << st.flipped.type3_q);
  CHECK(st.flipped.type3_p > 100 * f.type3_p);
  CHECK(st.flipped.type3_q > 100 * f.type3_q);
  CHECK(st.flipped.type3_p > 0.5 * f.len_p_true);
}

}  // namespace finite_motion_test
}  // namespace

TEST_CASE("finite motion with slip, two ellipses (2D): contact travel converges as h^2",
          "[finite-motion][theory3.6][theory10][2d]") {
  finite_motion_test::check_with_slip<2>();
}

TEST_CASE("finite motion with slip, two ellipsoids (3D): contact travel converges as h^2",
          "[finite-motion][theory3.6][theory10][3d]") {
  finite_motion_test::check_with_slip<3>();
}

TEST_CASE("pure rolling of two ellipses (2D): integrated Type 3 = travel over each surface",
          "[finite-motion][theory3.6][theory10][2d]") {
  finite_motion_test::check_without_slip<2>();
}

TEST_CASE("pure rolling of two ellipsoids (3D): integrated Type 3 = travel over each surface",
          "[finite-motion][theory3.6][theory10][3d]") {
  finite_motion_test::check_without_slip<3>();
}

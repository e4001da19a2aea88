#pragma once
/// @file testing.hpp
/// @brief The objectivity toolkit, for the test suites of DEM codes: superposed rigid motions,
/// p ↔ q relabelling, reference-point shifts, the worst-case objectivity defect of any measure
/// over seeded random rigid motions, an absolute/relative tolerance helper, the seeded
/// generator `Random` and `flatten` (any measure value as a vector of doubles). Framework
/// neutral; thin adapters in testing/catch2.hpp and testing/gtest.hpp.
///
/// A *measure* is any callable `f(const Contact<S,D>&, const PairMotion<S,D>&)` returning a
/// scalar, an Eigen matrix/vector, or a `Checked<...>` of those (its fallback value is used).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "contact.hpp"
#include "motion.hpp"
#include "rigid.hpp"
#include "status.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace testing {

/// @brief Default relative tolerance for identities of O(1) inputs: 1000 ε (2.2e-13 double,
/// 1.2e-4 float).
template <class Scalar>
double default_tolerance() {
  return 1000.0 * static_cast<double>(Tolerance<Scalar>::epsilon());
}

/// @brief Outcome of a comparison: `ok`, the largest error and what was allowed, and a message.
struct NearResult {
  bool ok = true;
  double max_error = 0;
  double allowed = 0;
  std::string message;
  explicit operator bool() const { return ok; }
};

namespace detail {
/// Eigen objects and expressions (also those whose EigenBase is that of another type, such as
/// VectorBlock, whose base is Block's).
template <class D>
std::true_type is_eigen_impl(const Eigen::EigenBase<D>*);
std::false_type is_eigen_impl(...);
template <class T>
constexpr bool is_eigen_v = decltype(is_eigen_impl(std::declval<const T*>()))::value;

template <class T>
struct is_checked : std::false_type {};
template <class T>
struct is_checked<Checked<T>> : std::true_type {};

/// Max norm that propagates NaN (Eigen's plain maxCoeff() skips a NaN after the first entry).
inline double inf_norm(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>() : 0.0;
}

inline std::string to_string(const Eigen::VectorXd& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v(i);
  os << "]";
  return os.str();
}

}  // namespace detail

/// @brief Seeded, portable uniform numbers in [−1, 1) (splitmix64; no std distributions, whose
/// output differs between standard libraries): the same sequence on every platform. The
/// toolkit's checks draw their superposed motions from it; tests may use it for their own
/// seeded inputs (never seed from time).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  /// The next number, uniform in [−1, 1) (53 random bits).
  double uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
  }
  /// A fixed-size Eigen vector V whose entries are successive `uniform()` numbers.
  template <class V>
  V vector() {
    V v;
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = typename V::Scalar(uniform());
    return v;
  }

 private:
  std::uint64_t state_;
};

/// @brief Any measure value as a vector of doubles: a scalar (1 entry), an Eigen object or
/// expression (its entries in column-major order), or a `Checked` of those (its
/// `value_or_fallback()`). The form in which the toolkit compares measures.
template <class T>
Eigen::VectorXd flatten(const T& x) {
  if constexpr (detail::is_checked<T>::value) {
    return flatten(x.value_or_fallback());
  } else if constexpr (detail::is_eigen_v<T>) {
    const auto e = x.eval();
    Eigen::VectorXd v(e.size());
    Eigen::Index k = 0;
    for (Eigen::Index j = 0; j < e.cols(); ++j)
      for (Eigen::Index i = 0; i < e.rows(); ++i) v(k++) = static_cast<double>(e(i, j));
    return v;
  } else {
    Eigen::VectorXd v(1);
    v(0) = static_cast<double>(x);
    return v;
  }
}

/// @brief Compares two values (scalars or Eigen objects of equal size):
/// `‖a − b‖∞ ≤ max(abs_tol, rel_tol · max(‖a‖∞, ‖b‖∞))` — absolute near zero, relative
/// elsewhere.
template <class A, class B>
NearResult near(const A& a, const B& b, double rel_tol, double abs_tol = 0.0) {
  const Eigen::VectorXd va = flatten(a), vb = flatten(b);
  NearResult r;
  if (va.size() != vb.size()) {
    r.ok = false;
    r.message = "sizes differ: " + std::to_string(va.size()) + " vs " + std::to_string(vb.size());
    return r;
  }
  r.max_error = detail::inf_norm(va - vb);
  if (!std::isfinite(r.max_error)) r.max_error = INFINITY;
  r.allowed = std::max(abs_tol, rel_tol * std::max(detail::inf_norm(va), detail::inf_norm(vb)));
  r.ok = std::isfinite(r.max_error) && r.max_error <= r.allowed;  // NaN/Inf never pass
  std::ostringstream os;
  os.precision(6);
  os << (r.ok ? "near" : "NOT near") << ": max error " << r.max_error << " (allowed "
     << r.allowed << ")\n  a = " << detail::to_string(va) << "\n  b = " << detail::to_string(vb);
  r.message = os.str();
  return r;
}

/// @brief Options of the objectivity and reference-point checks.
struct CheckOptions {
  int trials = 64;                  ///< random superposed motions (plus pure spin about n, pure translation)
  std::uint64_t seed = 20261212;    ///< never from time
  double translation_scale = 0;     ///< size of dw (0: the motion's own ‖m‖∞, or 1 if m = 0)
  double rotation_scale = 0;        ///< size of dΩ (0: translation_scale / ℓ)
  double tolerance = 0;             ///< relative defect allowed by `ok` (0: default_tolerance<S>)
};

/// @brief Worst case found by `objectivity_defect` or `reference_point_defect`.
template <class Scalar, int Dim>
struct DefectReport {
  bool ok = true;                   ///< relative_defect ≤ tolerance
  double max_defect = 0;            ///< max ‖f(changed) − f(original)‖∞
  double relative_defect = 0;       ///< max_defect / max(‖f‖∞, ‖Δm‖∞)
  double tolerance = 0;
  int trials = 0;
  const char* kind = "objective";   ///< what was checked, for the message
  /// Objectivity: the worst superposed motion as `superpose_rigid`'s (dw, dΩ) — dw is the
  /// velocity of the global origin; reference-point check: the shift of p.
  Vec<Scalar, Dim> dw = Vec<Scalar, Dim>::Zero();
  Vec<Scalar, Dim> dw_c = Vec<Scalar, Dim>::Zero();        ///< objectivity: the same motion's translation at x^c
  Rot<Scalar, Dim> dOmega = Rot<Scalar, Dim>::Zero();      ///< objectivity: worst superposed rotation
  Vec<Scalar, Dim> shift_q = Vec<Scalar, Dim>::Zero();     ///< worst shift of q (reference-point check)
  Contact<Scalar, Dim> contact;     ///< the (possibly shifted) contact at the worst case
  PairMotion<Scalar, Dim> motion;   ///< the superposed (or shifted) motion at the worst case
  Eigen::VectorXd before, after;    ///< the measure at the worst case
  std::string message() const {
    std::ostringstream os;
    os.precision(6);
    os << (ok ? "" : "NOT ") << kind << ": relative defect " << relative_defect
       << " (absolute " << max_defect << ", tolerance " << tolerance << ", " << trials
       << " trials)\n  before = " << detail::to_string(before)
       << "\n  after  = " << detail::to_string(after);
    return os.str();
  }
};

/// @brief The change of a measure under one superposed rigid motion (dw, dΩ) (theory §2):
/// `f(c, superpose_rigid(c, m, dw, dΩ)) − f(c, m)`, flattened.
template <class F, class S, int D, class D1, class D2>
Eigen::VectorXd rigid_motion_change(F&& f, const Contact<S, D>& c, const PairMotion<S, D>& m,
                                    const Eigen::MatrixBase<D1>& dw,
                                    const Eigen::MatrixBase<D2>& dOmega) {
  return flatten(f(c, superpose_rigid(c, m, dw, dOmega))) - flatten(f(c, m));
}

/// @brief Worst objectivity defect of a measure over seeded random superposed rigid motions
/// (plus a pure spin about n and a pure translation). The relative defect is the change of
/// the measure over max(‖f‖∞, ‖W[dw_c; dΩ]‖∞), the size of the superposed motion at the
/// contact: an objective measure has a relative defect of rounding size, a non-objective one
/// of order 1, wherever the contact is relative to the origin.
template <class F, class S, int D>
DefectReport<S, D> objectivity_defect(F&& f, const Contact<S, D>& c, const PairMotion<S, D>& m,
                                      const CheckOptions& options = {}) {
  Random rng(options.seed);
  const double mscale = detail::inf_norm(flatten(m.vector()));
  const double ts = options.translation_scale > 0 ? options.translation_scale
                                                  : (mscale > 0 ? mscale : 1.0);
  const double ell = static_cast<double>(c.l().norm());
  const double rs = options.rotation_scale > 0 ? options.rotation_scale : ts / ell;
  DefectReport<S, D> rep;
  rep.tolerance = options.tolerance > 0 ? options.tolerance : default_tolerance<S>();
  const Eigen::VectorXd f0 = flatten(f(c, m));
  const double fscale = detail::inf_norm(f0);
  for (int k = 0; k < options.trials + 2; ++k) {
    // Draw the rigid motion about the contact point (dw_c, dΩ) and apply it as W [dw_c; dΩ]:
    // the same set of superposed motions as superpose_rigid's (dw, dΩ) about the origin, but
    // free of the cancellation of dΩ × x for contacts far from the origin.
    Vec<S, D> dw_c = (rng.template vector<Vec<S, D>>() * S(ts)).eval();
    Rot<S, D> dO = (rng.template vector<Rot<S, D>>() * S(rs)).eval();
    if (k == options.trials) {  // pure spin about the normal
      dw_c.setZero();
      if constexpr (D == 3) dO = (S(rs) * c.n()).eval();
    } else if (k == options.trials + 1) {  // pure translation
      dO.setZero();
    }
    const PairMotion<S, D> w = rigid_pair_motion(c, RigidMotion<S, D>{dw_c, dO});
    const PairMotion<S, D> mm{m.du_p + w.du_p, m.du_q + w.du_q, m.dth_p + w.dth_p,
                              m.dth_q + w.dth_q};
    const Eigen::VectorXd f1 = flatten(f(c, mm));
    const double dm = detail::inf_norm(flatten(w.vector()));
    double defect = detail::inf_norm(f1 - f0);
    if (!std::isfinite(defect)) defect = INFINITY;
    const double rel = defect / std::max({fscale, dm, 1e-300});
    if (k == 0 || rel > rep.relative_defect) {
      rep.relative_defect = rel;
      rep.max_defect = defect;
      rep.dw_c = dw_c;
      rep.dw = (dw_c - rollkin::detail::rot_cross<S, D>(dO, c.x_c())).eval();
      rep.dOmega = dO;
      rep.contact = c;
      rep.motion = mm;
      rep.before = f0;
      rep.after = f1;
    }
  }
  rep.trials = options.trials + 2;
  rep.ok = rep.relative_defect <= rep.tolerance;
  return rep;
}

/// @brief The contact and motion described with other reference points: χ^p moved by s_p and
/// χ^q by s_q (material points of the same bodies): `x^p += s_p`, `du^p += dθ^p × s_p`
/// (likewise q); contact point, normal and curvatures unchanged (theory §2).
template <class S, int D, class D1, class D2>
std::pair<Contact<S, D>, PairMotion<S, D>> shift_reference_points(
    const Contact<S, D>& c, const PairMotion<S, D>& m, const Eigen::MatrixBase<D1>& s_p,
    const Eigen::MatrixBase<D2>& s_q) {
  const Vec<S, D> sp = s_p, sq = s_q;
  const auto cc = make_contact(Vec<S, D>(c.x_p() + sp), Vec<S, D>(c.x_q() + sq), c.x_c(), c.n(),
                               c.K_p(), c.K_q());
  PairMotion<S, D> mm = m;
  mm.du_p += rollkin::detail::rot_cross<S, D>(m.dth_p, sp);
  mm.du_q += rollkin::detail::rot_cross<S, D>(m.dth_q, sq);
  return {cc.value(), mm};
}

/// @brief Worst change of a measure when both reference points are moved at random (by up to
/// ℓ/2 each, seeded). Deformation, relative rotation, Types 1 and 3, twist and the Option C
/// rigid coordinates are reference-point independent; Type 2 and Option B are not (theory §3.7,
/// §5).
template <class F, class S, int D>
DefectReport<S, D> reference_point_defect(F&& f, const Contact<S, D>& c, const PairMotion<S, D>& m,
                                          const CheckOptions& options = {}) {
  Random rng(options.seed);
  const double ell = static_cast<double>(c.l().norm());
  DefectReport<S, D> rep;
  rep.kind = "reference-point independent";
  rep.tolerance = options.tolerance > 0 ? options.tolerance : default_tolerance<S>();
  const Eigen::VectorXd f0 = flatten(f(c, m));
  const double scale = std::max({detail::inf_norm(f0), detail::inf_norm(flatten(m.vector())), 1e-300});
  int done = 0;
  for (int k = 0; k < options.trials; ++k) {
    const Vec<S, D> sp = (rng.template vector<Vec<S, D>>() * S(ell / 2)).eval();
    const Vec<S, D> sq = (rng.template vector<Vec<S, D>>() * S(ell / 2)).eval();
    if (Contact<S, D>::validate(Vec<S, D>(c.x_p() + sp), Vec<S, D>(c.x_q() + sq), c.x_c(), c.n(),
                                c.K_p(), c.K_q()) != Status::ok)
      continue;
    const auto [cc, mm] = shift_reference_points(c, m, sp, sq);
    const Eigen::VectorXd f1 = flatten(f(cc, mm));
    double defect = detail::inf_norm(f1 - f0);
    if (!std::isfinite(defect)) defect = INFINITY;
    ++done;
    if (done == 1 || defect / scale > rep.relative_defect) {
      rep.relative_defect = defect / scale;
      rep.max_defect = defect;
      rep.dw = sp;
      rep.shift_q = sq;
      rep.contact = cc;
      rep.motion = mm;
      rep.before = f0;
      rep.after = f1;
    }
  }
  rep.trials = done;
  rep.ok = rep.relative_defect <= rep.tolerance;
  return rep;
}

/// @brief Checks the p ↔ q behaviour of a measure (theory §7): `f(swapped) = sign · f`, with
/// sign +1 (order-free measures) or −1 (those that change sign).
template <class F, class S, int D>
NearResult relabel_check(F&& f, const Contact<S, D>& c, const PairMotion<S, D>& m, double sign,
                         double rel_tol = default_tolerance<S>()) {
  const Eigen::VectorXd f0 = flatten(f(c, m));
  const Eigen::VectorXd f1 = flatten(f(swapped(c), swapped(m)));
  const double scale = std::max(detail::inf_norm(f0), detail::inf_norm(flatten(m.vector())));
  return near(f1, Eigen::VectorXd(sign * f0), rel_tol, rel_tol * scale);
}

}  // namespace testing
ROLLKIN_END_NAMESPACE

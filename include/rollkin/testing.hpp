#pragma once
/// @file testing.hpp
/// @brief The objectivity toolkit, namespace `rollkin::check`, for the test suites of DEM codes:
/// superposed rigid motions, p ↔ q relabelling, reference-point shifts and the worst-case
/// objectivity defect of any measure over seeded random rigid motions; with testing/compare.hpp
/// (included): an absolute/relative tolerance helper `near`, the seeded generator `Random` and
/// `flatten` (any measure value as a vector of doubles). Framework neutral; thin adapters in testing/catch2.hpp and testing/gtest.hpp
/// (the trajectory checker, testing/trajectory.hpp, has its own: testing/catch2_trajectory.hpp,
/// testing/gtest_trajectory.hpp). The namespace is not `testing`, so that `using namespace
/// rollkin;` next to GoogleTest leaves `testing::` unambiguous.
///
/// A *measure* is any callable `f(const C&, const PairMotion<S,D>&)`, with C a `Contact<S,D>` or
/// a `SphereContact<S,D>` (spheres.hpp), returning a scalar, an Eigen matrix/vector, or a
/// `Checked<...>` of those (its fallback value is used). It is always called with lvalues, so
/// `[](auto& c, auto& m)` and `[](const auto& c, const auto& m)` both work.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "contact.hpp"
#include "testing/compare.hpp"
#include "motion.hpp"
#include "rigid.hpp"
#include "status.hpp"

ROLLKIN_BEGIN_NAMESPACE
template <class Scalar_, int Dim_>
class SphereContact;  // spheres.hpp: the checks take it as well as Contact

namespace check {

namespace detail {
/// The contact of the general path behind a checked contact (a SphereContact's `contact()`).
template <class S, int D>
const Contact<S, D>& general_contact(const Contact<S, D>& c) { return c; }
template <class S, int D>
Contact<S, D> general_contact(const SphereContact<S, D>& c) { return c.contact(); }

/// The contact relabelled p ↔ q (theory §7), of the same type.
template <class S, int D>
Contact<S, D> swapped_contact(const Contact<S, D>& c) { return swapped(c); }
template <class S, int D>
SphereContact<S, D> swapped_contact(const SphereContact<S, D>& c) {
  return SphereContact<S, D>::unchecked_at(c.x_q(), c.x_p(), c.rho_q(), c.rho_p(), c.x_c());
}
}  // namespace detail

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
  std::uint64_t seed = 0;           ///< the options' seed (the draws are reproducible from it)
  int worst_trial = 0;              ///< which draw was the worst (1-based, in the order drawn)
  const char* kind = "objective";   ///< what was checked, for the message
  /// Objectivity: "random", "pure spin about n" or "pure translation"; reference points: "random".
  const char* worst_draw = "random";
  /// Objectivity: the worst superposed motion as `superpose_rigid`'s (dw, dΩ) — dw is the
  /// velocity of the global origin; reference-point check: the shift of p.
  Vec<Scalar, Dim> dw = Vec<Scalar, Dim>::Zero();
  Vec<Scalar, Dim> dw_c = Vec<Scalar, Dim>::Zero();        ///< objectivity: the same motion's translation at x^c
  Rot<Scalar, Dim> dOmega = Rot<Scalar, Dim>::Zero();      ///< objectivity: worst superposed rotation
  Vec<Scalar, Dim> shift_q = Vec<Scalar, Dim>::Zero();     ///< worst shift of q (reference-point check)
  /// The (possibly shifted) contact at the worst case, on the general path (for a
  /// `SphereContact`: its `contact()`).
  Contact<Scalar, Dim> contact;
  PairMotion<Scalar, Dim> motion;   ///< the superposed (or shifted) motion at the worst case
  Eigen::VectorXd before, after;    ///< the measure at the worst case
  explicit operator bool() const { return ok; }
  /// The verdict, the defect, the worst draw (seed, trial, the rigid motion: rotation, its spin
  /// about n, translation; or the shifts) and the measure before and after it.
  std::string message() const {
    std::ostringstream os;
    os.precision(6);
    const bool objectivity = std::string(kind) == "objective";
    os << (ok ? "" : "NOT ") << kind << ": relative defect " << relative_defect << " (absolute "
       << max_defect << ", tolerance " << tolerance << ", " << trials << " trials, seed " << seed << ")";
    if (objectivity) {
      os << "\n  worst superposed rigid motion: trial " << worst_trial << " (" << worst_draw
         << "): rotation dOmega = " << detail::to_string(flatten(dOmega), 6);
      if constexpr (Dim == 3)
        os << " (spin about n " << static_cast<double>(dOmega.dot(contact.n())) << ")";
      os << ", translation dw_c = " << detail::to_string(flatten(dw_c), 6)
         << " at x^c (dw = " << detail::to_string(flatten(dw), 6) << " at the origin)";
    } else {
      os << "\n  worst shift of the reference points: trial " << worst_trial
         << ": s_p = " << detail::to_string(flatten(dw), 6)
         << ", s_q = " << detail::to_string(flatten(shift_q), 6);
    }
    os << "\n  before = " << detail::to_string(before) << "\n  after  = " << detail::to_string(after);
    return os.str();
  }
  /// Prints `message()` (Catch2 shows it as the expansion of a failed `ROLLKIN_CHECK_*`).
  friend std::ostream& operator<<(std::ostream& os, const DefectReport& r) { return os << r.message(); }
};

/// @brief The change of a measure under one superposed rigid motion (dw, dΩ) (theory §2):
/// `f(c, superpose_rigid(c, m, dw, dΩ)) − f(c, m)`, flattened (c: a Contact or a SphereContact).
template <class F, class C, class S, int D, class E1, class E2>
Eigen::VectorXd rigid_motion_change(F&& f, const C& c, const PairMotion<S, D>& m,
                                    const Eigen::MatrixBase<E1>& dw,
                                    const Eigen::MatrixBase<E2>& dOmega) {
  const PairMotion<S, D> mm = superpose_rigid(detail::general_contact(c), m, dw, dOmega);
  return flatten(f(c, mm)) - flatten(f(c, m));
}

namespace detail {
template <class F, class C, class S, int D>
DefectReport<S, D> objectivity_defect(F& f, const C& c, const Contact<S, D>& cg,
                                      const PairMotion<S, D>& m, const CheckOptions& options) {
  Random rng(options.seed);
  const double mscale = inf_norm(flatten(m.vector()));
  const double ts = options.translation_scale > 0 ? options.translation_scale
                                                  : (mscale > 0 ? mscale : 1.0);
  const double ell = static_cast<double>(cg.l().norm());
  const double rs = options.rotation_scale > 0 ? options.rotation_scale : ts / ell;
  DefectReport<S, D> rep;
  rep.seed = options.seed;
  rep.tolerance = options.tolerance > 0 ? options.tolerance : default_tolerance<S>();
  const Eigen::VectorXd f0 = flatten(f(c, m));
  const double fscale = inf_norm(f0);
  for (int k = 0; k < options.trials + 2; ++k) {
    // Draw the rigid motion about the contact point (dw_c, dΩ) and apply it as W [dw_c; dΩ]:
    // the same set of superposed motions as superpose_rigid's (dw, dΩ) about the origin, but
    // free of the cancellation of dΩ × x for contacts far from the origin.
    Vec<S, D> dw_c = (rng.template vector<Vec<S, D>>() * S(ts)).eval();
    Rot<S, D> dO = (rng.template vector<Rot<S, D>>() * S(rs)).eval();
    const char* draw = "random";
    if (k == options.trials) {  // pure spin about the normal
      dw_c.setZero();
      if constexpr (D == 3) dO = (S(rs) * cg.n()).eval();
      draw = D == 3 ? "pure spin about n" : "pure rotation";
    } else if (k == options.trials + 1) {  // pure translation
      dO.setZero();
      draw = "pure translation";
    }
    const PairMotion<S, D> w = rigid_pair_motion(cg, RigidMotion<S, D>{dw_c, dO});
    const PairMotion<S, D> mm{m.du_p + w.du_p, m.du_q + w.du_q, m.dth_p + w.dth_p,
                              m.dth_q + w.dth_q};
    const Eigen::VectorXd f1 = flatten(f(c, mm));
    const double dm = inf_norm(flatten(w.vector()));
    double defect = inf_norm(f1 - f0);
    if (!std::isfinite(defect)) defect = INFINITY;
    const double rel = defect / std::max({fscale, dm, 1e-300});
    if (k == 0 || rel > rep.relative_defect) {
      rep.relative_defect = rel;
      rep.max_defect = defect;
      rep.worst_trial = k + 1;
      rep.worst_draw = draw;
      rep.dw_c = dw_c;
      rep.dw = (dw_c - rollkin::detail::rot_cross<S, D>(dO, cg.x_c())).eval();
      rep.dOmega = dO;
      rep.contact = cg;
      rep.motion = mm;
      rep.before = f0;
      rep.after = f1;
    }
  }
  rep.trials = options.trials + 2;
  rep.ok = rep.relative_defect <= rep.tolerance;
  return rep;
}
}  // namespace detail

/// @brief Worst objectivity defect of a measure over seeded random superposed rigid motions
/// (plus a pure spin about n and a pure translation). The relative defect is the change of
/// the measure over max(‖f‖∞, ‖W[dw_c; dΩ]‖∞), the size of the superposed motion at the
/// contact: an objective measure has a relative defect of rounding size, a non-objective one
/// of order 1, wherever the contact is relative to the origin.
template <class F, class S, int D>
DefectReport<S, D> objectivity_defect(F&& f, const Contact<S, D>& c, const PairMotion<S, D>& m,
                                      const CheckOptions& options = {}) {
  return detail::objectivity_defect(f, c, c, m, options);
}
/// @brief As above, for a measure on a `SphereContact` (spheres.hpp): `f` is called with the
/// sphere contact; the superposed motions are those of its `contact()`.
template <class F, class S, int D>
DefectReport<S, D> objectivity_defect(F&& f, const SphereContact<S, D>& c, const PairMotion<S, D>& m,
                                      const CheckOptions& options = {}) {
  return detail::objectivity_defect(f, c, c.contact(), m, options);
}

/// @brief The contact and motion described with other reference points: χ^p moved by s_p and
/// χ^q by s_q (material points of the same bodies): `x^p += s_p`, `du^p += dθ^p × s_p`
/// (likewise q); contact point, normal and curvatures unchanged (theory §2).
template <class S, int D, class E1, class E2>
std::pair<Contact<S, D>, PairMotion<S, D>> shift_reference_points(
    const Contact<S, D>& c, const PairMotion<S, D>& m, const Eigen::MatrixBase<E1>& s_p,
    const Eigen::MatrixBase<E2>& s_q) {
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
  rep.seed = options.seed;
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
      rep.worst_trial = k + 1;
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
/// @brief Not for a `SphereContact`: its reference points are the centres by construction, so a
/// measure on it cannot be evaluated with other ones. Check the same measure written on
/// `Contact` (a SphereContact's `contact()` is that contact), as rollkin's sphere measures are.
template <class F, class S, int D>
DefectReport<S, D> reference_point_defect(F&& f, const SphereContact<S, D>& c, const PairMotion<S, D>& m,
                                          const CheckOptions& options = {}) = delete;

/// @brief Checks the p ↔ q behaviour of a measure (theory §7): `f(swapped) = sign · f`, with
/// sign +1 (order-free measures) or −1 (those that change sign). `c` is a `Contact` or a
/// `SphereContact` (relabelled as the same type: centres, radii and x^c exchanged).
template <class F, class C, class S, int D>
NearResult relabel_check(F&& f, const C& c, const PairMotion<S, D>& m, double sign,
                         double rel_tol = default_tolerance<S>()) {
  static_assert(std::is_same_v<C, Contact<S, D>> || std::is_same_v<C, SphereContact<S, D>>,
                "rollkin::check::relabel_check: c must be a Contact or a SphereContact of the motion's Scalar and Dim");
  const Eigen::VectorXd f0 = flatten(f(c, m));
  const C cs = detail::swapped_contact(c);  // lvalues: f may take `auto&`
  const PairMotion<S, D> ms = swapped(m);
  const Eigen::VectorXd f1 = flatten(f(cs, ms));
  const double scale = std::max(detail::inf_norm(f0), detail::inf_norm(flatten(m.vector())));
  return near(f1, Eigen::VectorXd(sign * f0), rel_tol, rel_tol * scale);
}

}  // namespace check
ROLLKIN_END_NAMESPACE

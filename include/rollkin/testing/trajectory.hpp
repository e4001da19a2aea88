#pragma once
/// @file testing/trajectory.hpp
/// @brief Objectivity over time: the trajectory checker for incremental contact laws
/// (docs/unit-checking-details.md, "Incremental laws in full"; objectivity-audit.md). Framework neutral;
/// Catch2 and GoogleTest adapters in testing/catch2_trajectory.hpp and
/// testing/gtest_trajectory.hpp; the trajectories and observers it drives the model along in
/// testing/contact_trajectories.hpp.
///
/// The instantaneous toolkit (testing.hpp) checks a measure f(contact, motion). A contact law
/// that stores a history (a tangential, rolling or twisting spring) is objective only if its
/// *update* is: the stored vector must turn with the contact. This checker drives a user's
/// model along seeded, exactly known contact trajectories (two spheres, a sphere on a plane,
/// two ellipsoids; sliding, rolling, twisting, mixed), once as seen by a first observer and
/// once as seen by a second one who superposes a time-varying rigid motion Q(t), c(t) (rotation
/// rates `observer_rate` times the contact's own, spin about n included). It compares the
/// second observer's forces and torques, turned back by Q(t)ᵀ, with the first's, at every step,
/// for a sequence of halved time steps over the same physical trajectory, and reports the worst
/// defect and where it occurred, how it grows with the number of steps and its order as dt → 0:
/// an exactly objective update shows rounding, an objective-in-the-limit one converges at its
/// order, a non-objective one stays O(1).
///
/// **The model** is any copyable type with
/// ```cpp
/// using Scalar = double;                 // the scalar of the contacts and motions it takes
/// static constexpr int Dim = 3;          // 2 or 3
/// struct State { ... };                  // its history
/// State start(const rollkin::Contact<Scalar, Dim>& c) const;         // at first contact
/// rollkin::check::ContactResponse<Scalar, Dim> step(State& s,     // one step: update s and
///     const rollkin::Contact<Scalar, Dim>& c,                        // return the force on q
///     const rollkin::PairMotion<Scalar, Dim>& dm, Scalar dt) const;  // and the torques
/// ```
/// `c` is the contact at the end of the step and `dm` the increment over it (translations
/// `x_{k+1} − x_k` of the reference points, rotations by the log map, theory §10), as a DEM code
/// has them after its position update. Keep whatever else the law needs (the previous normal,
/// lever arms, ...) in the State, as LAMMPS and the example driver do.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../contact.hpp"
#include "../motion.hpp"
#include "../testing.hpp"
#include "contact_trajectories.hpp"

ROLLKIN_BEGIN_NAMESPACE
namespace check {

/// @brief What a contact model returns for one step: the force on q (from p) and the torques on
/// p and q about their reference points (2D: scalars about e3).
template <class Scalar, int Dim>
struct ContactResponse {
  Vec<Scalar, Dim> force = Vec<Scalar, Dim>::Zero();
  Rot<Scalar, Dim> torque_p = Rot<Scalar, Dim>::Zero();
  Rot<Scalar, Dim> torque_q = Rot<Scalar, Dim>::Zero();
};

/// @brief The verdict of a trajectory check.
enum class ObjectivityVerdict {
  exact,            ///< defect of rounding size at every time step
  in_the_limit,     ///< the defect converges to zero as dt → 0 (at the reported order)
  not_objective,    ///< the defect does not converge: O(1) for any dt
};
inline const char* name(ObjectivityVerdict v) {
  switch (v) {
    case ObjectivityVerdict::exact: return "exactly objective";
    case ObjectivityVerdict::in_the_limit: return "objective in the limit";
    case ObjectivityVerdict::not_objective: return "NOT objective";
  }
  return "?";
}

/// @brief Options of the trajectory checker.
struct TrajectoryOptions {
  int steps = 100;             ///< steps over the trajectory at the coarsest time step
  int halvings = 3;            ///< the time step is halved this many times (≥ 3 fits an order)
  double observer_rate = 3;    ///< the observer's rotation rate / the contact's own (seeded)
  std::uint64_t seed = 20261212;  ///< trajectories and observers (never from time)
  double tolerance = 0;        ///< "exact" threshold on the relative defect (0: 1e6 ε of Scalar)
  double min_order = 0.5;      ///< "in the limit" needs a fitted order at least this
  bool require_exact = false;  ///< `ok` needs `exact` (else `in_the_limit` is enough)
  /// Which built-in trajectories (all, by default; twisting is skipped in 2D).
  std::vector<TrajectoryShape> shapes = {TrajectoryShape::spheres, TrajectoryShape::sphere_on_plane,
                                         TrajectoryShape::ellipsoids};
  std::vector<TrajectoryMotion> motions = {TrajectoryMotion::sliding, TrajectoryMotion::rolling,
                                           TrajectoryMotion::twisting, TrajectoryMotion::mixed};
};

/// @brief The outcome on one trajectory.
struct TrajectoryResult {
  std::string trajectory;           ///< e.g. "spheres, sliding"
  std::vector<double> dt;           ///< the time steps, coarsest first
  std::vector<double> defect;       ///< max relative defect over the trajectory, per time step
  /// Least-squares slope of log defect against log dt (rounding noise when `exact`: not reported
  /// by `message()` then).
  double order = 0;
  ObjectivityVerdict verdict = ObjectivityVerdict::exact;
  // where the worst defect occurred, at the coarsest time step
  int worst_step = 0;               ///< step index (1 = first step)
  double worst_time = 0;
  std::string worst_output;         ///< "force", "torque_p" or "torque_q"
  /// Growth at the coarsest time step: the running maximum of the relative defect after
  /// `growth_steps[i]` steps (N/16, N/8, N/4, N/2, N) and its fitted power of the step count.
  std::vector<int> growth_steps;
  std::vector<double> growth;
  double growth_exponent = 0;
  std::vector<double> per_step;     ///< relative defect after each step (coarsest time step)
  double scale = 0;                 ///< the force scale F the defects are relative to (coarsest dt)
};

/// @brief The outcome over all trajectories (`trajectory_check`).
struct TrajectoryReport {
  bool ok = true;
  ObjectivityVerdict verdict = ObjectivityVerdict::exact;  ///< the worst over the trajectories
  double worst_defect = 0;          ///< the largest relative defect (coarsest time step)
  double order = 0;                 ///< the smallest fitted order over the non-exact trajectories (0 if none)
  double tolerance = 0;
  std::vector<TrajectoryResult> results;
  /// The result with the largest defect at the coarsest time step.
  const TrajectoryResult& worst() const {
    std::size_t k = 0;
    for (std::size_t i = 1; i < results.size(); ++i)
      if (results[i].defect.front() > results[k].defect.front()) k = i;
    return results.at(k);
  }
  explicit operator bool() const { return ok; }
  /// The verdict and, per trajectory, the defect at every dt; where it is above rounding (the
  /// verdict is not `exact`) also its fitted order in dt and its growth over the coarsest run
  /// (the running maximum after N/16 and after N steps, and their ratio). An exact trajectory
  /// has no order to report: its defects are rounding.
  std::string message() const {
    std::ostringstream os;
    os.precision(3);
    os << name(verdict) << " over time: worst relative defect " << worst_defect;
    if (verdict == ObjectivityVerdict::exact)
      os << ", at rounding on every trajectory and time step";
    else
      os << ", lowest order in dt " << order;
    os << " (" << (ok ? "ok" : "FAILED") << ", tolerance " << tolerance << ")";
    for (const auto& r : results) {
      os << "\n  " << r.trajectory << ": " << name(r.verdict) << ", defect";
      for (std::size_t i = 0; i < r.defect.size(); ++i) os << (i ? " | " : " ") << r.defect[i];
      os << " at dt";
      for (std::size_t i = 0; i < r.dt.size(); ++i) os << (i ? " | " : " ") << r.dt[i];
      if (r.verdict == ObjectivityVerdict::exact) {
        os << "; at rounding (no order)";
        continue;
      }
      os << "; order " << r.order << "; worst at step " << r.worst_step << " (t = " << r.worst_time
         << ", " << r.worst_output << ")";
      if (r.growth.size() >= 2 && r.growth.front() > 0)
        os << "; growth " << r.growth.front() << " after " << r.growth_steps.front() << " steps to "
           << r.growth.back() << " after " << r.growth_steps.back() << " (x"
           << r.growth.back() / r.growth.front() << ", exponent " << r.growth_exponent << ")";
    }
    return os.str();
  }
  /// Prints `message()` (Catch2 shows it as the expansion of a failed
  /// `ROLLKIN_CHECK_OBJECTIVE_OVER_TIME`).
  friend std::ostream& operator<<(std::ostream& os, const TrajectoryReport& r) { return os << r.message(); }
};

/// @brief The default "exact" threshold of the trajectory checker: 1e6 ε (2.2e-10 in double;
/// in float, 0.12: only O(1) failures can be told apart).
template <class Scalar>
double default_trajectory_tolerance() {
  return 1e6 * static_cast<double>(Tolerance<Scalar>::epsilon());
}

namespace detail {
inline double fit_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2) return 0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0;
}
template <class S, int D>
Rot<S, D> rotate_back(const Mat<double, D>& R, const Rot<S, D>& t) {
  if constexpr (D == 2) {
    (void)R;
    return t;
  } else {
    return (R.transpose().template cast<S>() * t).eval();
  }
}
}  // namespace detail

namespace detail {
inline void classify(TrajectoryResult& res, double tol, double min_order) {
  const double mx = *std::max_element(res.defect.begin(), res.defect.end());
  if (mx <= tol)
    res.verdict = ObjectivityVerdict::exact;
  else if (res.order >= min_order && res.defect.back() < res.defect.front())
    res.verdict = ObjectivityVerdict::in_the_limit;
  else
    res.verdict = ObjectivityVerdict::not_objective;
}
/// Measures a result against a larger force scale (the defects are relative to res.scale).
inline void rescale(TrajectoryResult& res, double scale) {
  if (!(scale > res.scale)) return;
  const double f = res.scale / scale;
  for (std::vector<double>* v : {&res.defect, &res.growth, &res.per_step})
    for (double& x : *v) x *= f;
  res.scale = scale;
}
}  // namespace detail

/// @brief Runs `model` over one trajectory (any callable `t ↦ ContactSample<Dim>` on
/// [0, duration]) as seen by the first observer and by the second (`observer`: any callable
/// `t ↦ Placement<Dim>`), for `steps`, 2 `steps`, … 2^halvings `steps` steps, and compares the
/// forces and torques. The relative defect of a step is the largest of `‖Q_kᵀ f'_k − f_k‖∞ / F`,
/// `‖Q_kᵀ τ^p'_k − τ^p_k‖∞ / (ℓ₀ F)` and the same for τ^q, with one scale for the run,
/// `F = max_j max(‖f_j‖∞, ‖τ^p_j‖∞/ℓ₀, ‖τ^q_j‖∞/ℓ₀)` (first observer at the coarsest time
/// step, used for every time step; ℓ₀ the initial branch length), so that an output that vanishes in exact arithmetic is not measured against its own
/// rounding.
template <class Model, class Trajectory, class Observer>
TrajectoryResult trajectory_defect(const Model& model, const Trajectory& trajectory,
                                   const Observer& observer, double duration,
                                   const TrajectoryOptions& options = {}, std::string label = "custom") {
  using S = typename Model::Scalar;
  constexpr int D = Model::Dim;
  TrajectoryResult res;
  res.trajectory = std::move(label);
  const double tol = options.tolerance > 0 ? options.tolerance : default_trajectory_tolerance<S>();
  if (options.steps < 1 || options.halvings < 0)
    throw std::invalid_argument("rollkin::check: steps must be >= 1 and halvings >= 0");
  const double ell0 = (trajectory(0.0).q.x - trajectory(0.0).p.x).norm();
  std::vector<double> logdt, logdef;
  for (int level = 0; level <= options.halvings; ++level) {
    const int n = options.steps << level;
    const double dt = duration / n;
    Model m1 = model, m2 = model;
    ContactSample<D> a1 = trajectory(0.0);
    ContactSample<D> a2 = observed<D>(observer(0.0), a1);
    auto s1 = m1.start(sample_contact<S, D>(a1));
    auto s2 = m2.start(sample_contact<S, D>(a2));
    std::vector<ContactResponse<S, D>> r1(static_cast<std::size_t>(n)), r2(static_cast<std::size_t>(n));
    std::vector<Mat<double, D>> Q(static_cast<std::size_t>(n));
    for (int k = 1; k <= n; ++k) {
      const double t = k * dt;
      const ContactSample<D> b1 = trajectory(t);
      const Placement<D> o = observer(t);
      const ContactSample<D> b2 = observed<D>(o, b1);
      const auto i = static_cast<std::size_t>(k - 1);
      r1[i] = m1.step(s1, sample_contact<S, D>(b1), sample_motion<S, D>(a1, b1), S(dt));
      r2[i] = m2.step(s2, sample_contact<S, D>(b2), sample_motion<S, D>(a2, b2), S(dt));
      Q[i] = o.R;
      a1 = b1;
      a2 = b2;
    }
    // one scale, in force units, for the three outputs: max_j max(‖f_j‖, ‖τ^p_j‖/ℓ₀, ‖τ^q_j‖/ℓ₀)
    double fscale = 0;
    for (const auto& r : r1)
      fscale = std::max({fscale, check::detail::inf_norm(check::flatten(r.force)),
                         check::detail::inf_norm(check::flatten(r.torque_p)) / ell0,
                         check::detail::inf_norm(check::flatten(r.torque_q)) / ell0});
    if (!(fscale > 0)) fscale = 1.0;
    // the same scale at every time step (the coarsest one's), so that the defects of the
    // halved steps are comparable
    if (level == 0) res.scale = fscale;
    fscale = res.scale;
    const double tpscale = ell0 * fscale, tqscale = ell0 * fscale;
    double worst = 0, running = 0;
    if (level == 0) {
      res.per_step.assign(static_cast<std::size_t>(n), 0.0);
      res.growth.clear();
      res.growth_steps.clear();
    }
    for (int k = 1; k <= n; ++k) {
      const auto i = static_cast<std::size_t>(k - 1);
      const Vec<S, D> fb = (Q[i].transpose().template cast<S>() * r2[i].force).eval();
      const double ef = check::detail::inf_norm(check::flatten(Vec<S, D>(fb - r1[i].force))) / fscale;
      const double ep = check::detail::inf_norm(check::flatten(
                            Rot<S, D>(detail::rotate_back<S, D>(Q[i], r2[i].torque_p) - r1[i].torque_p))) /
                        tpscale;
      const double eq = check::detail::inf_norm(check::flatten(
                            Rot<S, D>(detail::rotate_back<S, D>(Q[i], r2[i].torque_q) - r1[i].torque_q))) /
                        tqscale;
      double e = std::max({ef, ep, eq});
      if (!std::isfinite(e)) e = std::numeric_limits<double>::infinity();
      if (level == 0) {
        res.per_step[i] = e;
        if (e > worst || k == 1) {
          res.worst_step = k;
          res.worst_time = k * dt;
          res.worst_output = e == ef ? "force" : (e == ep ? "torque_p" : "torque_q");
        }
        running = std::max(running, e);
        for (int div : {16, 8, 4, 2, 1})
          if (k == std::max(1, n / div) && (res.growth_steps.empty() || res.growth_steps.back() != k)) {
            res.growth_steps.push_back(k);
            res.growth.push_back(running);
          }
      }
      worst = std::max(worst, e);
    }
    res.dt.push_back(dt);
    res.defect.push_back(worst);
    logdt.push_back(std::log(dt));
    logdef.push_back(std::log(std::max(worst, 1e-300)));
  }
  res.order = detail::fit_slope(logdt, logdef);
  {
    std::vector<double> lk, lg;
    for (std::size_t i = 0; i < res.growth.size(); ++i)
      if (res.growth[i] > 0) {
        lk.push_back(std::log(static_cast<double>(res.growth_steps[i])));
        lg.push_back(std::log(res.growth[i]));
      }
    res.growth_exponent = detail::fit_slope(lk, lg);
  }
  detail::classify(res, tol, options.min_order);
  return res;
}

/// @brief The trajectory check of a contact model over the built-in trajectories (every shape
/// × motion of `options`; 3D twisting only) with seeded observers (see the file comment). The
/// defects of every trajectory are measured against one scale, the largest force scale F of
/// `trajectory_defect` over all the trajectories (so that a response that vanishes in exact
/// arithmetic, such as a tangential spring on a pure twist, is not compared with its own
/// rounding). The report's `ok` is true when every trajectory is `exact` (`require_exact`) or at least
/// `in_the_limit`.
template <class Model>
TrajectoryReport trajectory_check(const Model& model, const TrajectoryOptions& options = {}) {
  using S = typename Model::Scalar;
  constexpr int D = Model::Dim;
  TrajectoryReport rep;
  rep.tolerance = options.tolerance > 0 ? options.tolerance : default_trajectory_tolerance<S>();
  rep.order = std::numeric_limits<double>::infinity();
  std::uint64_t k = 0;
  for (TrajectoryShape sh : options.shapes)
    for (TrajectoryMotion mo : options.motions) {
      if (D == 2 && mo == TrajectoryMotion::twisting) continue;
      ++k;
      const ContactTrajectory<D> traj(sh, mo, options.seed + 7919 * k);
      const ContactSample<D> s0 = traj(0.0);
      // the contact's own rotation rate: the fastest turn of n or of either body, sampled
      double own = 0;
      const int probes = 64;
      for (int j = 0; j < probes; ++j) {
        const double h = traj.duration() / probes;
        const ContactSample<D> a = traj(j * h), b = traj((j + 1) * h);
        const double nturn = std::acos(std::clamp(a.n.dot(b.n), -1.0, 1.0));
        const double rp = check::detail::inf_norm(check::flatten(detail::rotation_step<D>(a.p.R, b.p.R)));
        const double rq = check::detail::inf_norm(check::flatten(detail::rotation_step<D>(a.q.R, b.q.R)));
        own = std::max({own, nturn / h, rp / h, rq / h});
      }
      own = std::max(own, 1.0 / traj.duration());  // sliding on a resting plane turns nothing
      const double ell = (s0.q.x - s0.p.x).norm();
      const ObserverMotion<D> obs(options.observer_rate * own, s0.n, ell, options.seed + 104729 * k);
      rep.results.push_back(trajectory_defect(model, traj, obs, traj.duration(), options, traj.name()));
    }
  if (rep.results.empty()) throw std::invalid_argument("rollkin::check::trajectory_check: no trajectory");
  // One scale for the whole check: every trajectory's defect is measured against the model's
  // largest response F over all of them (the trajectories share duration and rates), so that a
  // response that vanishes in exact arithmetic on one trajectory (a tangential spring while the
  // bodies roll without slip or only twist) is not compared with its own rounding.
  double big = 0;
  for (const auto& r : rep.results) big = std::max(big, r.scale);
  for (auto& r : rep.results) {
    detail::rescale(r, big);
    detail::classify(r, rep.tolerance, options.min_order);
  }
  for (const auto& r : rep.results) {
    rep.worst_defect = std::max(rep.worst_defect, r.defect.front());
    if (r.verdict != ObjectivityVerdict::exact) rep.order = std::min(rep.order, r.order);
    if (static_cast<int>(r.verdict) > static_cast<int>(rep.verdict)) rep.verdict = r.verdict;
  }
  if (!std::isfinite(rep.order)) rep.order = 0;  // every trajectory exact: no order to fit
  rep.ok = options.require_exact ? rep.verdict == ObjectivityVerdict::exact
                                 : rep.verdict != ObjectivityVerdict::not_objective;
  return rep;
}

}  // namespace check
ROLLKIN_END_NAMESPACE

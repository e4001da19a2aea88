// bench/kernels.hpp — per-contact kernels of rollkin over a DEM-like batch, against a hand-written LAMMPS-style
// kinematics kernel on the same arrays (the baseline; quote rollkin times as ratios to it).
//
// Workload (seeded, identical in every run and for every kernel): 4096 sphere (3D)
// or disk (2D) contacts between 8192 particles, radii uniform in [0.245, 0.675] (the diameter
// range of docs/performance.md's LAMMPS reference packing), overlaps up to 1 % of the smaller
// radius, random velocities and spins in [-1, 1]. The data lives in raw scalar arrays as in a DEM
// code: particle arrays x, v, omega, radius (particle labels shuffled, so the gathers are not
// sequential), a contact list (i, j) with per-contact normal n and contact point x_c (which a DEM
// force loop has already computed). rollkin reads them through Eigen::Map, no intermediate
// containers: curvature tensors come from sphere_curvature(radius, n) on the mapped normal.
//
// Two kinds of kernels:
// - "from arrays": build the Contact (checked or unchecked) from the raw arrays every call, as a
//   DEM code must at every step (step_*, make_contact_checked, contact_unchecked);
// - "on prebuilt contacts": the measure alone, on a std::vector<Contact> built once, with the
//   PairMotion built from Maps of the particle arrays in the loop (deformation, rolling_*, twist,
//   decompose*, decomposition_matrix, objectivity_defect).
// Every result is passed to benchmark::DoNotOptimize per contact (baseline included), so no
// kernel is vectorised across contacts or optimised away.
//
// Run (docs/performance.md):
//   rollkin_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Counter time_per_contact = CPU time per contact (quote the median aggregate).
//
// The kernels are instantiated once, in kernel_table.cpp; bench_kernels.cpp (Google Benchmark)
// and callgrind_driver.cpp (instruction counts) both run them through kernel_table().

#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include <rollkin/rollkin.hpp>
#include <rollkin/testing.hpp>

namespace rkb {

using rollkin::Contact;
using rollkin::Mat;
using rollkin::PairMotion;
using rollkin::Rot;
using rollkin::Vec;

/// Number of contacts of the batch.
constexpr std::size_t kContacts = 4096;
/// Seed of the workload (never from time).
constexpr std::uint64_t kSeed = 20261212;

/// splitmix64, uniform doubles in [0, 1).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double symmetric() { return 2.0 * uniform() - 1.0; }

 private:
  std::uint64_t state_;
};

/// The batch: DEM-style raw arrays plus, for the measure kernels, the contacts built once.
template <class S, int D>
struct Workload {
  static constexpr std::size_t d = static_cast<std::size_t>(D);
  static constexpr std::size_t r = static_cast<std::size_t>(rollkin::rot_dim(D));
  std::size_t nc = 0;                  ///< contacts
  std::size_t np = 0;                  ///< particles
  std::vector<S> x, v, omega, radius;  ///< particle arrays: x[np*D], v[np*D], omega[np*R], radius[np]
  std::vector<std::size_t> ip, iq;     ///< contact list: particle p and q of each contact
  std::vector<S> n, xc;                ///< per contact: unit normal (p → q) and contact point, [nc*D]
  std::vector<Contact<S, D>> contacts; ///< prebuilt (make_contact, checked), for the measures

  explicit Workload(std::size_t n_contacts, std::uint64_t seed = kSeed)
      : nc(n_contacts), np(2 * n_contacts) {
    Rng rng(seed);
    x.resize(np * d);
    v.resize(np * d);
    omega.resize(np * r);
    radius.resize(np);
    ip.resize(nc);
    iq.resize(nc);
    n.resize(nc * d);
    xc.resize(nc * d);
    std::vector<std::size_t> perm(np);
    std::iota(perm.begin(), perm.end(), std::size_t(0));
    for (std::size_t i = np - 1; i > 0; --i) std::swap(perm[i], perm[rng.next() % (i + 1)]);
    const double box = 14.634;  // edge of the reference packing (docs/performance.md)
    for (std::size_t k = 0; k < nc; ++k) {
      const std::size_t p = perm[2 * k], q = perm[2 * k + 1];
      ip[k] = p;
      iq[k] = q;
      const double rp = 0.245 + 0.43 * rng.uniform(), rq = 0.245 + 0.43 * rng.uniform();
      double e[3] = {0, 0, 0};
      if constexpr (D == 2) {
        const double a = 6.283185307179586 * rng.uniform();
        e[0] = std::cos(a);
        e[1] = std::sin(a);
      } else {
        const double z = rng.symmetric(), a = 6.283185307179586 * rng.uniform();
        const double s = std::sqrt(1.0 - z * z);
        e[0] = s * std::cos(a);
        e[1] = s * std::sin(a);
        e[2] = z;
      }
      const double delta = 0.01 * std::min(rp, rq) * rng.uniform();
      for (std::size_t i = 0; i < d; ++i) {
        const double xpi = box * rng.uniform();
        x[d * p + i] = static_cast<S>(xpi);
        x[d * q + i] = static_cast<S>(xpi + (rp + rq - delta) * e[i]);
        n[d * k + i] = static_cast<S>(e[i]);
        xc[d * k + i] = static_cast<S>(xpi + (rp - delta / 2) * e[i]);
      }
      radius[p] = static_cast<S>(rp);
      radius[q] = static_cast<S>(rq);
    }
    for (auto& a : v) a = static_cast<S>(rng.symmetric());
    for (auto& a : omega) a = static_cast<S>(rng.symmetric());
    contacts.reserve(nc);
    for (std::size_t k = 0; k < nc; ++k) {
      const auto c = make_contact_at(k);
      if (!c.ok() || c.value().type3_status() != rollkin::Status::ok)
        throw rollkin::Error(c.ok() ? c.value().type3_status() : c.status(), "rkb::Workload");
      contacts.push_back(c.value());
    }
  }

  using CVec = Eigen::Map<const Vec<S, D>>;
  using CRot = Eigen::Map<const Rot<S, D>>;
  CVec x_of(std::size_t p) const { return CVec(x.data() + d * p); }
  CVec n_of(std::size_t k) const { return CVec(n.data() + d * k); }
  CVec xc_of(std::size_t k) const { return CVec(xc.data() + d * k); }

  /// The pair motion of contact k, built from Maps of the particle velocity arrays.
  PairMotion<S, D> motion(std::size_t k) const {
    const std::size_t p = ip[k], q = iq[k];
    return PairMotion<S, D>{CVec(v.data() + d * p), CVec(v.data() + d * q),
                            CRot(omega.data() + r * p), CRot(omega.data() + r * q)};
  }
  /// The first `count` contacts as a batch of the batched kernels (Maps of the arrays).
  rollkin::SphereBatch<S, D, std::size_t> batch(std::size_t count) const {
    using MX = Eigen::Map<const Eigen::Matrix<S, D, Eigen::Dynamic>>;
    using MW = Eigen::Map<const Eigen::Matrix<S, rollkin::rot_dim(D), Eigen::Dynamic>>;
    using MI = Eigen::Map<const Eigen::Matrix<std::size_t, Eigen::Dynamic, 1>>;
    const auto n_p = static_cast<Eigen::Index>(np), n_c = static_cast<Eigen::Index>(count);
    return rollkin::sphere_batch(MX(x.data(), D, n_p), MX(v.data(), D, n_p),
                                 MW(omega.data(), rollkin::rot_dim(D), n_p),
                                 Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>(radius.data(), n_p),
                                 MI(ip.data(), n_c), MI(iq.data(), n_c));
  }
  /// The checked path: make_contact on the mapped arrays (K from the radii).
  rollkin::Checked<Contact<S, D>> make_contact_at(std::size_t k) const {
    const std::size_t p = ip[k], q = iq[k];
    const CVec nk = n_of(k);
    return rollkin::make_contact(x_of(p), x_of(q), xc_of(k), nk,
                                 rollkin::sphere_curvature(radius[p], nk),
                                 rollkin::sphere_curvature(radius[q], nk));
  }
  /// The unchecked path: Contact::unchecked on the mapped arrays (K from the radii).
  Contact<S, D> unchecked_contact_at(std::size_t k) const {
    const std::size_t p = ip[k], q = iq[k];
    const CVec nk = n_of(k);
    return Contact<S, D>::unchecked(x_of(p), x_of(q), xc_of(k), nk,
                                    rollkin::sphere_curvature(radius[p], nk),
                                    rollkin::sphere_curvature(radius[q], nk));
  }
};

/// The batch of each (Scalar, Dim), built on first use.
template <class S, int D>
const Workload<S, D>& workload() {
  static const Workload<S, D> w(kContacts);
  return w;
}

// ---------------------------------------------------------------------------------------------
// Kernels: K::run<S, D>(w, count) processes contacts [0, count) once; K::contacts(nc) is how many
// contacts one benchmark iteration processes; K::only_3d marks the 3D-only kernels.

/// Result of the baseline kernel: normal relative velocity, tangential relative velocity and the
/// rolling velocity R_eff (ω_rel × n).
template <class S, int D>
struct BaselineOut {
  S vn;
  S vt[static_cast<std::size_t>(D)];
  S vroll[static_cast<std::size_t>(D)];
};

/// BASELINE, LAMMPS style (pair gran/* kinematics), plain C loops on the raw arrays:
/// r_p = x_c − x_p, r_q = x_c − x_q; vr = v_q + ω_q × r_q − v_p − ω_p × r_p;
/// vn = vr·n, vt = vr − vn n; vroll = R_eff (ω_rel × n), R_eff = ρpρq/(ρp+ρq).
struct baseline_lammps {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    constexpr std::size_t d = Workload<S, D>::d, r = Workload<S, D>::r;
    const S* x = w.x.data();
    const S* v = w.v.data();
    const S* om = w.omega.data();
    const S* rad = w.radius.data();
    const S* nn = w.n.data();
    const S* xcc = w.xc.data();
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = w.ip[k], q = w.iq[k];
      const S* xp = x + d * p;
      const S* xq = x + d * q;
      const S* vp = v + d * p;
      const S* vq = v + d * q;
      const S* wp = om + r * p;
      const S* wq = om + r * q;
      const S* nk = nn + d * k;
      const S* xck = xcc + d * k;
      S rp[d], rq[d], vr[d];
      for (std::size_t i = 0; i < d; ++i) {
        rp[i] = xck[i] - xp[i];
        rq[i] = xck[i] - xq[i];
      }
      BaselineOut<S, D> out;
      const S reff = rad[p] * rad[q] / (rad[p] + rad[q]);
      if constexpr (D == 3) {
        vr[0] = vq[0] + (wq[1] * rq[2] - wq[2] * rq[1]) - vp[0] - (wp[1] * rp[2] - wp[2] * rp[1]);
        vr[1] = vq[1] + (wq[2] * rq[0] - wq[0] * rq[2]) - vp[1] - (wp[2] * rp[0] - wp[0] * rp[2]);
        vr[2] = vq[2] + (wq[0] * rq[1] - wq[1] * rq[0]) - vp[2] - (wp[0] * rp[1] - wp[1] * rp[0]);
        const S wr0 = wq[0] - wp[0], wr1 = wq[1] - wp[1], wr2 = wq[2] - wp[2];
        out.vroll[0] = reff * (wr1 * nk[2] - wr2 * nk[1]);
        out.vroll[1] = reff * (wr2 * nk[0] - wr0 * nk[2]);
        out.vroll[2] = reff * (wr0 * nk[1] - wr1 * nk[0]);
      } else {
        vr[0] = vq[0] - wq[0] * rq[1] - vp[0] + wp[0] * rp[1];
        vr[1] = vq[1] + wq[0] * rq[0] - vp[1] - wp[0] * rp[0];
        const S wr = wq[0] - wp[0];
        out.vroll[0] = -reff * wr * nk[1];
        out.vroll[1] = reff * wr * nk[0];
      }
      S vn = 0;
      for (std::size_t i = 0; i < d; ++i) vn += vr[i] * nk[i];
      out.vn = vn;
      for (std::size_t i = 0; i < d; ++i) out.vt[i] = vr[i] - vn * nk[i];
      benchmark::DoNotOptimize(out);
    }
  }
};

/// Floor of every measure kernel: the PairMotion built from Maps (12 or 6 scalars gathered).
struct gather_motion {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      auto m = w.motion(k);
      benchmark::DoNotOptimize(m);
    }
  }
};

/// make_contact (validated) from the arrays, K = sphere_curvature(ρ, n) for both bodies.
struct make_contact_checked {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      auto c = w.make_contact_at(k);
      benchmark::DoNotOptimize(c);
    }
  }
};

/// Contact::unchecked from the arrays, K = sphere_curvature(ρ, n) for both bodies.
struct contact_unchecked {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      auto c = w.unchecked_contact_at(k);
      benchmark::DoNotOptimize(c);
    }
  }
};

/// Defines a kernel `name` that evaluates `expr` (of c, m) on every prebuilt contact.
#define RKB_MEASURE_KERNEL(name, only_3d_, expr)                   \
  struct name {                                                    \
    static constexpr bool only_3d = only_3d_;                      \
    static std::size_t contacts(std::size_t nc) { return nc; }     \
    template <class S, int D>                                      \
    static void run(const Workload<S, D>& w, std::size_t count) {  \
      for (std::size_t k = 0; k < count; ++k) {                    \
        const Contact<S, D>& c = w.contacts[k];                    \
        const PairMotion<S, D> m = w.motion(k);                    \
        (void)m;                                                   \
        auto out = expr;                                           \
        benchmark::DoNotOptimize(out);                             \
      }                                                            \
    }                                                              \
  }

constexpr rollkin::DecompositionOptions kType3C{rollkin::RollingCoordinates::type3,
                                                rollkin::RigidCoordinates::contact_mean};
constexpr rollkin::DecompositionOptions kType1C{rollkin::RollingCoordinates::type1,
                                                rollkin::RigidCoordinates::contact_mean};
constexpr rollkin::DecompositionOptions kType3B{rollkin::RollingCoordinates::type3,
                                                rollkin::RigidCoordinates::branch};

RKB_MEASURE_KERNEL(deformation, false, rollkin::deformation(c, m));
RKB_MEASURE_KERNEL(rolling_type3, false, rollkin::rolling_type3(c, m));
RKB_MEASURE_KERNEL(rolling_type2_vector, false, rollkin::rolling_type2_vector(c, m));
RKB_MEASURE_KERNEL(twist, true, rollkin::twist(c, m));
RKB_MEASURE_KERNEL(decompose_type3_C, false, rollkin::decompose(c, m, kType3C));
RKB_MEASURE_KERNEL(decompose_type1_C, false, rollkin::decompose(c, m, kType1C));
RKB_MEASURE_KERNEL(decompose_type3_B, false, rollkin::decompose(c, m, kType3B));
RKB_MEASURE_KERNEL(decompose_reconstruct, false,
                   rollkin::reconstruct(c, rollkin::decompose(c, m, kType3C).value_or_fallback()));
RKB_MEASURE_KERNEL(decomposition_matrix, false, rollkin::decomposition_matrix(c, kType3C));

/// One objectivity_defect call (64 random superposed rigid motions + 2, the defaults) of Type 3
/// rolling per contact, on the first 256 contacts (a test-suite tool, not a hot-loop kernel).
struct objectivity_defect {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc < 256 ? nc : 256; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    const auto measure = [](const Contact<S, D>& c, const PairMotion<S, D>& m) {
      return rollkin::rolling_type3(c, m);
    };
    for (std::size_t k = 0; k < count; ++k) {
      auto rep = rollkin::check::objectivity_defect(measure, w.contacts[k], w.motion(k));
      benchmark::DoNotOptimize(rep.relative_defect);
    }
  }
};

/// The full per-step cost from the raw arrays: Contact::unchecked (K from the radii), the
/// motion from Maps, decompose (Type 3 + Option C).
struct step_unchecked_decompose {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      const Contact<S, D> c = w.unchecked_contact_at(k);
      auto out = rollkin::decompose(c, w.motion(k), kType3C);
      benchmark::DoNotOptimize(out);
    }
  }
};

/// The same with the checked factories: make_contact, make_motion, decompose.
struct step_checked_decompose {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    using CVec = typename Workload<S, D>::CVec;
    using CRot = typename Workload<S, D>::CRot;
    constexpr std::size_t d = Workload<S, D>::d, r = Workload<S, D>::r;
    for (std::size_t k = 0; k < count; ++k) {
      const auto c = w.make_contact_at(k);
      const std::size_t p = w.ip[k], q = w.iq[k];
      const auto m = rollkin::make_motion(CVec(w.v.data() + d * p), CVec(w.v.data() + d * q),
                                          CRot(w.omega.data() + r * p),
                                          CRot(w.omega.data() + r * q));
      auto out = rollkin::decompose(c.value_or_fallback(), m.value_or_fallback(), kType3C);
      benchmark::DoNotOptimize(out);
    }
  }
};

/// Every kernel, in report order: X(kernel) for each. Kernels with only_3d exist in 3D only.
#define RKB_FOR_EACH_KERNEL(X)                                                             \
  X(baseline_lammps) X(gather_motion) X(make_contact_checked) X(contact_unchecked)        \
  X(deformation) X(rolling_type3) X(rolling_type2_vector) X(twist) X(decompose_type3_C)  \
  X(decompose_type1_C) X(decompose_type3_B) X(decompose_reconstruct)                      \
  X(decomposition_matrix) X(objectivity_defect) X(step_unchecked_decompose)              \
  X(step_checked_decompose)

/// Whether kernel K exists for Dim D.
template <class K, int D>
constexpr bool has_dim() {
  return D == 3 || !K::only_3d;
}

}  // namespace rkb

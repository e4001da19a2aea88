// bench/sphere_kernels.hpp — the kernels of the spheres/disks path (rollkin/spheres.hpp) and of
// the batched kernels (rollkin/batch.hpp) on the seeded batch of kernels.hpp, from the same raw
// arrays as the baseline: the SphereContact is built from the mapped centres and radii in the
// loop (the normal, the mid-overlap contact point and R* are computed, not read from the
// per-contact arrays the baseline is given). kernel_table.cpp adds them after the kernels of
// kernels.hpp, in the order of RKB_FOR_EACH_SPHERE_KERNEL.
#pragma once

#include <cstddef>
#include <vector>

#include "kernels.hpp"

namespace rkb {

/// The spheres path from the raw arrays (spheres.hpp): SphereContact::unchecked from the mapped
/// centres and radii (normal, mid-overlap contact point and R* computed here, not read from the
/// per-contact arrays the baseline gets), the motion from Maps, decompose (Type 3 + Option C).
struct spheres_step_decompose {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = w.ip[k], q = w.iq[k];
      const auto c = rollkin::SphereContact<S, D>::unchecked(w.x_of(p), w.x_of(q), w.radius[p], w.radius[q]);
      auto out = rollkin::decompose(c, w.motion(k), kType3C);
      benchmark::DoNotOptimize(out);
    }
  }
};

/// The same with the checked factory make_sphere_contact.
struct spheres_step_checked_decompose {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = w.ip[k], q = w.iq[k];
      const auto c = rollkin::make_sphere_contact(w.x_of(p), w.x_of(q), w.radius[p], w.radius[q]);
      auto out = rollkin::decompose(c.value_or_fallback(), w.motion(k), kType3C);
      benchmark::DoNotOptimize(out);
    }
  }
};

/// SphereContact::unchecked alone, from the arrays.
struct spheres_contact_unchecked {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = w.ip[k], q = w.iq[k];
      auto c = rollkin::SphereContact<S, D>::unchecked(w.x_of(p), w.x_of(q), w.radius[p], w.radius[q]);
      benchmark::DoNotOptimize(c);
    }
  }
};

/// Type 3 alone on the spheres path, from the arrays (contact built in the loop).
struct spheres_step_type3 {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = w.ip[k], q = w.iq[k];
      const auto c = rollkin::SphereContact<S, D>::unchecked(w.x_of(p), w.x_of(q), w.radius[p], w.radius[q]);
      auto out = rollkin::rolling_type3(c, w.motion(k));
      benchmark::DoNotOptimize(out);
    }
  }
};

/// The batched decomposition (batch.hpp) over the whole batch in one call, 1 thread: Maps of the
/// particle arrays and the contact list, y (AoS) and the statuses written to arrays.
struct batch_decompose {
  static constexpr bool only_3d = false;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    constexpr int W = rollkin::motion_dim(D);
    static std::vector<S> y(W * w.nc);
    static std::vector<rollkin::Status> st(w.nc);
    const auto in = w.batch(count);
    rollkin::batch::decompose(in, rollkin::ArraySpan<S, W>{y.data(), W, 1}, st.data(), kType3C);
    benchmark::DoNotOptimize(y.data());
    benchmark::DoNotOptimize(st.data());
    benchmark::ClobberMemory();
  }
};

/// Four measures per contact on the spheres path (issue 19's DEM loop): the 12 modes, Type 3,
/// sliding P du^def and twist, one SphereContact per contact.
struct spheres_step_four {
  static constexpr bool only_3d = true;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = w.ip[k], q = w.iq[k];
      const auto c = rollkin::SphereContact<S, D>::unchecked(w.x_of(p), w.x_of(q), w.radius[p], w.radius[q]);
      const auto m = w.motion(k);
      auto y = rollkin::decompose(c, m, kType3C);
      auto t3 = rollkin::rolling_type3(c, m);
      auto sl = rollkin::tangential_deformation(c, m);
      auto tw = rollkin::twist(c, m);
      benchmark::DoNotOptimize(y);
      benchmark::DoNotOptimize(t3);
      benchmark::DoNotOptimize(sl);
      benchmark::DoNotOptimize(tw);
    }
  }
};

/// Output arrays of the batched kernels below (W values per contact, AoS), one set per width.
template <class S, int W>
S* batch_out(std::size_t nc, int slot = 0) {
  static std::vector<S> y[4];
  auto& a = y[slot];
  if (a.size() < W * nc) a.assign(W * nc, S(0));
  return a.data();
}

/// The same four measures batched, four calls (four passes over the contact list).
struct batch_four_passes {
  static constexpr bool only_3d = true;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    static std::vector<rollkin::Status> st(w.nc);
    const auto in = w.batch(count);
    rollkin::batch::decompose(in, rollkin::ArraySpan<S, 12>{batch_out<S, 12>(w.nc), 12, 1}, st.data(), kType3C);
    rollkin::batch::rolling_type3(in, rollkin::ArraySpan<S, 3>{batch_out<S, 3>(w.nc, 0), 3, 1}, st.data());
    rollkin::batch::tangential_deformation(in, rollkin::ArraySpan<S, 3>{batch_out<S, 3>(w.nc, 1), 3, 1}, st.data());
    rollkin::batch::twist(in, rollkin::ArraySpan<S, 1>{batch_out<S, 1>(w.nc), 1, 1}, st.data());
    benchmark::DoNotOptimize(st.data());
    benchmark::ClobberMemory();
  }
};

/// The same four measures in one pass (batch::measures).
struct batch_measures_four {
  static constexpr bool only_3d = true;
  static std::size_t contacts(std::size_t nc) { return nc; }
  template <class S, int D>
  static void run(const Workload<S, D>& w, std::size_t count) {
    static std::vector<rollkin::Status> st(w.nc);
    rollkin::batch::Outputs<S, 3> o;
    o.modes = rollkin::ArraySpan<S, 12>{batch_out<S, 12>(w.nc), 12, 1};
    o.options = kType3C;
    o.rolling_type3 = rollkin::ArraySpan<S, 3>{batch_out<S, 3>(w.nc, 0), 3, 1};
    o.tangential_deformation = rollkin::ArraySpan<S, 3>{batch_out<S, 3>(w.nc, 1), 3, 1};
    o.twist = rollkin::ArraySpan<S, 1>{batch_out<S, 1>(w.nc), 1, 1};
    rollkin::batch::measures(w.batch(count), o, st.data());
    benchmark::DoNotOptimize(st.data());
    benchmark::ClobberMemory();
  }
};

/// The spheres/batch kernels, in report order: X(kernel) for each.
#define RKB_FOR_EACH_SPHERE_KERNEL(X)                                                       \
  X(spheres_contact_unchecked) X(spheres_step_type3) X(spheres_step_decompose)              \
  X(spheres_step_checked_decompose) X(batch_decompose) X(spheres_step_four)                 \
  X(batch_four_passes) X(batch_measures_four)

}  // namespace rkb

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

/// The spheres/batch kernels, in report order: X(kernel) for each.
#define RKB_FOR_EACH_SPHERE_KERNEL(X)                                                       \
  X(spheres_contact_unchecked) X(spheres_step_type3) X(spheres_step_decompose)              \
  X(spheres_step_checked_decompose) X(batch_decompose)

}  // namespace rkb

// bench/kernel_table.cpp — the one translation unit that instantiates the kernels of
// bench/kernels.hpp (see kernel_table.hpp).
#include "kernel_table.hpp"

#include "kernels.hpp"
#include "sphere_kernels.hpp"

namespace rkb {
namespace {

template <class K, class S, int D>
std::size_t contacts_of() {
  return K::contacts(workload<S, D>().nc);
}

template <class K, class S, int D>
void pass_of() {
  const Workload<S, D>& w = workload<S, D>();
  K::template run<S, D>(w, K::contacts(w.nc));
}

template <class K, class S, int D>
void add(std::vector<KernelEntry>& table, const char* kernel, const char* type) {
  if constexpr (has_dim<K, D>())
    table.push_back({kernel, type, D, &contacts_of<K, S, D>, &pass_of<K, S, D>});
}

}  // namespace

const std::vector<KernelEntry>& kernel_table() {
  static const std::vector<KernelEntry> table = [] {
    std::vector<KernelEntry> t;
#define RKB_ADD(K)                          \
  add<K, double, 3>(t, #K, "double");       \
  add<K, float, 3>(t, #K, "float");         \
  add<K, double, 2>(t, #K, "double");       \
  add<K, float, 2>(t, #K, "float");
    RKB_FOR_EACH_KERNEL(RKB_ADD)
    RKB_FOR_EACH_SPHERE_KERNEL(RKB_ADD)
#undef RKB_ADD
    return t;
  }();
  return table;
}

}  // namespace rkb

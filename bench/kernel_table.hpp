// bench/kernel_table.hpp — every kernel of bench/kernels.hpp for every scalar type and dimension,
// instantiated once (kernel_table.cpp) and shared by the Google Benchmark executable and the
// callgrind driver, so the heavy kernel code is compiled once.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rkb {

/// One kernel at one scalar type and dimension.
struct KernelEntry {
  std::string kernel;           ///< kernel name (RKB_FOR_EACH_KERNEL)
  std::string type;             ///< "double" or "float"
  int dim = 3;                  ///< 2 or 3
  std::size_t (*contacts)();    ///< contacts processed by one pass (builds the workload)
  void (*pass)();               ///< one pass of the kernel over the seeded batch
  /// The Google Benchmark name, "BM_kernel<kernel, type, dim>".
  std::string name() const { return "BM_kernel<" + kernel + ", " + type + ", " + std::to_string(dim) + ">"; }
};

/// Every kernel in report order (3D and 2D, double and float), as in RKB_FOR_EACH_KERNEL.
const std::vector<KernelEntry>& kernel_table();

}  // namespace rkb

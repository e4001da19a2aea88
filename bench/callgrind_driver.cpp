// Fixed-workload driver for instruction counts under valgrind --tool=callgrind (see
// bench/run_callgrind.sh and docs/performance.md). Same seeded batch and same kernels as the
// Google Benchmark executable: both run the entries of kernel_table() (bench/kernel_table.hpp).
//
//   callgrind_driver KERNEL TYPE DIM [REPS]   run KERNEL (float|double, 2|3) REPS times
//   callgrind_driver --list                   print "KERNEL TYPE DIM" for every kernel
//   callgrind_driver --info                   print whether callgrind client requests are in
//
// The batch is built and the kernel run once (warm-up) with collection off; collection is then
// switched on (CALLGRIND_TOGGLE_COLLECT, run valgrind with --collect-atstart=no) for exactly the
// REPS timed passes, so the callgrind total divided by the printed `contacts_processed` is the
// instruction count per contact of the kernel alone.

#include "kernel_table.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>
#include <string>

#if defined(__has_include)
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define RKB_HAVE_CALLGRIND 1
#endif
#endif
#ifndef RKB_HAVE_CALLGRIND
#define RKB_HAVE_CALLGRIND 0
#define CALLGRIND_TOGGLE_COLLECT
#endif

namespace {

/// Runs entry e once (warm-up, not collected), then REPS passes with collection on.
std::size_t run_kernel(const rkb::KernelEntry& e, std::size_t reps) {
  const std::size_t count = e.contacts();
  e.pass();
  CALLGRIND_TOGGLE_COLLECT;
  for (std::size_t i = 0; i < reps; ++i) e.pass();
  CALLGRIND_TOGGLE_COLLECT;
  return reps * count;
}

int usage() {
  std::fprintf(stderr,
               "usage: callgrind_driver KERNEL float|double 2|3 [REPS]\n"
               "       callgrind_driver --list | --info\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<rkb::KernelEntry>& table = rkb::kernel_table();
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    for (const auto& e : table) std::printf("%s %s %d\n", e.kernel.c_str(), e.type.c_str(), e.dim);
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--info") == 0) {
    std::printf("callgrind_client_requests=%d\ncontacts=%zu\n", RKB_HAVE_CALLGRIND,
                table.front().contacts());
    return 0;
  }
  if (argc < 4 || argc > 5) return usage();
  const std::string kernel = argv[1], type = argv[2];
  const int dim = std::atoi(argv[3]);
  const long reps = argc == 5 ? std::atol(argv[4]) : 2;
  if (reps < 1) return usage();
  for (const auto& e : table) {
    if (e.kernel == kernel && e.type == type && e.dim == dim) {
      const std::size_t processed = run_kernel(e, static_cast<std::size_t>(reps));
      std::printf("kernel=%s type=%s dim=%d reps=%ld contacts_processed=%zu\n", kernel.c_str(),
                  type.c_str(), dim, reps, processed);
      return 0;
    }
  }
  std::fprintf(stderr, "callgrind_driver: no kernel %s %s %d (try --list)\n", kernel.c_str(),
               type.c_str(), dim);
  return 2;
}

// Fixed-workload driver for instruction counts under valgrind --tool=callgrind (see
// bench/run_callgrind.sh and docs/performance.md). Same seeded batch and same kernels as
// bench/bench_kernels.cpp (included below without its Google Benchmark registrations).
//
//   callgrind_driver KERNEL TYPE DIM [REPS]   run KERNEL (float|double, 2|3) REPS times
//   callgrind_driver --list                   print "KERNEL TYPE DIM" for every kernel
//   callgrind_driver --info                   print whether callgrind client requests are in
//
// The batch is built and the kernel run once (warm-up) with collection off; collection is then
// switched on (CALLGRIND_TOGGLE_COLLECT, run valgrind with --collect-atstart=no) for exactly the
// REPS timed passes, so the callgrind total divided by the printed `contacts_processed` is the
// instruction count per contact of the kernel alone.

#define ROLLKIN_BENCH_KERNELS_ONLY
#include "bench_kernels.cpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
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

struct Entry {
  std::string kernel, type;
  int dim;
  std::function<std::size_t(std::size_t)> run;  // reps -> contacts processed
};

template <class K, class S, int D>
std::size_t run_kernel(std::size_t reps) {
  const rkb::Workload<S, D>& w = rkb::workload<S, D>();
  const std::size_t count = K::contacts(w.nc);
  K::template run<S, D>(w, count);  // warm-up, not collected
  CALLGRIND_TOGGLE_COLLECT;
  for (std::size_t i = 0; i < reps; ++i) K::template run<S, D>(w, count);
  CALLGRIND_TOGGLE_COLLECT;
  return reps * count;
}

template <class K, class S, int D>
void add(std::vector<Entry>& table, const char* kernel, const char* type) {
  if constexpr (rkb::has_dim<K, D>()) table.push_back({kernel, type, D, &run_kernel<K, S, D>});
}

std::vector<Entry> make_table() {
  std::vector<Entry> t;
#define RKB_ADD(K)                                 \
  add<rkb::K, double, 3>(t, #K, "double");         \
  add<rkb::K, float, 3>(t, #K, "float");           \
  add<rkb::K, double, 2>(t, #K, "double");         \
  add<rkb::K, float, 2>(t, #K, "float");
  RKB_FOR_EACH_KERNEL(RKB_ADD)
#undef RKB_ADD
  return t;
}

int usage() {
  std::fprintf(stderr,
               "usage: callgrind_driver KERNEL float|double 2|3 [REPS]\n"
               "       callgrind_driver --list | --info\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Entry> table = make_table();
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    for (const Entry& e : table) std::printf("%s %s %d\n", e.kernel.c_str(), e.type.c_str(), e.dim);
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--info") == 0) {
    std::printf("callgrind_client_requests=%d\ncontacts=%zu\n", RKB_HAVE_CALLGRIND, rkb::kContacts);
    return 0;
  }
  if (argc < 4 || argc > 5) return usage();
  const std::string kernel = argv[1], type = argv[2];
  const int dim = std::atoi(argv[3]);
  const long reps = argc == 5 ? std::atol(argv[4]) : 2;
  if (reps < 1) return usage();
  for (const Entry& e : table) {
    if (e.kernel == kernel && e.type == type && e.dim == dim) {
      const std::size_t processed = e.run(static_cast<std::size_t>(reps));
      std::printf("kernel=%s type=%s dim=%d reps=%ld contacts_processed=%zu\n", kernel.c_str(),
                  type.c_str(), dim, reps, processed);
      return 0;
    }
  }
  std::fprintf(stderr, "callgrind_driver: no kernel %s %s %d (try --list)\n", kernel.c_str(),
               type.c_str(), dim);
  return 2;
}

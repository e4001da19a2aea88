// Google Benchmark front-end of the per-contact kernels (bench/kernels.hpp, instantiated once in
// kernel_table.cpp): one benchmark "BM_kernel<kernel, type, dim>" per table entry; each
// iteration is one pass over the seeded batch. Counter time_per_contact = CPU time per contact.
//
//   rollkin_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdint>

#include "kernel_table.hpp"

namespace {

void run_entry(benchmark::State& st, const rkb::KernelEntry* e) {
  const std::size_t count = e->contacts();
  for (auto _ : st) e->pass();
  const double items = static_cast<double>(st.iterations()) * static_cast<double>(count);
  st.SetItemsProcessed(static_cast<std::int64_t>(items));
  st.counters["time_per_contact"] =
      benchmark::Counter(items, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
  for (const rkb::KernelEntry& e : rkb::kernel_table())
    benchmark::RegisterBenchmark(e.name().c_str(), run_entry, &e);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

# Benchmarks (ROLLKIN_BUILD_BENCH; the dev preset builds them, CI does not). Never registered
# with ctest: configure a Release tree (`cmake -S . -B build/bench -G Ninja
# -DCMAKE_BUILD_TYPE=Release -DROLLKIN_BUILD_BENCH=ON`) and run them by hand, e.g.
# `build/bench/bench/rollkin_bench --benchmark_repetitions=5 --benchmark_format=json
# --benchmark_out=bench.json`, or bench/run_callgrind.sh for instruction counts.
# The kernels are compiled once (kernel_table.cpp) and shared by both executables;
# rollkin_bench_batch (bench_batch.cpp) is separate: the batched kernels over 2^20 contacts.
find_package(benchmark REQUIRED)
add_library(rollkin_bench_kernels OBJECT kernel_table.cpp)
target_link_libraries(rollkin_bench_kernels PUBLIC rollkin::rollkin benchmark::benchmark)

add_executable(rollkin_bench bench_kernels.cpp)
target_link_libraries(rollkin_bench PRIVATE rollkin_bench_kernels)

add_executable(rollkin_callgrind_driver callgrind_driver.cpp)
target_link_libraries(rollkin_callgrind_driver PRIVATE rollkin_bench_kernels)

# The batched kernels over 2^20 contacts against a streaming pass (bench/run_batch.sh builds the
# same source by hand and prints the ratios), with OpenMP when the compiler has it.
add_executable(rollkin_bench_batch bench_batch.cpp)
target_link_libraries(rollkin_bench_batch PRIVATE rollkin::rollkin benchmark::benchmark)
find_package(OpenMP QUIET COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(rollkin_bench_batch PRIVATE OpenMP::OpenMP_CXX)
endif()

# Google Benchmark executable (ROLLKIN_BUILD_BENCH). Never registered with ctest: run it by hand,
# e.g. `build/ci/bench/rollkin_bench --benchmark_repetitions=5 --benchmark_format=json
# --benchmark_out=bench.json`.
file(GLOB _rollkin_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# The callgrind driver has its own main (it includes bench_kernels.cpp): a separate executable,
# run by bench/run_callgrind.sh (which builds its own copy), built here so CI keeps it compiling.
list(FILTER _rollkin_bench_sources EXCLUDE REGEX "/callgrind_driver\\.cpp$")
if(_rollkin_bench_sources)
  find_package(benchmark REQUIRED)
  add_executable(rollkin_bench ${_rollkin_bench_sources})
  target_link_libraries(rollkin_bench PRIVATE rollkin::rollkin benchmark::benchmark_main)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/callgrind_driver.cpp")
    add_executable(rollkin_callgrind_driver callgrind_driver.cpp)
    target_link_libraries(rollkin_callgrind_driver PRIVATE rollkin::rollkin benchmark::benchmark)
  endif()
endif()

# Builds every documentation snippet against an installed rollkin — the consumer setup shown in
# docs/unit-checking.md. Standalone project (not part of rollkin's own build):
#   cmake -S docs/snippets -B build/snippets -DCMAKE_PREFIX_PATH=<rollkin install prefix>
#   cmake --build build/snippets && ctest --test-dir build/snippets
cmake_minimum_required(VERSION 3.21)
project(rollkin_doc_snippets LANGUAGES CXX)

find_package(rollkin 0.1 CONFIG REQUIRED)   # brings Eigen3 3.4 along
enable_testing()

foreach(name quickstart lammps_arrays status scalar_types hot_loop matrices ellipsoids checked_lifetime
             finite_steps check_own_measure dem_loop batch_layouts)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rollkin::rollkin)
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# Catch2 (v3 if installed, else v2.13 as in Debian 12).
find_package(Catch2 3 QUIET)
if(NOT Catch2_FOUND)
  find_package(Catch2 2.13 REQUIRED)
endif()
include(Catch)
add_executable(check_catch2 check_catch2.cpp)
target_link_libraries(check_catch2 PRIVATE rollkin::rollkin Catch2::Catch2WithMain)
catch_discover_tests(check_catch2)

# GoogleTest.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(check_gtest check_gtest.cpp)
target_link_libraries(check_gtest PRIVATE rollkin::rollkin GTest::gtest_main)
gtest_discover_tests(check_gtest)

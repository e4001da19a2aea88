# Consumer that vendors rollkin's source tree with add_subdirectory() (run by the
# package_add_subdirectory test). As a subproject, rollkin must not build its tests, examples
# or benchmarks nor add install rules, and its include directory must be SYSTEM.
cmake_minimum_required(VERSION 3.21)
project(rollkin_add_subdirectory_consumer LANGUAGES CXX)

if(NOT ROLLKIN_SOURCE_DIR)
  message(FATAL_ERROR "pass -DROLLKIN_SOURCE_DIR=<rollkin source tree>")
endif()
add_subdirectory("${ROLLKIN_SOURCE_DIR}" rollkin)

foreach(_opt ROLLKIN_BUILD_TESTS ROLLKIN_BUILD_EXAMPLES ROLLKIN_BUILD_BENCH ROLLKIN_INSTALL
             ROLLKIN_BUILD_PACKAGE_TESTS)
  if(${_opt})
    message(FATAL_ERROR "${_opt} is ON in a subproject; it must default to OFF")
  endif()
endforeach()
foreach(_tgt rollkin_unit_tests rollkin_gtest_tests rollkin_odr_test rollkin_bench
             rollkin_compile_fail_controls)
  if(TARGET ${_tgt})
    message(FATAL_ERROR "rollkin added target ${_tgt} in a subproject")
  endif()
endforeach()
if(NOT TARGET rollkin::rollkin)
  message(FATAL_ERROR "rollkin::rollkin is missing")
endif()
get_target_property(_system_dirs rollkin INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
if(NOT _system_dirs MATCHES "/include")
  message(FATAL_ERROR "rollkin's include directory is not SYSTEM in a subproject: ${_system_dirs}")
endif()
add_executable(rollkin_add_subdirectory_consumer ../consumer.cpp)
target_link_libraries(rollkin_add_subdirectory_consumer PRIVATE rollkin::rollkin)
target_compile_definitions(rollkin_add_subdirectory_consumer
  PRIVATE ROLLKIN_EXPECTED_VERSION="${ROLLKIN_EXPECTED_VERSION}")

cmake_minimum_required(VERSION 3.21) # PROJECT_IS_TOP_LEVEL

# The version lives in include/rollkin/version.hpp (single source of truth, also for users who
# just copy the headers); parse it here so project(VERSION) cannot drift from it.
file(READ "${CMAKE_CURRENT_LIST_DIR}/include/rollkin/version.hpp" _rollkin_version_hpp)
foreach(_part MAJOR MINOR PATCH)
  if(NOT _rollkin_version_hpp MATCHES "#define ROLLKIN_VERSION_${_part} ([0-9]+)")
    message(FATAL_ERROR "rollkin: cannot parse ROLLKIN_VERSION_${_part} from version.hpp")
  endif()
  set(_rollkin_version_${_part} "${CMAKE_MATCH_1}")
endforeach()
set(_rollkin_version
    "${_rollkin_version_MAJOR}.${_rollkin_version_MINOR}.${_rollkin_version_PATCH}")
if(NOT _rollkin_version_hpp MATCHES "#define ROLLKIN_VERSION_STRING \"${_rollkin_version}\"")
  message(FATAL_ERROR
    "rollkin: ROLLKIN_VERSION_STRING in version.hpp does not match ${_rollkin_version}")
endif()

project(rollkin
  VERSION ${_rollkin_version}
  DESCRIPTION "Header-only decomposition of relative particle motion into deformation, rolling and twist"
  LANGUAGES CXX)

option(ROLLKIN_BUILD_TESTS "Build rollkin's tests" ${PROJECT_IS_TOP_LEVEL})
option(ROLLKIN_BUILD_EXAMPLES "Build rollkin's examples" ${PROJECT_IS_TOP_LEVEL})
option(ROLLKIN_BUILD_PYTHON
  "Build the Python module rollkin (python/; needs Debian's python3-numpy and pybind11-dev)" ${PROJECT_IS_TOP_LEVEL})
option(ROLLKIN_BUILD_BENCH "Build rollkin's benchmarks (never run by ctest)" OFF)
option(ROLLKIN_INSTALL "Generate rollkin's install rules" ${PROJECT_IS_TOP_LEVEL})
option(ROLLKIN_COMPILE_CHECKS
  "With the tests: header self-containment and compile-fail tests" ${PROJECT_IS_TOP_LEVEL})
include(CMakeDependentOption)
cmake_dependent_option(ROLLKIN_BUILD_PACKAGE_TESTS
  "Add ctest tests that install rollkin and build consumer projects against it" ON
  "ROLLKIN_BUILD_TESTS;ROLLKIN_INSTALL" OFF)

include(GNUInstallDirs)

if(NOT TARGET Eigen3::Eigen) # respect an Eigen a parent project already provides
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

# Consumers that add_subdirectory() us should not see warnings from our headers.
if(PROJECT_IS_TOP_LEVEL)
  set(_rollkin_warning_guard "")
else()
  set(_rollkin_warning_guard SYSTEM)
endif()

add_library(rollkin INTERFACE)
add_library(rollkin::rollkin ALIAS rollkin)
target_include_directories(rollkin ${_rollkin_warning_guard} INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(rollkin INTERFACE Eigen3::Eigen)
target_compile_features(rollkin INTERFACE cxx_std_17)

# Opt-in cheap include (include/rollkin/extern.hpp): the static library rollkin::instantiations
# compiles the heavy entry points once (<rollkin/instantiate.hpp>) and makes every TU that links
# it declare them extern (ROLLKIN_EXTERN_TEMPLATES). The tests build it for tests/extern.
option(ROLLKIN_EXTERN_TEMPLATES
  "Build rollkin::instantiations (the heavy entry points compiled once; include/rollkin/extern.hpp)" OFF)
if(ROLLKIN_EXTERN_TEMPLATES OR ROLLKIN_BUILD_TESTS)
  # Four TUs, one part of <rollkin/instantiate.hpp> each (the general path and the batch, float
  # and double: ROLLKIN_INSTANTIATE_GENERAL_OF / _BATCH_OF), so that parallel jobs share the work.
  set(_rollkin_instantiations_tus "")
  foreach(_part GENERAL BATCH)
    foreach(_scalar float double)
      string(TOLOWER "${_part}" _p)
      set(_tu "${PROJECT_BINARY_DIR}/rollkin_instantiations_${_p}_${_scalar}.cpp")
      file(CONFIGURE OUTPUT "${_tu}" @ONLY  # written only when it changes
           CONTENT "#define ROLLKIN_INSTANTIATE_${_part}_OF ${_scalar}\n#include <rollkin/instantiate.hpp>\n")
      list(APPEND _rollkin_instantiations_tus "${_tu}")
    endforeach()
  endforeach()
  add_library(rollkin_instantiations STATIC ${_rollkin_instantiations_tus})
  add_library(rollkin::instantiations ALIAS rollkin_instantiations)
  target_link_libraries(rollkin_instantiations PUBLIC rollkin::rollkin)
  target_compile_definitions(rollkin_instantiations INTERFACE ROLLKIN_EXTERN_TEMPLATES)
  if(NOT ROLLKIN_EXTERN_TEMPLATES)
    set_target_properties(rollkin_instantiations PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()

if(ROLLKIN_INSTALL)
  include(cmake/rollkinInstall.cmake)
endif()

if(ROLLKIN_BUILD_TESTS)
  enable_testing()
  # Compile cost: the test files of one executable that share their support headers compile as
  # one unity TU per group (tests/CMakeLists.txt, examples/CMakeLists.txt); OFF: each file alone.
  option(ROLLKIN_TEST_UNITY "Compile the test files in unity groups" ON)
endif()

# Build order: Ninja starts the jobs that are ready in the order of build.ninja, that is of the
# directories below. The examples and the Python module (a few large TUs) come first, the tests
# last (their many small TUs, the header checks, fill both cores at the end of the build).
if(ROLLKIN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ROLLKIN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ROLLKIN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROLLKIN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Consumer of an installed rollkin (run by the package_find_package test).
cmake_minimum_required(VERSION 3.21)
project(rollkin_find_package_consumer LANGUAGES CXX)

find_package(rollkin 0.1 CONFIG REQUIRED)

if(DEFINED ROLLKIN_EXPECTED_DIR)
  get_filename_component(_found "${rollkin_DIR}" REALPATH)
  get_filename_component(_expected "${ROLLKIN_EXPECTED_DIR}" REALPATH)
  if(NOT _found STREQUAL _expected)
    message(FATAL_ERROR "found rollkin in ${rollkin_DIR}, expected ${ROLLKIN_EXPECTED_DIR}")
  endif()
endif()
if(DEFINED ROLLKIN_EXPECTED_VERSION AND NOT rollkin_VERSION VERSION_EQUAL ROLLKIN_EXPECTED_VERSION)
  message(FATAL_ERROR "package version ${rollkin_VERSION}, expected ${ROLLKIN_EXPECTED_VERSION}")
endif()
if(NOT TARGET rollkin::rollkin OR NOT TARGET Eigen3::Eigen)
  message(FATAL_ERROR "rollkin::rollkin or its Eigen3::Eigen dependency is missing")
endif()

add_executable(rollkin_find_package_consumer ../consumer.cpp)
target_link_libraries(rollkin_find_package_consumer PRIVATE rollkin::rollkin)
target_compile_definitions(rollkin_find_package_consumer
  PRIVATE ROLLKIN_EXPECTED_VERSION="${rollkin_VERSION}")

# Packaging tests: install into a staging prefix, then build and run consumers that use rollkin
# through find_package (installed config), add_subdirectory (source tree) and pkg-config.
# Each consumer is a separate CMake project built by `ctest --build-and-test`; nothing is
# fetched from the network.

set(_stage "${PROJECT_BINARY_DIR}/stage")
set(_consumers "${PROJECT_BINARY_DIR}/package-consumers")
set(_consumer_options
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
  "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
  "-DROLLKIN_EXPECTED_VERSION=${PROJECT_VERSION}")
set(_build_and_test
  "${CMAKE_CTEST_COMMAND}" --build-and-test)
set(_generator_options
  --build-generator "${CMAKE_GENERATOR}"
  --build-makeprogram "${CMAKE_MAKE_PROGRAM}")

# (1) install into <build>/stage (the staging prefix is wiped first) and check the layout.
add_test(NAME package_install
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DPREFIX=${_stage}" "-DCONFIG=$<CONFIG>"
    "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DCMAKEDIR=${ROLLKIN_INSTALL_CMAKEDIR}" "-DPKGCONFIGDIR=${ROLLKIN_INSTALL_PKGCONFIGDIR}"
    "-DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}" "-DDOCDIR=${CMAKE_INSTALL_DOCDIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/install.cmake")
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP rollkin_staged)

# (2) find_package(rollkin 0.1 CONFIG REQUIRED) against the staged prefix only.
add_test(NAME package_find_package
  COMMAND ${_build_and_test}
    "${CMAKE_CURRENT_SOURCE_DIR}/find_package" "${_consumers}/find_package"
    ${_generator_options}
    --build-options ${_consumer_options}
      "-DCMAKE_PREFIX_PATH=${_stage}"
      "-DROLLKIN_EXPECTED_DIR=${_stage}/${ROLLKIN_INSTALL_CMAKEDIR}"
    --test-command rollkin_find_package_consumer)
set_tests_properties(package_find_package PROPERTIES
  FIXTURES_REQUIRED rollkin_staged TIMEOUT 300)

# (3) add_subdirectory() of the source tree: tests/examples/install must default to OFF there.
add_test(NAME package_add_subdirectory
  COMMAND ${_build_and_test}
    "${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory" "${_consumers}/add_subdirectory"
    ${_generator_options}
    --build-options ${_consumer_options}
      "-DROLLKIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    --test-command rollkin_add_subdirectory_consumer)
set_tests_properties(package_add_subdirectory PROPERTIES TIMEOUT 300)

# (4) plain compiler + `pkg-config --cflags rollkin` with PKG_CONFIG_PATH=<stage>/share/pkgconfig.
# No warning flags here: pkg-config hands out Eigen as -I (not -isystem), and Eigen 3.4 itself is
# not clean under -Wsign-conversion. (Our headers' own warnings are covered by the main build.)
add_test(NAME package_pkg_config
  COMMAND "${CMAKE_COMMAND}"
    "-DPKGCONFIG_PATH=${_stage}/${ROLLKIN_INSTALL_PKGCONFIGDIR}"
    "-DPREFIX=${_stage}"
    "-DCXX=${CMAKE_CXX_COMPILER}"
    "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer.cpp"
    "-DWORK_DIR=${_consumers}/pkg_config"
    "-DEXPECTED_VERSION=${PROJECT_VERSION}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/pkg_config.cmake")
set_tests_properties(package_pkg_config PROPERTIES
  FIXTURES_REQUIRED rollkin_staged TIMEOUT 300)

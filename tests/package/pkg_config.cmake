# Usage: cmake -DPKGCONFIG_PATH=<stage>/share/pkgconfig -DPREFIX=<stage> -DCXX=<c++>
#              -DSOURCE=consumer.cpp -DWORK_DIR=<dir> -DEXPECTED_VERSION=x.y.z
#              -P pkg_config.cmake
# Builds consumer.cpp the way a Makefile-based code (LAMMPS "make", a plain script) would:
#   c++ -std=c++17 $(pkg-config --cflags rollkin) consumer.cpp -o consumer && ./consumer
find_program(PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${PKGCONFIG_PATH}")

function(pkg_config out)
  execute_process(COMMAND "${PKG_CONFIG_EXECUTABLE}" ${ARGN}
    OUTPUT_VARIABLE _out OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(${out} "${_out}" PARENT_SCOPE)
endfunction()

pkg_config(_version --modversion rollkin)
if(NOT _version STREQUAL EXPECTED_VERSION)
  message(FATAL_ERROR "pkg-config reports rollkin ${_version}, expected ${EXPECTED_VERSION}")
endif()
pkg_config(_includedir --variable=includedir rollkin)
get_filename_component(_includedir "${_includedir}" REALPATH)
get_filename_component(_expected_includedir "${PREFIX}/include" REALPATH)
if(NOT _includedir STREQUAL _expected_includedir)
  message(FATAL_ERROR "rollkin.pc includedir is ${_includedir}, expected ${_expected_includedir}"
                      " (the prefix must be relative to the .pc file)")
endif()
pkg_config(_cflags --cflags rollkin)
message(STATUS "pkg-config --cflags rollkin: ${_cflags}")

separate_arguments(_cflags_list UNIX_COMMAND "${_cflags}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(_exe "${WORK_DIR}/rollkin_pkg_config_consumer")
file(REMOVE "${_exe}")
execute_process(
  COMMAND "${CXX}" -std=c++17 ${_cflags_list}
          "-DROLLKIN_EXPECTED_VERSION=\"${EXPECTED_VERSION}\"" "${SOURCE}" -o "${_exe}"
  COMMAND_ECHO STDOUT
  COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${_exe}" COMMAND_ERROR_IS_FATAL ANY)

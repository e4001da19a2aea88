# In-situ coupling to Debian's LAMMPS: the compute style rollkin/contacts
# (compute_rollkin_contacts.cpp, the one translation unit with every rollkin instantiation, and
# compute_rollkin_contacts_comm.cpp, its ghost communication), in
#   rollkin-lmp          an lmp that registers the style (links LAMMPS::lammps, Route B)
#   rollkin_lammps (.so) for the stock lmp: its input loads it with the python command (Route A)
# Skipped, with a message, when LAMMPS (liblammps-dev), MPI or fmt (libfmt-dev) is missing.
find_package(LAMMPS CONFIG QUIET)
find_path(ROLLKIN_FMT_INCLUDE_DIR fmt/format.h)
if(NOT LAMMPS_FOUND)
  message(STATUS "rollkin: LAMMPS (liblammps-dev, with MPI) not found; examples/lammps skipped")
  return()
endif()
if(NOT ROLLKIN_FMT_INCLUDE_DIR)
  message(STATUS "rollkin: fmt headers (libfmt-dev) not found; examples/lammps skipped "
                 "(Debian's LAMMPS headers include fmt/format.h)")
  return()
endif()
message(STATUS "rollkin: LAMMPS ${LAMMPS_VERSION} found; building rollkin-lmp and rollkin_lammps")

# The measuring half of the driver's analysis (examples/dem/measure.hpp), no engine, no OpenMP.
add_library(rollkin_lammps_style OBJECT compute_rollkin_contacts.cpp compute_rollkin_contacts_comm.cpp
            pair_rollkin_granular.cpp pair_rollkin_granular_coeffs.cpp
            pair_rollkin_granular_setup.cpp)
# the compute's arguments, init and registration (no rollkin kernels: a light TU)
target_sources(rollkin_lammps_style PRIVATE compute_rollkin_contacts_style.cpp)
target_include_directories(rollkin_lammps_style PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# compat/fmt first, as a system directory: Debian's LAMMPS headers then find it (and its
# warnings, like theirs, do not fail -Werror builds).
target_include_directories(rollkin_lammps_style SYSTEM BEFORE PUBLIC
                           ${CMAKE_CURRENT_SOURCE_DIR}/compat)
target_include_directories(rollkin_lammps_style PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../dem)
target_link_libraries(rollkin_lammps_style PUBLIC LAMMPS::lammps PRIVATE rollkin::rollkin)
target_compile_features(rollkin_lammps_style PUBLIC cxx_std_17)
set_target_properties(rollkin_lammps_style PROPERTIES POSITION_INDEPENDENT_CODE ON)
# LAMMPS's include directory comes in as -isystem (imported target), so its warnings are silent.

add_executable(rollkin_lmp main.cpp)
target_link_libraries(rollkin_lmp PRIVATE rollkin_lammps_style)
set_target_properties(rollkin_lmp PROPERTIES OUTPUT_NAME rollkin-lmp)

add_library(rollkin_lammps MODULE)
target_link_libraries(rollkin_lammps PRIVATE rollkin_lammps_style)

# ---- Tests (ctest lammps.*): examples/lammps/tests/lammps_tests.py (the cases in
# compute_cases.py, analyze_cases.py and periodic_pair_case.py; helpers and fixture runs in
# lammps_fixture.py), one case per test; the fixture runs setup3d and setup2d write the dumps
# and data the other cases read.
if(ROLLKIN_BUILD_TESTS)
  add_test(NAME lammps.no_fmt_symbols
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                   "-DFILES=$<TARGET_FILE:rollkin_lmp>;$<TARGET_FILE:rollkin_lammps>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_no_fmt.cmake)
  find_package(Python3 COMPONENTS Interpreter)
  find_program(ROLLKIN_MPIRUN NAMES mpirun mpiexec)
  find_program(ROLLKIN_STOCK_LMP NAMES lmp)
  unset(ROLLKIN_LAMMPS_TEST_WORK CACHE)  # set below when the LAMMPS runs are registered
  string(FIND "${CMAKE_CXX_FLAGS}" "-fsanitize" _sanitized)
  if(NOT _sanitized EQUAL -1)
    # Checked by hand (ASAN_OPTIONS=detect_leaks=0): they pass, but LeakSanitizer reports Open
    # MPI's and LAMMPS's own allocations at exit, the stock lmp cannot load an instrumented
    # library (the ASan runtime must come first), and at -O0 the runs take minutes.
    message(STATUS "rollkin: sanitizer build; the lammps.* tests that run LAMMPS are skipped "
                   "(uninstrumented liblammps and Open MPI)")
  elseif(NOT Python3_FOUND OR NOT ROLLKIN_MPIRUN)
    message(STATUS "rollkin: python3 or mpirun missing; the lammps.* tests are skipped")
  else()
    set(_lmp_tests "${CMAKE_CURRENT_SOURCE_DIR}/tests/lammps_tests.py")
    set(_lmp_work "${CMAKE_CURRENT_BINARY_DIR}/lammps_tests")
    set(ROLLKIN_LAMMPS_TEST_WORK "${_lmp_work}" CACHE INTERNAL "work folder of the lammps tests")
    function(rollkin_lammps_test name)
      cmake_parse_arguments(T "" "" "SETUP;REQUIRES" ${ARGN})
      add_test(NAME lammps.${name}
               COMMAND Python3::Interpreter ${_lmp_tests} ${name} --work ${_lmp_work}
                       --lmp $<TARGET_FILE:rollkin_lmp> --analyze $<TARGET_FILE:rollkin_analyze>
                       --mpirun ${ROLLKIN_MPIRUN} --lib $<TARGET_FILE:rollkin_lammps>
                       --stock-lmp ${ROLLKIN_STOCK_LMP})
      set_tests_properties(lammps.${name} PROPERTIES TIMEOUT 120 PROCESSORS 2
                           FIXTURES_SETUP "${T_SETUP}" FIXTURES_REQUIRED "${T_REQUIRES}")
    endfunction()
    rollkin_lammps_test(setup3d SETUP lammps3d)
    rollkin_lammps_test(setup2d SETUP lammps2d)
    rollkin_lammps_test(mpi3d REQUIRES lammps3d)
    rollkin_lammps_test(mpi2d REQUIRES lammps2d)
    rollkin_lammps_test(analyze3d REQUIRES lammps3d)
    rollkin_lammps_test(analyze2d REQUIRES lammps2d)
    rollkin_lammps_test(pair_local3d REQUIRES lammps3d)
    rollkin_lammps_test(pair_local2d REQUIRES lammps2d)
    rollkin_lammps_test(pair_styles REQUIRES lammps3d)
    rollkin_lammps_test(trajectory REQUIRES lammps3d)
    rollkin_lammps_test(periodic_pair)
    add_test(NAME lammps.ghosts  # tests/ghosts_test.py: LAMMPS's ghost positions or the copy
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tests/ghosts_test.py
                     --work ${_lmp_work} --lmp $<TARGET_FILE:rollkin_lmp> --mpirun ${ROLLKIN_MPIRUN})
    set_tests_properties(lammps.ghosts PROPERTIES TIMEOUT 120 PROCESSORS 2
                         FIXTURES_REQUIRED lammps3d)
    rollkin_lammps_test(broken_cli REQUIRES lammps3d)
    # pair_style rollkin/granular: tests/pair_tests.py (the cases in tests/pair_*_cases.py, their
    # shared inputs in tests/pair_inputs.py), one case per test
    foreach(_case pair_faithful pair_restart pair_errors pair_objectivity pair_slip pair_with_compute pair_single pair_size_ratio pair_hertz)
      add_test(NAME lammps.${_case}
               COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tests/pair_tests.py ${_case}
                       --work ${_lmp_work} --lmp $<TARGET_FILE:rollkin_lmp> --mpirun ${ROLLKIN_MPIRUN})
      set_tests_properties(lammps.${_case} PROPERTIES TIMEOUT 300 PROCESSORS 2)
    endforeach()
    # Route A: the stock lmp's embedded Python imports the lammps module (python3-lammps)
    set(_lmp_py 1)
    if(EXISTS /usr/bin/python3)
      execute_process(COMMAND /usr/bin/python3 -c "import lammps" RESULT_VARIABLE _lmp_py
                      OUTPUT_QUIET ERROR_QUIET)
    endif()
    if(NOT ROLLKIN_STOCK_LMP)
      message(STATUS "rollkin: Debian's lmp (package lammps) not found; lammps.route_a skipped")
    elseif(NOT _lmp_py EQUAL 0)
      message(STATUS "rollkin: /usr/bin/python3 cannot import lammps (package python3-lammps); "
                     "lammps.route_a skipped")
    else()
      rollkin_lammps_test(route_a REQUIRES lammps3d)
    endif()
  endif()
endif()

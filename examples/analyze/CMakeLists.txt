# rollkin-analyze: rollkin's contact modes and statistics from LAMMPS text dumps or the generic
# CSV pair, through the driver's analysis (examples/dem: measure.hpp, analysis.hpp, table.hpp,
# vtk.hpp). One translation unit (main.cpp) holds every rollkin instantiation.
add_executable(rollkin_analyze main.cpp)
target_include_directories(rollkin_analyze PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/../dem)
target_link_libraries(rollkin_analyze PRIVATE rollkin::rollkin CLI11::CLI11)
target_compile_features(rollkin_analyze PRIVATE cxx_std_17)
set_target_properties(rollkin_analyze PROPERTIES OUTPUT_NAME rollkin-analyze)

if(ROLLKIN_BUILD_TESTS)
  include("${PROJECT_SOURCE_DIR}/cmake/rollkinCatch2.cmake")
  # The readers (each broken input and its message), images and conventions; with the LAMMPS
  # fixtures ([lammps]) the in-situ statistics against direct rollkin calls.
  add_executable(analyze_tests tests/test_analyze.cpp)
  target_include_directories(analyze_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/../dem)
  target_link_libraries(analyze_tests PRIVATE rollkin::rollkin)
  target_compile_features(analyze_tests PRIVATE cxx_std_17)
  rollkin_use_catch2(analyze_tests)
  catch_discover_tests(analyze_tests TEST_PREFIX "analyze." TEST_SPEC "~[lammps]"
                       EXTRA_ARGS --rng-seed 20261212 --warn NoTests)
  # The executable as a user runs it: what it prints (--quiet, the table's rows).
  add_test(NAME analyze.cli
           COMMAND ${CMAKE_COMMAND} -DANALYZE=$<TARGET_FILE:rollkin_analyze>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli.cmake)
  if(TARGET rollkin_lmp AND ROLLKIN_LAMMPS_TEST_WORK)
    foreach(_d 3 2)
      add_test(NAME lammps.direct${_d}d COMMAND analyze_tests "[direct${_d}d]")
      set_tests_properties(lammps.direct${_d}d PROPERTIES FIXTURES_REQUIRED lammps${_d}d
                           ENVIRONMENT "ROLLKIN_LAMMPS_TEST_WORK=${ROLLKIN_LAMMPS_TEST_WORK}")
    endforeach()
  endif()
endif()

# Examples of rollkin: the DEM driver (examples/dem) and the small library examples.
# Added by the top-level CMakeLists when ROLLKIN_BUILD_EXAMPLES is ON; links rollkin::rollkin.
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenMP)
find_package(ZLIB REQUIRED)  # CRC-32 of the driver's checkpoints

add_executable(classic_contacts classic_contacts.cpp)
target_link_libraries(classic_contacts PRIVATE rollkin::rollkin)
target_compile_features(classic_contacts PRIVATE cxx_std_17)

# The driver's headers (engine, protocol, analysis), shared by the driver and its tests, and its
# force loop compiled once for each Dim (system_forces.hpp: the build's heaviest code, not
# compiled again by every program that steps a System).
add_library(rollkin_dem STATIC dem/system_forces_2d.cpp dem/system_forces_3d.cpp)
target_include_directories(rollkin_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dem)
target_link_libraries(rollkin_dem PUBLIC rollkin::rollkin ZLIB::ZLIB)
target_compile_features(rollkin_dem PUBLIC cxx_std_17)
if(OpenMP_CXX_FOUND)
  target_link_libraries(rollkin_dem PUBLIC OpenMP::OpenMP_CXX)
endif()
# sqrt without the errno branch (portable; no -march/-ffast-math)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(rollkin_dem PUBLIC -fno-math-errno)
endif()

add_executable(rollkin_dem_driver dem/main.cpp)
target_link_libraries(rollkin_dem_driver PRIVATE rollkin_dem CLI11::CLI11)
set_target_properties(rollkin_dem_driver PROPERTIES OUTPUT_NAME dem)

if(ROLLKIN_BUILD_TESTS)
  include("${PROJECT_SOURCE_DIR}/cmake/rollkinCatch2.cmake")
  # engine and protocol tests
  add_executable(dem_tests dem/tests/test_engine.cpp dem/tests/test_protocol.cpp
                         dem/tests/test_step_paths.cpp dem/tests/test_lane_paths.cpp
                         dem/tests/test_ellipse_driver.cpp
                         dem/tests/test_ellipse_measures.cpp dem/tests/test_ellipse_travel.cpp
                         dem/tests/test_ellipsoid_driver.cpp dem/tests/test_triaxial_driver.cpp
                         dem/tests/test_run_objectivity.cpp dem/tests/test_oval_contact.cpp
                         dem/tests/test_oval_travel.cpp dem/tests/test_oval_driver.cpp)
  target_link_libraries(dem_tests PRIVATE rollkin_dem)
  rollkin_use_catch2(dem_tests)
  catch_discover_tests(dem_tests TEST_PREFIX "dem." EXTRA_ARGS --rng-seed 20261212 --warn NoTests)
  # analysis tests (measures, tables, CSV and VTK output)
  add_executable(dem_analysis_tests dem/tests/test_analysis.cpp dem/tests/test_analysis_output.cpp)
  target_link_libraries(dem_analysis_tests PRIVATE rollkin_dem)
  rollkin_use_catch2(dem_analysis_tests)
  catch_discover_tests(dem_analysis_tests TEST_PREFIX "dem_analysis."
                       EXTRA_ARGS --rng-seed 20261212 --warn NoTests)
  # ellipse/ellipsoid contact detection and rigid-body dynamics (examples/dem/shapes)
  add_executable(dem_shapes_tests dem/tests/test_ellipsoid_contact.cpp dem/tests/test_rigid_body.cpp
                                dem/tests/test_overlap_travel.cpp)
  target_link_libraries(dem_shapes_tests PRIVATE rollkin_dem)
  rollkin_use_catch2(dem_shapes_tests)
  catch_discover_tests(dem_shapes_tests TEST_PREFIX "dem_shapes."
                       EXTRA_ARGS --rng-seed 20261212 --warn NoTests)
  # The test files of one executable share the driver's headers: one unity TU each (compile
  # cost; ROLLKIN_TEST_UNITY, tests/CMakeLists.txt).
  if(ROLLKIN_TEST_UNITY)
    set_target_properties(dem_tests dem_analysis_tests dem_shapes_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  # the README's main job at the smallest size, figures included (needs Debian's matplotlib)
  find_program(ROLLKIN_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(ROLLKIN_SYSTEM_PYTHON)
    execute_process(COMMAND ${ROLLKIN_SYSTEM_PYTHON} -c "import matplotlib, numpy"
                    RESULT_VARIABLE _no_mpl OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(ROLLKIN_SYSTEM_PYTHON AND _no_mpl EQUAL 0)
    add_test(NAME dem.end_to_end_tiny_with_figures
             COMMAND ${CMAKE_COMMAND} -DDEM=$<TARGET_FILE:rollkin_dem_driver>
                     -DPYTHON=${ROLLKIN_SYSTEM_PYTHON}
                     -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/plot_figures.py
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/end_to_end_tiny
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/dem/tests/end_to_end.cmake)
    add_test(NAME dem.figure_script_fig5_statistics
             COMMAND ${ROLLKIN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_figures.py)
  else()
    message(STATUS "rollkin: /usr/bin/python3 with matplotlib not found; end-to-end figure test skipped")
  endif()
endif()
# In-situ LAMMPS coupling (compute rollkin/contacts) and the dump analyser rollkin-analyze.
add_subdirectory(lammps)
add_subdirectory(analyze)

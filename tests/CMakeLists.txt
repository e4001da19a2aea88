# rollkin tests: Catch2 unit tests, optional GoogleTest tests, an ODR test, compile-fail tests,
# header self-containment and packaging tests. Added only when ROLLKIN_BUILD_TESTS is ON.

# Optimisation of the typed test executables (appended, so it wins over the build type's -O):
# -O1 by default; the asan preset uses -O0.
set(ROLLKIN_TEST_OPTIMIZATION "-O1" CACHE STRING "Optimisation flag of the unit-test executables")

include("${PROJECT_SOURCE_DIR}/cmake/rollkinCatch2.cmake")

# The typed tests run on float and double; OFF keeps double only (support/configs.hpp): the
# asan preset's choice, since float and double run the same template code.
option(ROLLKIN_TEST_FLOAT "Typed unit tests also instantiated for float" ON)

# The sanitized build (asan preset) runs the library's tests, not the long test-side
# simulations: ON leaves out the trajectory audit (test_trajectory*.cpp, its GoogleTest
# adapter), the finite-motion tracking over curved surfaces (test_finite_motion.cpp, long
# integrations of the same kernels), the autodiff derivatives (test_autodiff_*.cpp: the heaviest TUs, the same kernels
# with another scalar type) and the GoogleTest adapter's typed suite, and runs the seeded
# overflow sweep on a sixteenth of its inputs (ROLLKIN_TEST_SANITIZED in support/configs.hpp). The ci preset runs them
# all; under ASan at -O0 they took 550 s of CPU.
option(ROLLKIN_TEST_SANITIZED "Lighter test set for the sanitizer build" OFF)

file(GLOB _rollkin_unit_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
if(NOT ROLLKIN_TEST_FLOAT)
  list(FILTER _rollkin_unit_sources EXCLUDE REGEX "_float\\.cpp$")
endif()
if(ROLLKIN_TEST_SANITIZED)
  list(FILTER _rollkin_unit_sources EXCLUDE REGEX "/test_(trajectory|autodiff|finite_motion)[a-z_]*\\.cpp$")
endif()
# The batched kernels' tests (unit/test_batch.cpp) run in rollkin_batch_openmp_tests below when
# OpenMP is there (serial and threaded Execution both; one compilation instead of two), and in
# this executable otherwise (the asan preset: the kernels without -fopenmp).
option(ROLLKIN_TEST_OPENMP "Also build unit/test_batch.cpp with OpenMP (ctest batch_openmp)" ON)
if(ROLLKIN_TEST_OPENMP)
  find_package(OpenMP QUIET COMPONENTS CXX)
endif()
if(ROLLKIN_TEST_OPENMP AND OpenMP_CXX_FOUND)
  list(REMOVE_ITEM _rollkin_unit_sources "${CMAKE_CURRENT_SOURCE_DIR}/unit/test_batch.cpp")
endif()
# With float (the ci preset) the unit tests' instantiations are the library's opt-in ones,
# rollkin::instantiations (include/rollkin/extern.hpp: the same list and the batched kernels),
# compiled once for them and for tests/extern; with double only (asan), unit/instantiate_double.cpp.
set(_rollkin_unit_instantiations "")
if(ROLLKIN_TEST_FLOAT)
  list(FILTER _rollkin_unit_sources EXCLUDE REGEX "/unit/instantiate_(float|double)\\.cpp$")
  set(_rollkin_unit_instantiations rollkin::instantiations)
endif()
add_executable(rollkin_unit_tests ${_rollkin_unit_sources})
target_link_libraries(rollkin_unit_tests PRIVATE rollkin::rollkin ${_rollkin_unit_instantiations})
rollkin_use_catch2(rollkin_unit_tests)
# The typed tests instantiate every kernel for float/double x 2D/3D: at -O3 a single TU takes
# minutes and GiBs to compile. -O1 (last -O wins) keeps CI within budget; the tests run in
# about a second either way. Optimised builds of the kernels are covered by bench/ and examples/.
target_compile_options(rollkin_unit_tests PRIVATE ${ROLLKIN_TEST_OPTIMIZATION})
# Compile cost: test files that share their support headers (and so most of what they
# instantiate: the seeded geometries, the toolkit, Eigen's fixed-size products) are compiled
# together, one unity TU per group below; the others are compiled alone. The library's kernels
# are instantiated once, apart (support/instantiations.hpp).
# ROLLKIN_TEST_UNITY=OFF (the top-level CMakeLists.txt) compiles every file alone.
if(ROLLKIN_TEST_UNITY)
  set_target_properties(rollkin_unit_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  # The autodiff files are the costliest: two groups (modes, rows), so that two jobs share them.
  set_source_files_properties(unit/test_autodiff_modes_double.cpp unit/test_autodiff_modes_float.cpp
    PROPERTIES UNITY_GROUP autodiff_modes)
  set_source_files_properties(unit/test_autodiff_rows_double.cpp unit/test_autodiff_rows_float.cpp
    PROPERTIES UNITY_GROUP autodiff_rows)
  set_source_files_properties(unit/test_bad_input.cpp unit/test_batch.cpp PROPERTIES UNITY_GROUP bad_input)
  set_source_files_properties(unit/test_relabel.cpp unit/test_contact.cpp unit/test_rolling.cpp
    unit/test_closed_forms.cpp unit/test_embedding.cpp unit/test_spheres.cpp
    unit/test_theory_overlap.cpp unit/test_overlap_travel.cpp PROPERTIES UNITY_GROUP geometry)
  set_source_files_properties(unit/test_decomposition.cpp unit/test_matrices.cpp
    unit/test_matrix_identities_double.cpp unit/test_matrix_identities_float.cpp
    PROPERTIES UNITY_GROUP decomposition)
  set_source_files_properties(unit/test_curvature.cpp unit/test_curvature_ellipsoid.cpp
    PROPERTIES UNITY_GROUP curvature)
  set_source_files_properties(unit/test_trajectory.cpp unit/test_trajectory_remap.cpp
    unit/test_trajectory_example.cpp unit/test_trajectory_peers.cpp unit/test_transport.cpp
    unit/test_rolling_definitions.cpp unit/test_trajectory_springs.cpp unit/test_springs.cpp
    unit/test_springs_properties.cpp unit/test_springs_rotations.cpp PROPERTIES UNITY_GROUP trajectory)
endif()
target_compile_definitions(rollkin_unit_tests PRIVATE ROLLKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ROLLKIN_TEST_FLOAT=$<BOOL:${ROLLKIN_TEST_FLOAT}>
                           ROLLKIN_TEST_SANITIZED=$<BOOL:${ROLLKIN_TEST_SANITIZED}>)
# --warn NoTests: a registered test that matches no test case fails instead of passing. This
# catches Catch2 v2's discovery merging many tests into one bogus name (a test name with an
# unbalanced '[' or ']' breaks CatchAddTests.cmake's list handling), which would otherwise
# silently run nothing.
catch_discover_tests(rollkin_unit_tests EXTRA_ARGS --rng-seed 20261212 --warn NoTests)

# The Catch2 adapter's failure text (testing/catch2.hpp): the hidden test case "[toolkit-failure-
# message]" of unit/test_toolkit.cpp fails on purpose, and its output (the XML reporter: no line
# wrapping) must show the user's call and, as the expansion, the report with the seed, the worst
# superposed motion and the worst shifts.
add_test(NAME toolkit.catch2_failure_message
  COMMAND rollkin_unit_tests "[toolkit-failure-message]" --rng-seed 20261212 --reporter xml)
set_tests_properties(toolkit.catch2_failure_message PROPERTIES
  PASS_REGULAR_EXPRESSION
  "<Expression success=\"false\" type=\"CHECK\"[^>]*>[ \n]*<Original>[ \n]*::rollkin::check::objectivity_defect\\(my_rolling, c, m\\)[ \n]*</Original>[ \n]*<Expanded>[ \n]*NOT objective: relative defect [^\n]*, seed 20261212\\)\n *worst superposed rigid motion: trial [0-9]+ \\([a-z ]+\\): rotation dOmega = \\[[^\n]*\\(spin about n [^\n]*\\), translation dw_c = \\[[^\n]* at the origin\\)\n *before = \\[[^\n]*\n *after  = \\[.*<Original>[ \n]*::rollkin::check::reference_point_defect\\(\\[\\]\\(auto&amp; cc, auto&amp; mm\\) { return rk::rolling_type2_vector\\(cc, mm\\). }, c, m\\)[ \n]*</Original>[ \n]*<Expanded>[ \n]*NOT reference-point independent: [^\n]*, seed 20261212\\)\n *worst shift of the reference points: trial [0-9]+: s_p = \\["
  FAIL_REGULAR_EXPRESSION "rollkin_report_")

# ---- The batched kernels with OpenMP: unit/test_batch.cpp compiled with -fopenmp, so that the
# bitwise comparison with the per-contact path covers the serial and the parallel runs. Skipped
# when the compiler has no OpenMP (clang without libomp-dev); ROLLKIN_TEST_OPENMP=OFF (the asan
# preset) skips it, and test_batch.cpp is then part of rollkin_unit_tests (see above).
if(ROLLKIN_TEST_OPENMP AND OpenMP_CXX_FOUND)
  add_executable(rollkin_batch_openmp_tests unit/test_batch.cpp)
  target_link_libraries(rollkin_batch_openmp_tests PRIVATE rollkin::rollkin OpenMP::OpenMP_CXX)
  rollkin_use_catch2(rollkin_batch_openmp_tests)
  target_compile_options(rollkin_batch_openmp_tests PRIVATE ${ROLLKIN_TEST_OPTIMIZATION})
  add_test(NAME batch_openmp COMMAND rollkin_batch_openmp_tests --rng-seed 20261212 --warn NoTests)
  set_tests_properties(batch_openmp PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
  # ROLLKIN_SIMD, read once, chooses the automatic vector path (detail/batch_simd.hpp).
  add_test(NAME batch_simd_env COMMAND rollkin_batch_openmp_tests "[simd_env]")
  set_tests_properties(batch_simd_env PROPERTIES ENVIRONMENT "ROLLKIN_SIMD=generic;OMP_WAIT_POLICY=passive")
endif()

# ---- The batched kernels' bitwise identity with the per-contact path under the flags of an
# optimised DEM build: unit/test_batch.cpp again, with -march=native (FMA, AVX2, AVX-512 where
# the CPU has them) and the loop vectoriser, on one configuration per scalar type
# (ROLLKIN_BATCH_TEST_NATIVE). Built when -march=native gives the compiler FMA (without FMA the
# default build above already is the native one); its test reports the vector ISA it ran on.
# GCC: -O2 with -O3's loop vectoriser (a third of -O3's compile time; the previous kernels failed
# it as they failed -O3). Not in the sanitized build (the asan preset).
option(ROLLKIN_TEST_NATIVE "Also build unit/test_batch.cpp with -march=native (ctest batch_native)" ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(_rollkin_native_default "-O2;-march=native;-ftree-loop-vectorize;-fvect-cost-model=dynamic")
else()
  set(_rollkin_native_default "-O2;-march=native")
endif()
set(ROLLKIN_TEST_NATIVE_FLAGS "${_rollkin_native_default}"
    CACHE STRING "Flags of rollkin_batch_native_tests (a list; after the test optimisation flag)")
if(ROLLKIN_TEST_NATIVE AND NOT ROLLKIN_TEST_SANITIZED)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-march=native")
  check_cxx_source_compiles("
    #if !defined(__FMA__) && !defined(__ARM_FEATURE_FMA)
    #error no FMA
    #endif
    int main() { return 0; }" ROLLKIN_NATIVE_HAS_FMA)
  unset(CMAKE_REQUIRED_FLAGS)
  if(ROLLKIN_NATIVE_HAS_FMA)
    add_executable(rollkin_batch_native_tests unit/test_batch.cpp)
    target_link_libraries(rollkin_batch_native_tests PRIVATE rollkin::rollkin)
    rollkin_use_catch2(rollkin_batch_native_tests)
    target_compile_options(rollkin_batch_native_tests PRIVATE ${ROLLKIN_TEST_OPTIMIZATION}
                           ${ROLLKIN_TEST_NATIVE_FLAGS})
    # Without the run-time vector paths (ROLLKIN_NO_SIMD_DISPATCH): under -march=native the generic
    # path is already the native unit's, and the paths cost compile time (tested in batch_openmp).
    target_compile_definitions(rollkin_batch_native_tests PRIVATE ROLLKIN_BATCH_TEST_NATIVE=1
                               ROLLKIN_NO_SIMD_DISPATCH)
    add_test(NAME batch_native COMMAND rollkin_batch_native_tests --rng-seed 20261212 --warn NoTests)
  else()
    message(STATUS "rollkin: -march=native has no FMA here; the native build of test_batch.cpp is skipped")
  endif()
endif()

# ---- Documentation snippets built and run by ctest (all of docs/snippets builds against an
# installed rollkin: docs/snippets/CMakeLists.txt): the README's "From another DEM code" loop
# and the batched layouts, with the ci preset's warnings (not in the asan preset, which has no
# compile checks). docs.readme_snippets: the README's
# marked code blocks are those snippets' marked regions, character for character.
if(ROLLKIN_COMPILE_CHECKS)
  foreach(_snippet dem_loop batch_layouts)
    add_executable(rollkin_snippet_${_snippet} "${PROJECT_SOURCE_DIR}/docs/snippets/${_snippet}.cpp")
    target_link_libraries(rollkin_snippet_${_snippet} PRIVATE rollkin::rollkin)
    add_test(NAME snippet.${_snippet} COMMAND rollkin_snippet_${_snippet})
  endforeach()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.readme_snippets
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/docs/snippets/check_blocks.py" "${PROJECT_SOURCE_DIR}"
          README.md --self-test)

# ---- The program that prints docs/objectivity-audit.md's table and writes its figure's CSV
# (tests/audit/objectivity_audit.cpp). Built with the compile checks so that it cannot rot; not
# a ctest (its verdicts and orders are unit tests, "audit: ..." in unit/test_trajectory_peers.cpp).
if(ROLLKIN_COMPILE_CHECKS)
  add_executable(rollkin_objectivity_audit audit/objectivity_audit.cpp)
  target_include_directories(rollkin_objectivity_audit PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(rollkin_objectivity_audit PRIVATE rollkin::rollkin)
  target_compile_options(rollkin_objectivity_audit PRIVATE ${ROLLKIN_TEST_OPTIMIZATION})
endif()

# ---- GoogleTest (for the gtest adapter of rollkin/testing.hpp)
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB _rollkin_gtest_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gtest/*.cpp")
if(ROLLKIN_TEST_SANITIZED)
  list(FILTER _rollkin_gtest_sources EXCLUDE REGEX "/test_(gtest|trajectory)_adapter\\.cpp$")
endif()
add_executable(rollkin_gtest_tests ${_rollkin_gtest_sources})
target_include_directories(rollkin_gtest_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rollkin_gtest_tests PRIVATE rollkin::rollkin GTest::gtest_main)
target_compile_options(rollkin_gtest_tests PRIVATE ${ROLLKIN_TEST_OPTIMIZATION})
gtest_discover_tests(rollkin_gtest_tests DISCOVERY_TIMEOUT 60)

# ---- ODR: two TUs include the umbrella header and are linked into one executable.
add_executable(rollkin_odr_test odr/odr_a.cpp odr/odr_b.cpp odr/odr_main.cpp)
target_link_libraries(rollkin_odr_test PRIVATE rollkin::rollkin)
add_test(NAME odr_two_translation_units COMMAND rollkin_odr_test)

# ---- The opt-in instantiations (include/rollkin/extern.hpp): extern/extern_results.cpp built
# header-only and linked with rollkin::instantiations gives the same output to the bit, and the
# linked object leaves the listed functions undefined (the plain one defines them: the control);
# likewise extern/lean_results.cpp, the lean include general.hpp alone.
# Not in the sanitized build (its unit tests do not use the library's float instantiations).
if(NOT ROLLKIN_TEST_SANITIZED)
add_library(rollkin_extern_plain_object OBJECT extern/extern_results.cpp)
target_link_libraries(rollkin_extern_plain_object PRIVATE rollkin::rollkin)
add_executable(rollkin_extern_plain $<TARGET_OBJECTS:rollkin_extern_plain_object>)
target_link_libraries(rollkin_extern_plain PRIVATE rollkin::rollkin)
add_library(rollkin_extern_linked_object OBJECT extern/extern_results.cpp)
target_link_libraries(rollkin_extern_linked_object PRIVATE rollkin::instantiations)
add_executable(rollkin_extern_linked $<TARGET_OBJECTS:rollkin_extern_linked_object>)
target_link_libraries(rollkin_extern_linked PRIVATE rollkin::instantiations)
# The lean include (<rollkin/general.hpp> alone) linked with rollkin::instantiations: its output
# is the first part of the header-only program's (the general path in every configuration).
add_library(rollkin_extern_lean_object OBJECT extern/lean_results.cpp)
target_link_libraries(rollkin_extern_lean_object PRIVATE rollkin::instantiations)
add_executable(rollkin_extern_lean $<TARGET_OBJECTS:rollkin_extern_lean_object>)
target_link_libraries(rollkin_extern_lean PRIVATE rollkin::instantiations)
foreach(_t rollkin_extern_plain_object rollkin_extern_linked_object rollkin_extern_lean_object)
  target_compile_options(${_t} PRIVATE ${ROLLKIN_TEST_OPTIMIZATION})
endforeach()
add_test(NAME extern_templates.same_results
  COMMAND "${CMAKE_COMMAND}" -DPLAIN=$<TARGET_FILE:rollkin_extern_plain>
          -DLINKED=$<TARGET_FILE:rollkin_extern_linked> -DMODE=results
          -P "${CMAKE_CURRENT_SOURCE_DIR}/extern/check_extern.cmake")
add_test(NAME extern_templates.not_instantiated
  COMMAND "${CMAKE_COMMAND}" -DNM=${CMAKE_NM} "-DLINKED=$<TARGET_OBJECTS:rollkin_extern_linked_object>"
          "-DPLAIN=$<TARGET_OBJECTS:rollkin_extern_plain_object>" -DMODE=symbols
          "-DWANTED=rollkin::v0::decompose<double, 3>|rollkin::v0::batch::measures<double, 3, int>"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/extern/check_extern.cmake")
add_test(NAME extern_templates.lean_same_results
  COMMAND "${CMAKE_COMMAND}" -DPLAIN=$<TARGET_FILE:rollkin_extern_plain>
          -DLINKED=$<TARGET_FILE:rollkin_extern_lean> -DMODE=prefix
          -P "${CMAKE_CURRENT_SOURCE_DIR}/extern/check_extern.cmake")
add_test(NAME extern_templates.lean_not_instantiated
  COMMAND "${CMAKE_COMMAND}" -DNM=${CMAKE_NM} "-DLINKED=$<TARGET_OBJECTS:rollkin_extern_lean_object>"
          "-DPLAIN=$<TARGET_OBJECTS:rollkin_extern_plain_object>" -DMODE=symbols
          "-DWANTED=rollkin::v0::decompose<double, 3>|rollkin::v0::decompose<float, 2>|rollkin::v0::reconstruct<float, 3>|rollkin::v0::reconstruct<double, 2>"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/extern/check_extern.cmake")
endif()

if(ROLLKIN_COMPILE_CHECKS)
  # ---- Every public header compiles on its own (it includes what it uses). The optional
  # adapters rollkin/testing/{catch2,gtest}.hpp get their framework's include path.
  file(GLOB_RECURSE _rollkin_public_headers CONFIGURE_DEPENDS
    RELATIVE "${PROJECT_SOURCE_DIR}/include" "${PROJECT_SOURCE_DIR}/include/rollkin/*.hpp")
  # instantiate.hpp is the instantiations' TU itself: compiled by rollkin::instantiations
  list(REMOVE_ITEM _rollkin_public_headers "rollkin/instantiate.hpp")
  set(_rollkin_header_tus "")
  foreach(_hdr IN LISTS _rollkin_public_headers)
    string(MAKE_C_IDENTIFIER "${_hdr}" _id)
    set(_tu "${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp")
    set(_content "#include <${_hdr}>\n#include <${_hdr}>  // and twice (include guard)\n")
    if(EXISTS "${_tu}")
      file(READ "${_tu}" _old)
    else()
      set(_old "")
    endif()
    if(NOT _old STREQUAL _content)
      file(WRITE "${_tu}" "${_content}")
    endif()
    list(APPEND _rollkin_header_tus "${_tu}")
  endforeach()
  if(_rollkin_header_tus)
    add_library(rollkin_header_check OBJECT ${_rollkin_header_tus})
    target_link_libraries(rollkin_header_check PRIVATE rollkin::rollkin Catch2::Catch2)
    if(TARGET GTest::gtest)
      target_link_libraries(rollkin_header_check PRIVATE GTest::gtest)
    endif()
  endif()

  # ---- Compile-fail tests: each tests/compile_fail/<name>.cpp must NOT compile, for the reason
  # given by its "// expect-error: <regex>" lines (checked by check_compile_fail.cmake). The same
  # sources built with -DROLLKIN_COMPILE_FAIL_CONTROL (valid Dim) form a positive control that is
  # part of the normal build, so a typo or a missing include cannot make a compile-fail test pass.
  file(GLOB _rollkin_compile_fail_sources CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp")
  if(_rollkin_compile_fail_sources)
    add_library(rollkin_compile_fail_controls OBJECT ${_rollkin_compile_fail_sources})
    target_link_libraries(rollkin_compile_fail_controls PRIVATE rollkin::rollkin)
    target_compile_definitions(rollkin_compile_fail_controls PRIVATE ROLLKIN_COMPILE_FAIL_CONTROL)
  endif()
  foreach(_src IN LISTS _rollkin_compile_fail_sources)
    get_filename_component(_name "${_src}" NAME_WE)
    set(_tgt "rollkin_compile_fail_${_name}")
    add_library(${_tgt} OBJECT EXCLUDE_FROM_ALL "${_src}")
    target_link_libraries(${_tgt} PRIVATE rollkin::rollkin)
    add_test(NAME compile_fail_${_name}
      COMMAND "${CMAKE_COMMAND}"
        "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DTARGET=${_tgt}" "-DCONFIG=$<CONFIG>"
        "-DSOURCE=${_src}"
        -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check_compile_fail.cmake")
    # Several builds must not run in the same build tree at once.
    set_tests_properties(compile_fail_${_name} PROPERTIES
      RESOURCE_LOCK rollkin_build_tree TIMEOUT 300)
  endforeach()
endif() # ROLLKIN_COMPILE_CHECKS

# ---- The repository stands on its own: every "§N" cited is a section of docs/theory.md, and
# nothing refers to design notes outside the repository.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.citations
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/check_citations.py"
          "${PROJECT_SOURCE_DIR}")
# ... and no Catch2 test case's name has a ';' (catch_discover_tests would split it).
add_test(NAME docs.test_names
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/check_test_names.py"
          "${PROJECT_SOURCE_DIR}")

# ---- README's "Check your own contact measure" block is a region of
# docs/snippets/check_own_measure.cpp, which is built and run here (as user code: its lambdas
# shadow main's c and m on purpose, hence -Wno-shadow).
add_executable(rollkin_snippet_check_own_measure "${PROJECT_SOURCE_DIR}/docs/snippets/check_own_measure.cpp")
target_link_libraries(rollkin_snippet_check_own_measure PRIVATE rollkin::rollkin)
target_compile_options(rollkin_snippet_check_own_measure PRIVATE ${ROLLKIN_TEST_OPTIMIZATION} -Wno-shadow)
add_test(NAME docs.snippet_check_own_measure COMMAND rollkin_snippet_check_own_measure)
add_test(NAME docs.readme_checker_block
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme_snippet.py"
          "${PROJECT_SOURCE_DIR}")

# ---- Every number quoted in docs/reproduction.md matches the committed docs/results (stdlib
# only, well under a second), and that check fails on a changed number or an unexpected file.
add_test(NAME docs.reproduction
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/docs/check_reproduction.py")
add_test(NAME docs.reproduction_check_detects_slips
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/test_check_reproduction.py"
          "${PROJECT_SOURCE_DIR}")
# ... and so does every number of docs/contact-law.md's study tables (docs/check_contact_law.py).
add_test(NAME docs.contact_law
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/docs/check_contact_law.py")
add_test(NAME docs.contact_law_check_detects_slips
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/test_check_contact_law.py"
          "${PROJECT_SOURCE_DIR}")
# ... and every number of docs/shapes-study.md's tables (docs/check_shapes.py).
add_test(NAME docs.shapes_study
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/docs/check_shapes.py")
add_test(NAME docs.shapes_study_check_detects_slips
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/test_check_shapes.py"
          "${PROJECT_SOURCE_DIR}")
# ... and every number of docs/pair-style.md's triaxial-study tables (docs/check_pair_study.py).
add_test(NAME docs.pair_study
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/docs/check_pair_study.py")
add_test(NAME docs.pair_study_check_detects_slips
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/test_check_pair_study.py"
          "${PROJECT_SOURCE_DIR}")

# ---- Packaging: install, find_package, add_subdirectory and pkg-config consumers.
if(ROLLKIN_BUILD_PACKAGE_TESTS)
  add_subdirectory(package)
endif()

# Catch2 for every Catch2 test executable of the project (tests/unit, examples/*/tests):
# v3 if present, else Debian 12's v2.13 (v2's AnyNewer version file rejects "3"). Test sources
# include Catch2 only through tests/support/catch.hpp, which picks the v2 or v3 headers from
# ROLLKIN_CATCH2_MAJOR.
#   rollkin_use_catch2(<target>)  links Catch2's main, puts tests/ on the include path and
#                                 defines ROLLKIN_CATCH2_MAJOR.
find_package(Catch2 3 QUIET)
if(NOT Catch2_FOUND)
  find_package(Catch2 2.13 REQUIRED)
endif()
include(Catch)

function(rollkin_use_catch2 target)
  target_link_libraries(${target} PRIVATE Catch2::Catch2WithMain)
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${target} PRIVATE ROLLKIN_CATCH2_MAJOR=${Catch2_VERSION_MAJOR})
endfunction()

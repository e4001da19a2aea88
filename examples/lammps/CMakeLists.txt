# In-situ coupling to Debian's LAMMPS: the compute style rollkin/contacts
# (compute_rollkin_contacts.cpp, one translation unit with every rollkin instantiation), in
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
add_library(rollkin_lammps_style OBJECT compute_rollkin_contacts.cpp)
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

# rollkin-analyze: rollkin's contact modes and statistics from LAMMPS text dumps or the generic
# CSV pair, through the driver's analysis (examples/dem: measure.hpp, analysis.hpp, table.hpp,
# vtk.hpp). One translation unit (main.cpp) holds every rollkin instantiation.
add_executable(rollkin_analyze main.cpp)
target_include_directories(rollkin_analyze PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/../dem)
target_link_libraries(rollkin_analyze PRIVATE rollkin::rollkin CLI11::CLI11)
target_compile_features(rollkin_analyze PRIVATE cxx_std_17)
set_target_properties(rollkin_analyze PROPERTIES OUTPUT_NAME rollkin-analyze)

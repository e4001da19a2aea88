# Install rules for rollkin (included from the top-level CMakeLists.txt when ROLLKIN_INSTALL).
include(CMakePackageConfigHelpers)

set(ROLLKIN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/rollkin"
    CACHE STRING "Where rollkinConfig.cmake is installed (relative to the prefix)")
set(ROLLKIN_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig"
    CACHE STRING "Where rollkin.pc is installed (relative to the prefix)")
mark_as_advanced(ROLLKIN_INSTALL_CMAKEDIR ROLLKIN_INSTALL_PKGCONFIGDIR)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/rollkin"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
  FILES_MATCHING PATTERN "*.hpp")

install(TARGETS rollkin EXPORT rollkinTargets)
install(EXPORT rollkinTargets
  NAMESPACE rollkin::
  DESTINATION "${ROLLKIN_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/rollkinConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/rollkinConfig.cmake"
  INSTALL_DESTINATION "${ROLLKIN_INSTALL_CMAKEDIR}")
# SameMinorVersion while we are at 0.x (switch to SameMajorVersion at 1.0).
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/rollkinConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES
  "${PROJECT_BINARY_DIR}/rollkinConfig.cmake"
  "${PROJECT_BINARY_DIR}/rollkinConfigVersion.cmake"
  DESTINATION "${ROLLKIN_INSTALL_CMAKEDIR}")

# pkg-config: a prefix relative to the .pc file survives `cmake --install --prefix <elsewhere>`.
if(IS_ABSOLUTE "${ROLLKIN_INSTALL_PKGCONFIGDIR}")
  set(ROLLKIN_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _rollkin_pc_up "/prefix/${ROLLKIN_INSTALL_PKGCONFIGDIR}" "/prefix")
  string(REGEX REPLACE "/$" "" _rollkin_pc_up "${_rollkin_pc_up}")
  set(ROLLKIN_PC_PREFIX "\${pcfiledir}/${_rollkin_pc_up}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(ROLLKIN_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(ROLLKIN_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/rollkin.pc.in" "${PROJECT_BINARY_DIR}/rollkin.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/rollkin.pc" DESTINATION "${ROLLKIN_INSTALL_PKGCONFIGDIR}")

install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" "${PROJECT_SOURCE_DIR}/README.md"
        DESTINATION "${CMAKE_INSTALL_DOCDIR}")

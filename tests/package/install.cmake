# Usage: cmake -DBUILD_DIR= -DPREFIX= -DSOURCE_DIR= -DCMAKEDIR= -DPKGCONFIGDIR= -DINCLUDEDIR=
#              -DDOCDIR= [-DCONFIG=] -P install.cmake
# Installs the build tree into a fresh PREFIX and checks what landed there.
file(REMOVE_RECURSE "${PREFIX}")
set(_config_args "")
if(CONFIG)
  set(_config_args --config "${CONFIG}")
endif()
execute_process(
  COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" ${_config_args}
  COMMAND_ERROR_IS_FATAL ANY)

set(_expected
  "${CMAKEDIR}/rollkinConfig.cmake"
  "${CMAKEDIR}/rollkinConfigVersion.cmake"
  "${CMAKEDIR}/rollkinTargets.cmake"
  "${PKGCONFIGDIR}/rollkin.pc")
file(GLOB_RECURSE _headers RELATIVE "${SOURCE_DIR}/include" "${SOURCE_DIR}/include/rollkin/*.hpp")
if(NOT _headers)
  message(FATAL_ERROR "no headers found under ${SOURCE_DIR}/include/rollkin")
endif()
foreach(_h IN LISTS _headers)
  list(APPEND _expected "${INCLUDEDIR}/${_h}")
endforeach()
list(APPEND _expected "${DOCDIR}/LICENSE" "${DOCDIR}/README.md")
foreach(_f IN LISTS _expected)
  if(NOT EXISTS "${PREFIX}/${_f}")
    message(FATAL_ERROR "missing from the install: ${_f}")
  endif()
endforeach()

# Nothing but headers under include/, and no absolute build/source paths in the metadata.
file(GLOB_RECURSE _installed_includes RELATIVE "${PREFIX}/${INCLUDEDIR}" "${PREFIX}/${INCLUDEDIR}/*")
foreach(_f IN LISTS _installed_includes)
  if(NOT _f MATCHES "^rollkin/.*\\.hpp$")
    message(FATAL_ERROR "unexpected file installed under ${INCLUDEDIR}: ${_f}")
  endif()
endforeach()
foreach(_f "${CMAKEDIR}/rollkinConfig.cmake" "${CMAKEDIR}/rollkinTargets.cmake"
           "${PKGCONFIGDIR}/rollkin.pc")
  file(READ "${PREFIX}/${_f}" _text)
  foreach(_dir "${BUILD_DIR}" "${SOURCE_DIR}")
    string(FIND "${_text}" "${_dir}" _pos)
    if(NOT _pos EQUAL -1)
      message(FATAL_ERROR "${_f} refers to ${_dir}")
    endif()
  endforeach()
endforeach()
list(LENGTH _expected _n)
message(STATUS "installed into ${PREFIX}; ${_n} expected files present")

# The Python module `rollkin` (pybind11): built when Debian's python3 with numpy and pybind11 are
# there (ROLLKIN_BUILD_PYTHON), staged in <build>/python/rollkin for the tests, installed into the
# prefix's site-packages (ROLLKIN_PYTHON_INSTALL_DIR, install component `python`).
find_program(ROLLKIN_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ROLLKIN_SYSTEM_PYTHON)
  find_program(ROLLKIN_SYSTEM_PYTHON NAMES python3)
endif()
if(ROLLKIN_SYSTEM_PYTHON)
  execute_process(COMMAND ${ROLLKIN_SYSTEM_PYTHON} -c "import numpy" RESULT_VARIABLE _rollkin_no_numpy
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT ROLLKIN_SYSTEM_PYTHON OR NOT _rollkin_no_numpy EQUAL 0)
  message(STATUS "rollkin: no python3 with numpy, the Python module is not built")
  return()
endif()
set(Python_EXECUTABLE "${ROLLKIN_SYSTEM_PYTHON}")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "rollkin: no pybind11 (Debian: pybind11-dev), the Python module is not built")
  return()
endif()

set(_rollkin_py_stage "${CMAKE_CURRENT_BINARY_DIR}/rollkin")
set(_rollkin_py_files __init__.py yade.py)
# NO_EXTRAS: no LTO (the link would cost more than the whole compile) and no strip.
pybind11_add_module(rollkin_python MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(rollkin_python PRIVATE rollkin::rollkin)
# the driver's measuring half and table (statistics.hpp), as rollkin-analyze uses them
target_include_directories(rollkin_python PRIVATE "${PROJECT_SOURCE_DIR}/examples/dem")
target_compile_options(rollkin_python PRIVATE -fno-math-errno)
set_target_properties(rollkin_python PROPERTIES OUTPUT_NAME _rollkin
                      LIBRARY_OUTPUT_DIRECTORY "${_rollkin_py_stage}")
set(_rollkin_py_staged "")
foreach(_f IN LISTS _rollkin_py_files)
  add_custom_command(OUTPUT "${_rollkin_py_stage}/${_f}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/rollkin/${_f}" "${_rollkin_py_stage}/${_f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rollkin/${_f}")
  list(APPEND _rollkin_py_staged "${_rollkin_py_stage}/${_f}")
endforeach()
add_custom_target(rollkin_python_files DEPENDS ${_rollkin_py_staged})
add_dependencies(rollkin_python rollkin_python_files)

if(ROLLKIN_INSTALL)
  execute_process(
    COMMAND ${ROLLKIN_SYSTEM_PYTHON} -c
      "import sysconfig, sys; v = '%d.%d' % sys.version_info[:2]; print('lib/python%s/%s' % (v, 'dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else 'site-packages'))"
    OUTPUT_VARIABLE _rollkin_py_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(ROLLKIN_PYTHON_INSTALL_DIR "${_rollkin_py_dir}" CACHE STRING
      "Where the Python package rollkin is installed (relative to the prefix: Debian's dist-packages)")
  install(TARGETS rollkin_python LIBRARY DESTINATION "${ROLLKIN_PYTHON_INSTALL_DIR}/rollkin" COMPONENT python)
  list(TRANSFORM _rollkin_py_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/rollkin/" OUTPUT_VARIABLE _rollkin_py_src)
  install(FILES ${_rollkin_py_src} DESTINATION "${ROLLKIN_PYTHON_INSTALL_DIR}/rollkin" COMPONENT python)
endif()

if(ROLLKIN_BUILD_TESTS)
  execute_process(COMMAND ${ROLLKIN_SYSTEM_PYTHON} -c "import pytest" RESULT_VARIABLE _rollkin_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(_rollkin_no_pytest EQUAL 0)
    add_test(NAME python.pytest
             COMMAND ${ROLLKIN_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
    find_program(ROLLKIN_YADE NAMES yade)
    if(ROLLKIN_YADE)
      # a small periodic YADE run checked against YADE's own geometry and velocities (seconds)
      add_test(NAME python.yade COMMAND ${ROLLKIN_YADE} -j1 -n -x "${CMAKE_CURRENT_SOURCE_DIR}/tests/yade_check.py"
               WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
      set_tests_properties(python.yade PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
                           FAIL_REGULAR_EXPRESSION "FAILED;Traceback"
                           TIMEOUT 120)
    else()
      message(STATUS "rollkin: no yade (Debian: yade), ctest python.yade is not added")
    endif()
    execute_process(COMMAND ${ROLLKIN_SYSTEM_PYTHON} -c "import lammps" RESULT_VARIABLE _rollkin_no_pylammps
                    OUTPUT_QUIET ERROR_QUIET)
    if(TARGET rollkin_lammps AND _rollkin_no_pylammps EQUAL 0 AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
      # LAMMPS from Python: rollkin.statistics of the gathered atoms and pairs = the in-situ compute
      add_test(NAME python.lammps
               COMMAND ${ROLLKIN_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/examples/lammps_compress.py"
                       $<TARGET_FILE:rollkin_lammps> --check)
      set_tests_properties(python.lammps PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
                           FAIL_REGULAR_EXPRESSION "FAILED;Traceback" TIMEOUT 120)
    endif()
    if(ROLLKIN_INSTALL)
      add_test(NAME python.install
               COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install
                       -DSITE=${ROLLKIN_PYTHON_INSTALL_DIR} -DPYTHON=${ROLLKIN_SYSTEM_PYTHON}
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install.cmake)
    endif()
  else()
    message(STATUS "rollkin: no pytest (Debian: python3-pytest), ctest python.pytest is not added")
  endif()
endif()

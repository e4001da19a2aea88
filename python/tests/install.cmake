# ctest python.install: `cmake --install --component python` into a fresh prefix, then import
# rollkin from there (not from the build tree) and compute one contact.
# cmake -DBUILD_DIR= -DPREFIX= -DSITE= -DPYTHON= -P install.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --component python --prefix "${PREFIX}"
                RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed")
endif()
set(ENV{PYTHONPATH} "${PREFIX}/${SITE}")
execute_process(
  COMMAND "${PYTHON}" -c "
import numpy as np, rollkin, sys
assert rollkin.__file__.startswith(sys.argv[1]), rollkin.__file__
r = rollkin.measures(np.array([[0., 0, 0], [0, 0, 1.5]]), np.array([[0., 0, 0], [1e-3, 0, 0]]),
                     np.array([[0., 0, 0], [0, 2e-3, 0]]), np.array([1., .5]), np.array([[0, 1]]))
assert abs(r.rolling_type3[0, 0] - 2e-3 / 3) < 1e-18, r.rolling_type3
print('imported', rollkin.__file__)" "${PREFIX}"
  WORKING_DIRECTORY "${PREFIX}" RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "the installed rollkin does not import or compute")
endif()

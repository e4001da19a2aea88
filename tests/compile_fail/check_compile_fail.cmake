# Usage: cmake -DBUILD_DIR=<dir> -DTARGET=<target> -DSOURCE=<file.cpp> [-DCONFIG=<cfg>] -P <this>
# Passes only if building TARGET fails AND the compiler output matches every
# "// expect-error: <regex>" line of SOURCE AND none of the "wrong reason" patterns below
# (a typo, a missing header or a missing declaration must not count as the expected failure).
foreach(_var BUILD_DIR TARGET SOURCE)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "check_compile_fail: ${_var} is not set")
  endif()
endforeach()

file(STRINGS "${SOURCE}" _expect_lines REGEX "^// expect-error: ")
if(NOT _expect_lines)
  message(FATAL_ERROR "${SOURCE} has no '// expect-error: <regex>' line")
endif()

set(_config_args "")
if(CONFIG)
  set(_config_args --config "${CONFIG}")
endif()
execute_process(
  COMMAND "${CMAKE_COMMAND}" --build "${BUILD_DIR}" --target "${TARGET}" ${_config_args}
  RESULT_VARIABLE _rc
  OUTPUT_VARIABLE _out
  ERROR_VARIABLE _out)

if(_rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled, but it must not:\n${_out}")
endif()

set(_wrong_reasons
  "No such file or directory"
  "was not declared in this scope"
  "does not name a type"
  "has not been declared"
  "is not a member of"
  "expected [^\n]* before"
  "undefined reference")
foreach(_re IN LISTS _wrong_reasons)
  if(_out MATCHES "${_re}")
    message(FATAL_ERROR
      "${TARGET} failed to compile for the wrong reason (matched '${_re}'):\n${_out}")
  endif()
endforeach()

foreach(_line IN LISTS _expect_lines)
  string(REGEX REPLACE "^// expect-error: " "" _re "${_line}")
  string(REPLACE "\\n" "\n" _re "${_re}")  # allow \n (newline) in the regex, e.g. [^\n]
  if(NOT _out MATCHES "${_re}")
    message(FATAL_ERROR
      "${TARGET} failed to compile, but the output does not match '${_re}':\n${_out}")
  endif()
  message(STATUS "${TARGET}: failed to compile as expected; matched: ${CMAKE_MATCH_0}")
endforeach()

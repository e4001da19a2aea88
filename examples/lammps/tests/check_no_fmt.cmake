# ctest lammps.no_fmt_symbols: the binaries that load liblammps.so must not need any fmt symbol
# (LAMMPS's fmt lives inside liblammps.so as fmt::v7_lmp; a formatting LAMMPS template called
# with our fmt 9 would leave an undefined fmt::v9 symbol; see compat/fmt/format.h).
#   cmake -DNM=nm -DFILES="a;b" -P check_no_fmt.cmake
foreach(f IN LISTS FILES)
  execute_process(COMMAND ${NM} -DC --undefined-only ${f} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${f}")
  endif()
  string(REGEX MATCHALL "[^\n]*fmt[^\n]*" hits "${out}")
  if(hits)
    string(REPLACE ";" "\n" hits "${hits}")
    message(FATAL_ERROR "${f} needs fmt symbols:\n${hits}")
  endif()
  string(REGEX MATCHALL "LAMMPS_NS::[^\n]*" lmp "${out}")
  list(LENGTH lmp n)
  message(STATUS "${f}: no undefined fmt symbol (${n} undefined LAMMPS_NS symbols, all fmt-free)")
endforeach()

# ctest analyze.cli: rollkin-analyze run as a user would, on two touching disks (generic CSV),
# checking what it prints. cmake -DANALYZE=<rollkin-analyze> -DWORK=<folder> -P cli.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/p.csv" "id,radius,x,y,vx,vy,omegaz\n1,0.5,1,1,0.1,0,0.2\n2,0.5,1.95,1,0,0,0\n")
file(WRITE "${WORK}/c.csv" "id_p,id_q\n1,2\n")
set(input csv --particles "${WORK}/p.csv" --contacts "${WORK}/c.csv")

function(analyze name)
  execute_process(COMMAND "${ANALYZE}" --out "${WORK}/${name}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit status ${rc}: ${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# --quiet: nothing on stdout or stderr, the files still written.
analyze(quiet --quiet ${input})
if(NOT out STREQUAL "" OR NOT err STREQUAL "")
  message(FATAL_ERROR "--quiet printed:\n${out}${err}")
endif()
if(NOT EXISTS "${WORK}/quiet/table.csv" OR NOT EXISTS "${WORK}/quiet/contacts_csv.csv")
  message(FATAL_ERROR "--quiet wrote no table.csv or contacts_csv.csv")
endif()

# Without it: the table on stdout.
analyze(loud ${input})
if(NOT out MATCHES "Number of contacts, M")
  message(FATAL_ERROR "no table on stdout:\n${out}")
endif()
# A rate analysis says so, and leaves out what a dump cannot know (the strain, q/p0).
if(NOT out MATCHES "Strain rate \\(the dε of the rows below\\)" OR out MATCHES "Vertical strain|Strain increment|Deviator stress")
  message(FATAL_ERROR "the rate table's rows are not labelled as rates:\n${out}")
endif()
# --precision: 17 significant digits by default (every value reads back exactly), fewer on request.
# The overlap 1 - (1.95 - 1) is 0.050000000000000044 in double.
file(READ "${WORK}/loud/contacts_csv.csv" csv17)
if(NOT csv17 MATCHES ",0\\.050000000000000044,")
  message(FATAL_ERROR "the contacts CSV does not hold the overlap to 17 digits:\n${csv17}")
endif()
analyze(short --quiet --precision 6 ${input})
file(READ "${WORK}/short/contacts_csv.csv" csv6)
if(NOT csv6 MATCHES ",0\\.05," OR csv6 MATCHES "0\\.0500000")
  message(FATAL_ERROR "--precision 6 did not shorten the overlap:\n${csv6}")
endif()
execute_process(COMMAND "${ANALYZE}" --out "${WORK}/bad" --precision 18 ${input}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR EXISTS "${WORK}/bad")
  message(FATAL_ERROR "--precision 18 was accepted")
endif()
# Two CSV snapshots (--particles2) --dt apart: increments. p moves 0.01 towards q, so the normal
# deformation increment is -0.01 (to the rounding of 1.01 - 1); without --dt a clear error.
file(WRITE "${WORK}/p2.csv" "id,radius,x,y,vx,vy,omegaz\n1,0.5,1.01,1,0.1,0,0.2\n2,0.5,1.95,1,0,0,0\n")
analyze(two --quiet ${input} --particles2 "${WORK}/p2.csv" --dt 0.1)
file(STRINGS "${WORK}/two/contacts_csv.csv" rows)
list(GET rows 0 head)
list(GET rows 1 row)
string(REPLACE "," ";" head "${head}")
string(REPLACE "," ";" row "${row}")
list(FIND head "def_n" col)
list(GET row ${col} def_n)
if(NOT def_n MATCHES "^-0\\.0(1|0999999999999999[0-9]*|1000000000000000[0-9]*)$")  # -0.01 to rounding
  message(FATAL_ERROR "two snapshots: def_n = ${def_n}, expected -0.01\n${rows}")
endif()
execute_process(COMMAND "${ANALYZE}" --out "${WORK}/two_no_dt" ${input} --particles2 "${WORK}/p2.csv"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "need --dt")
  message(FATAL_ERROR "two CSV snapshots without --dt: exit ${rc}, ${err}")
endif()
# A general cell (--cell, --cell-rate: YADE's hSize sheared through H[2,0], and velGrad * prevHSize):
# q's image at x + H m moving at v + Hdot m gives the same row as q placed there without a cell.
file(WRITE "${WORK}/g.csv" "id,radius,x,y,z,vx,vy,vz,omegax,omegay,omegaz\n"
           "1,0.5,0.25,1,1,0.1,0,0,0,0,1\n2,0.4,3.75,1,1,0,0.2,0,1,0,0\n")
file(WRITE "${WORK}/gc.csv" "id_p,id_q,ix,iy,iz\n2,1,1,0,0\n")
file(WRITE "${WORK}/s.csv" "id,radius,x,y,z,vx,vy,vz,omegax,omegay,omegaz\n"
           "1,0.5,4.25,1,1.5,0.2,0,0.2,0,0,1\n2,0.4,3.75,1,1,0,0.2,0,1,0,0\n")
file(WRITE "${WORK}/sc.csv" "id_p,id_q\n2,1\n")
analyze(cell --quiet --cell-rate 0.1 0 0 0 0 0 0.2 0 0
        csv --particles "${WORK}/g.csv" --contacts "${WORK}/gc.csv" --cell 4 0 0 0 4 0 0.5 0 4 --periodic xyz)
analyze(shifted --quiet csv --particles "${WORK}/s.csv" --contacts "${WORK}/sc.csv")
file(STRINGS "${WORK}/cell/contacts_csv.csv" cell_rows)
file(STRINGS "${WORK}/shifted/contacts_csv.csv" shifted_rows)
list(GET cell_rows 1 a)
list(GET shifted_rows 1 b)
string(REGEX REPLACE "^2,1,1,0,0," "" a "${a}")  # the image columns
string(REGEX REPLACE "^2,1,0,0,0," "" b "${b}")
if(NOT a STREQUAL b OR a STREQUAL "")
  message(FATAL_ERROR "--cell: the row differs from q placed at its image\n${a}\n${b}")
endif()
# A subcommand's option before the subcommand: a hint where it goes, nothing written.
execute_process(COMMAND "${ANALYZE}" --out "${WORK}/early" --particles "${WORK}/p.csv" csv
                        --contacts "${WORK}/c.csv"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--particles is an option of the subcommand \\('csv'\\): put it after the subcommand's name"
   OR EXISTS "${WORK}/early")
  message(FATAL_ERROR "an option before its subcommand: exit ${rc}, ${err}")
endif()
message(STATUS "analyze.cli: passed")

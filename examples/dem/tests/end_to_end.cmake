# End-to-end smoke test of the README's main job at the smallest size: the driver's tiny preset
# (2D and 3D), then the figure script on its output. Fails if either exits non-zero or if an
# expected output file is missing or empty.
#   cmake -DDEM=<driver> -DPYTHON=<python3 with matplotlib> -DSCRIPT=<plot_figures.py>
#         -DOUT=<fresh folder> -P end_to_end.cmake
foreach(v DEM PYTHON SCRIPT OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "end_to_end.cmake: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${DEM}" --preset tiny --threads 1 --out "${OUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "driver failed (${rc}):\n${out}\n${err}")
endif()
string(FIND "${out}" "Table 1" t1)
string(FIND "${out}" "Table 2" t2)
if(t1 LESS 0 OR t2 LESS 0)
  message(FATAL_ERROR "the driver did not print Tables 1 and 2:\n${out}")
endif()
execute_process(COMMAND "${PYTHON}" "${SCRIPT}" "${OUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE pout ERROR_VARIABLE perr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "plot_figures.py failed (${rc}):\n${pout}\n${perr}")
endif()
set(expected
    fig3_stress_volume.png
    2d/table.csv 2d/table.md 2d/history.csv 2d/states.pvd 2d/contacts_peak.csv
    2d/fig3_stress_volume.png 2d/fig4a_rolling_histogram_peak.png
    2d/fig4b_rolling_vs_orientation.png 2d/fig5_rolling_arrows_peak.png 2d/fig5_stats.txt
    3d/table.csv 3d/table.md 3d/history.csv 3d/states.pvd 3d/contacts_peak.csv
    3d/fig3_stress_volume.png 3d/fig4a_rolling_histogram_peak.png
    3d/fig4b_rolling_vs_orientation.png)
foreach(f IN LISTS expected)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "missing output ${OUT}/${f}")
  endif()
  file(SIZE "${OUT}/${f}" size)
  if(size EQUAL 0)
    message(FATAL_ERROR "empty output ${OUT}/${f}")
  endif()
endforeach()
file(READ "${OUT}/2d/fig5_stats.txt" stats)
string(FIND "${stats}" "coherence" has)
if(has LESS 0)
  message(FATAL_ERROR "fig5_stats.txt lacks the coherence line:\n${stats}")
endif()
message(STATUS "end-to-end tiny run and figures: ok")

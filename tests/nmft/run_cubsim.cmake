# Shared by the world-run scripts: runs cubsim with the given arguments into a fresh ${OUT},
# fails with its output when the run fails, and leaves the JSON report text in `report`.
macro(run_cubsim_for_report)
  file(REMOVE_RECURSE ${OUT})
  execute_process(COMMAND ${CUBSIM} run ${WORLD} ${ARGN} --report ${OUT}/r.json --output ${OUT}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "cubsim run failed (${status}):\n${out}\n${err}")
  endif()
  file(READ ${OUT}/r.json report)
endmacro()

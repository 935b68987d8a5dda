# run_world(WORLD ARG...): runs `cubsim run WORLD ARG... --report OUT/r.json --output OUT` from the
# repository root in a fresh OUT, fails the test on a non-zero exit, and leaves the report's
# text in `report` for the caller.
macro(run_world world)
  file(REMOVE_RECURSE ${OUT})
  execute_process(COMMAND ${CUBSIM} run ${world} ${ARGN} --report ${OUT}/r.json --output ${OUT}
                  WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "cubsim run failed (${status}):\n${out}\n${err}")
  endif()
  file(READ ${OUT}/r.json report)
endmacro()

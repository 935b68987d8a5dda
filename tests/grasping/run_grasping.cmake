# Shared by the grasping world runs: runs cubsim on ${WORLD} with the given arguments into a
# fresh ${OUT}, fails with its output when the run fails, and leaves the report text in `report`.
macro(run_grasping_world WORLD)
  file(REMOVE_RECURSE ${OUT})
  file(MAKE_DIRECTORY ${OUT})
  execute_process(COMMAND ${CUBSIM} run ${SOURCE}/worlds/${WORLD} ${ARGN} --report ${OUT}/r.json
                          --output ${OUT}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "cubsim run ${WORLD} failed (${status}):\n${out}\n${err}")
  endif()
  file(READ ${OUT}/r.json report)
endmacro()

# Fails unless the number `value` is at least `floor`.
function(expect_at_least what value floor)
  if(value LESS floor)
    message(FATAL_ERROR "${what} = ${value}, expected at least ${floor}")
  endif()
endfunction()

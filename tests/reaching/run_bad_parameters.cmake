# Broken parameters and model files stop the run with a message that names them.
function(expect_refusal message)
  execute_process(COMMAND ${CUBSIM} run worlds/reaching_eval.world.xml --steps 10 ${ARGN}
                          --output ${OUT}
                  WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 60)
  if(status EQUAL 0)
    message(FATAL_ERROR "the run with ${ARGN} succeeded; it must be refused")
  endif()
  string(FIND "${out}${err}" "${message}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the run with ${ARGN} did not say '${message}':\n${out}\n${err}")
  endif()
endfunction()
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
expect_refusal("use right or left" --set reaching.arm=middle)
expect_refusal("does not exist" --set reaching.model=${OUT}/missing.model)
file(WRITE ${OUT}/garbage.model "this is not a model")
expect_refusal("garbage.model" --set reaching.model=${OUT}/garbage.model)
expect_refusal("must be positive" --set reaching.ref_speed=-3)
expect_refusal("needs 5 values" --set "reaching.home=1 2 3")
expect_refusal("use ground_truth or vision" --set reaching_eval.target_source=psychic)

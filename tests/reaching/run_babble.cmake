# A short ground-truth babbling run writes its samples, trains, saves a model and the plots.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CUBSIM} run worlds/reaching_babble.world.xml --set babble.postures=40
                        --set babble.train_size=25 --set babble.iterations=50
                        --set babble.model=${OUT}/right.model
                        --report ${OUT}/r.json --output ${OUT}
                WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cubsim run failed (${status}):\n${out}\n${err}")
endif()
file(READ ${OUT}/r.json report)
string(JSON samples GET ${report} metrics babble samples)
string(JSON rmse GET ${report} metrics babble test_rmse)
if(NOT samples EQUAL 40)
  message(FATAL_ERROR "expected 40 samples from 40 postures, got ${samples}")
endif()
if(rmse GREATER 0.5)
  message(FATAL_ERROR "test RMSE ${rmse} after training is no better than chance")
endif()
foreach(f right.model babbling_ground_truth.csv reaching_rmse.png reaching_joints.png)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "no ${f} in ${OUT}")
  endif()
endforeach()

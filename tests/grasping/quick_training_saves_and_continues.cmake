# Training from random weights (the cube alone, its first attempt on the table top in the
# reached pose) writes a versioned model file that the next run loads and
# continues (attempts_trained adds up), with the attempt log and both training plots.
include(${CMAKE_CURRENT_LIST_DIR}/run_grasping.cmake)
set(model ${OUT}/../quick_training.model)
file(REMOVE ${model})
run_grasping_world(grasping_train.world.xml --set grasping.model=${model}
                   --set grasping_train.attempts=2 --set grasping_train.objects=cube
                   --set grasping_train.lying_objects=)
if(NOT EXISTS ${model})
  message(FATAL_ERROR "training wrote no model file ${model}")
endif()
file(READ ${model} magic LIMIT 8 HEX)
if(NOT magic STREQUAL "43534e4e4d4f444c")  # "CSNNMODL"
  message(FATAL_ERROR "${model} is not an nnkit model file (starts with '${magic}')")
endif()
run_grasping_world(grasping_train.world.xml --set grasping.model=${model}
                   --set grasping_train.attempts=1 --set grasping_train.objects=cube
                   --set grasping_train.lying_objects=)
foreach(file attempts.csv reward_per_attempt.png objects_used_grabbed_lost.png)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "training wrote no ${file} into ${OUT}")
  endif()
endforeach()
string(JSON trained GET ${report} metrics grasping attempts_trained)
if(NOT trained EQUAL 3)
  message(FATAL_ERROR "after 2 + 1 attempts the model says attempts_trained = ${trained}")
endif()

file(REMOVE ${model})

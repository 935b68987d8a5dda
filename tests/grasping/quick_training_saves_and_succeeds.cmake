# Training from random weights writes a versioned model file that the next run loads and
# continues (attempts_trained adds up); training on from the shipped model keeps grasping the cube.
include(${CMAKE_CURRENT_LIST_DIR}/run_grasping.cmake)
set(model ${OUT}/../quick_training.model)
file(REMOVE ${model})
run_grasping_world(grasping_train.world.xml --set grasping.model=${model}
                   --set grasping_train.attempts=2 --set grasping_train.objects=cube)
if(NOT EXISTS ${model})
  message(FATAL_ERROR "training wrote no model file ${model}")
endif()
file(READ ${model} magic LIMIT 8)
if(NOT magic STREQUAL "CSNNMODL")
  message(FATAL_ERROR "${model} is not an nnkit model file (starts with '${magic}')")
endif()
run_grasping_world(grasping_train.world.xml --set grasping.model=${model}
                   --set grasping_train.attempts=1 --set grasping_train.objects=cube)
string(JSON trained GET ${report} metrics grasping attempts_trained)
if(NOT trained EQUAL 3)
  message(FATAL_ERROR "after 2 + 1 attempts the model says attempts_trained = ${trained}")
endif()

# Exploring around the trained network still grasps the cube at most positions.
file(COPY_FILE ${SOURCE}/models/grasping_right.model ${model})
run_grasping_world(grasping_train.world.xml --set grasping.model=${model}
                   --set grasping_train.attempts=4 --set grasping_train.objects=cube)
string(JSON rate GET ${report} metrics grasping_train cube success_rate)
expect_at_least("cube success_rate while training on" ${rate} 0.75)
file(REMOVE ${model})

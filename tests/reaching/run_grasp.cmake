# Reach and grasp on the table with the shipped reaching and grasping models: the cube must
# rise with the hand when the arm lifts (two of three, measured 6 of 6 in
# worlds/reaching_grasp.world.xml).
include(${CMAKE_CURRENT_LIST_DIR}/run_world.cmake)
run_world(worlds/reaching_grasp.world.xml --set reaching_eval.trials=3)
string(JSON trials GET ${report} metrics reaching_eval trials)
string(JSON lifted GET ${report} metrics reaching_eval lifted_rate)
string(JSON median GET ${report} metrics reaching_eval hand_error_median_m)
if(NOT trials EQUAL 3)
  message(FATAL_ERROR "expected 3 reach-and-grasp trials, got ${trials}")
endif()
if(lifted LESS 0.66)
  message(FATAL_ERROR "the cube was lifted in a fraction ${lifted} of the grasps (want 2 of 3)")
endif()
if(median GREATER 0.02)
  message(FATAL_ERROR "median hand point to cube centre ${median} m is above 0.02 m")
endif()

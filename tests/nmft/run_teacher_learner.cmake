# Runs the teacher-learner world on 16 of the 112 actions and checks that the learner names
# every action and imitates each posture within 2 degrees (the issue's goal).
include(${CMAKE_CURRENT_LIST_DIR}/run_cubsim.cmake)
run_cubsim_for_report(--set teacher.actions=16 --duration 100)
string(JSON tested GET ${report} metrics teacher tested)
string(JSON worst GET ${report} metrics teacher imitation_max_error_deg)
string(JSON named GET ${report} metrics teacher named_fraction)
string(JSON observed GET ${report} metrics learner observations)
if(NOT tested EQUAL 16 OR NOT observed EQUAL 16)
  message(FATAL_ERROR "tested ${tested} and observed ${observed} actions, not 16")
endif()
if(worst GREATER 2.0 OR NOT named EQUAL 1)
  message(FATAL_ERROR "imitation error ${worst} deg (goal <= 2), named ${named} (goal 1)")
endif()

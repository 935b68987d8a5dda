# The task sequencer (thesis section 6.5.2): heard command + selected goal -> attend, reach,
# grasp, carry to the basket, release, home. Shares the command vocabulary with goal_selection.
add_library(task_sequence STATIC task_sequence.cpp)
target_include_directories(task_sequence PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(task_sequence PUBLIC cubsim_enactive_core)
set_target_properties(task_sequence PROPERTIES POSITION_INDEPENDENT_CODE ON)

cubsim_add_plugin(task_sequencer task_sequencer_plugin.cpp)
target_link_libraries(task_sequencer PRIVATE task_sequence nlohmann_json::nlohmann_json)

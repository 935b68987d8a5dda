add_executable(reaching_tests files_test.cpp hand_finder_test.cpp outlier_filter_test.cpp
                              training_test.cpp)
target_link_libraries(reaching_tests PRIVATE cubsim_reaching_core GTest::gtest_main)
gtest_discover_tests(reaching_tests PROPERTIES LABELS reaching)

# The plugins through the real host, from the repository root (model paths are relative to it):
# each test runs one script (run_<script>.cmake) with its own output folder.
function(add_world_test name script)
  add_test(NAME reaching.${name}
           COMMAND ${CMAKE_COMMAND} -DCUBSIM=$<TARGET_FILE:cubsim> -DROOT=${CMAKE_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${script}_run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_${script}.cmake)
  set_tests_properties(reaching.${name} PROPERTIES LABELS "reaching;integration")
endfunction()
if(TARGET cubsim AND TARGET reaching AND TARGET reaching_eval AND TARGET icub_control)
  add_world_test(eval_world_reaches_objects eval)
  add_world_test(bad_parameters_are_refused bad_parameters)
endif()
if(TARGET cubsim AND TARGET reaching AND TARGET reaching_eval AND TARGET grasping)
  add_world_test(grasp_world_lifts_the_cube grasp)
endif()
if(TARGET cubsim AND TARGET reaching_babble AND TARGET icub_control)
  add_world_test(babbling_world_records_and_trains babble)
endif()
if(TARGET cubsim AND TARGET reaching_babble AND TARGET icub_control AND TARGET camera_osmesa)
  add_world_test(vision_babbling_finds_the_hand babble_vision)
endif()

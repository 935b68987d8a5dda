add_executable(reaching_tests files_test.cpp hand_finder_test.cpp outlier_filter_test.cpp
                              training_test.cpp)
target_link_libraries(reaching_tests PRIVATE cubsim_reaching_core GTest::gtest_main)
gtest_discover_tests(reaching_tests PROPERTIES LABELS reaching)

# The plugins through the real host, from the repository root (model paths are relative to it).
if(TARGET cubsim AND TARGET reaching AND TARGET reaching_eval AND TARGET icub_control)
  add_test(NAME reaching.eval_world_reaches_objects
           COMMAND ${CMAKE_COMMAND} -DCUBSIM=$<TARGET_FILE:cubsim> -DROOT=${CMAKE_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/eval_run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_eval.cmake)
  add_test(NAME reaching.bad_parameters_are_refused
           COMMAND ${CMAKE_COMMAND} -DCUBSIM=$<TARGET_FILE:cubsim> -DROOT=${CMAKE_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad_run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_parameters.cmake)
  set_tests_properties(reaching.eval_world_reaches_objects reaching.bad_parameters_are_refused
                       PROPERTIES LABELS "reaching;integration")
endif()
if(TARGET cubsim AND TARGET reaching AND TARGET reaching_eval AND TARGET grasping)
  add_test(NAME reaching.grasp_world_lifts_the_cube
           COMMAND ${CMAKE_COMMAND} -DCUBSIM=$<TARGET_FILE:cubsim> -DROOT=${CMAKE_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/grasp_run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_grasp.cmake)
  set_tests_properties(reaching.grasp_world_lifts_the_cube PROPERTIES LABELS "reaching;integration")
endif()
if(TARGET cubsim AND TARGET reaching_babble AND TARGET icub_control)
  add_test(NAME reaching.babbling_world_records_and_trains
           COMMAND ${CMAKE_COMMAND} -DCUBSIM=$<TARGET_FILE:cubsim> -DROOT=${CMAKE_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/babble_run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_babble.cmake)
  set_tests_properties(reaching.babbling_world_records_and_trains PROPERTIES LABELS "reaching;integration")
endif()
if(TARGET cubsim AND TARGET reaching_babble AND TARGET icub_control AND TARGET camera_osmesa)
  add_test(NAME reaching.vision_babbling_finds_the_hand
           COMMAND ${CMAKE_COMMAND} -DCUBSIM=$<TARGET_FILE:cubsim> -DROOT=${CMAKE_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/babble_vision_run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_babble_vision.cmake)
  set_tests_properties(reaching.vision_babbling_finds_the_hand PROPERTIES LABELS "reaching;integration")
endif()

add_executable(grasping_tests finger_stop_rule_test.cpp grasp_policy_test.cpp placement_test.cpp)
target_link_libraries(grasping_tests PRIVATE cubsim_grasping_core GTest::gtest_main)
gtest_discover_tests(grasping_tests PROPERTIES LABELS grasping)

# The plugins through the real host, on the real worlds, from the repository root (where the
# worlds find models/).
if(TARGET cubsim AND TARGET grasping AND TARGET grasp_experiment AND TARGET physics_ode
   AND TARGET icub_control)
  foreach(check eval_holds_carries_and_releases quick_training_saves_and_continues
                broken_input_is_refused)
    add_test(NAME grasping.${check}
             COMMAND ${CMAKE_COMMAND}
               -DCUBSIM=$<TARGET_FILE:cubsim>
               -DSOURCE=${CMAKE_SOURCE_DIR}
               -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${check}
               -P ${CMAKE_CURRENT_SOURCE_DIR}/${check}.cmake
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(grasping.${check} PROPERTIES LABELS "grasping;integration")
  endforeach()
endif()

add_executable(nmft_tests
  lexicon_test.cpp
  modelling_fields_test.cpp
  simulations_test.cpp
  teacher_robot_test.cpp)
target_link_libraries(nmft_tests PRIVATE cubsim_nmft_core GTest::gtest_main)
gtest_discover_tests(nmft_tests PROPERTIES LABELS nmft)

# The plugin through the real host: a world run must produce the report and the plot.
if(TARGET cubsim AND TARGET nmft)
  add_test(NAME nmft.world_run_reports_simulation_2
           COMMAND ${CMAKE_COMMAND}
             -DCUBSIM=$<TARGET_FILE:cubsim>
             -DWORLD=${CMAKE_SOURCE_DIR}/worlds/nmft.world.xml
             -DOUT=${CMAKE_CURRENT_BINARY_DIR}/world_run
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_world.cmake)
  set_tests_properties(nmft.world_run_reports_simulation_2 PROPERTIES LABELS "nmft;integration")

  add_test(NAME nmft.batch_simulation_1_finds_four_then_five_models
           COMMAND ${CMAKE_COMMAND}
             -DCUBSIM=$<TARGET_FILE:cubsim>
             -DWORLD=${CMAKE_SOURCE_DIR}/worlds/nmft.world.xml
             -DOUT=${CMAKE_CURRENT_BINARY_DIR}/batch_simulation_1
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_batch_simulation_1.cmake)
  set_tests_properties(nmft.batch_simulation_1_finds_four_then_five_models
                       PROPERTIES LABELS "nmft;integration" TIMEOUT 120)
endif()

if(TARGET cubsim AND TARGET nmft_imitation AND TARGET physics_ode)
  add_test(NAME nmft.teacher_learner_names_and_imitates
           COMMAND ${CMAKE_COMMAND}
             -DCUBSIM=$<TARGET_FILE:cubsim>
             -DWORLD=${CMAKE_SOURCE_DIR}/worlds/teacher_learner.world.xml
             -DOUT=${CMAKE_CURRENT_BINARY_DIR}/teacher_learner_run
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_teacher_learner.cmake)
  set_tests_properties(nmft.teacher_learner_names_and_imitates PROPERTIES LABELS "nmft;integration")
endif()

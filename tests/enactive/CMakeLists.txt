add_executable(enactive_tests commands_test.cpp goal_network_test.cpp task_sequence_test.cpp
                              scene_layout_test.cpp)
target_link_libraries(enactive_tests PRIVATE task_sequence enactive_eval_core GTest::gtest_main)
gtest_discover_tests(enactive_tests PROPERTIES LABELS enactive)

# Tests of the enactive experiment: the command vocabulary, goal selection, the task sequencer's
# state machine, the experimenter's layouts and ground truth; and the plugins through the real
# host on the grounding world (which needs the shipped models in models/).
add_executable(enactive_tests commands_test.cpp goal_network_test.cpp heard_pbs_test.cpp
                              task_sequence_test.cpp scene_layout_test.cpp)
target_link_libraries(enactive_tests PRIVATE task_sequence enactive_eval_core GTest::gtest_main)
gtest_discover_tests(enactive_tests PROPERTIES LABELS enactive)

add_executable(enactive_model_tests shipped_model_test.cpp)
target_link_libraries(enactive_model_tests PRIVATE cubsim_enactive_core cubsim_speech_core
                      GTest::gtest_main)
target_compile_definitions(enactive_model_tests PRIVATE SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(enactive_model_tests PROPERTIES LABELS enactive)

add_executable(enactive_run_tests enactive_run_test.cpp)
target_link_libraries(enactive_run_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(enactive_run_tests PRIVATE
  CUBSIM_EXE="env -u DISPLAY $<TARGET_FILE:cubsim>"
  CUBSIM_WORLDS_DIR="${CMAKE_SOURCE_DIR}/worlds"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(enactive_run_tests cubsim physics_ode icub_control camera_osmesa vision
                 microphone speech goal_selection task_sequencer enactive_eval)
gtest_discover_tests(enactive_run_tests TEST_PREFIX "enactive." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 LABELS "enactive;integration"
                     WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The trainer refuses strides that do not pair with its recordings, naming both counts.
add_test(NAME enactive.goal_selection_train_refuses_unpaired_strides
  COMMAND goal_selection_train --speech-model ${CMAKE_SOURCE_DIR}/models/commands.speech-model
          --objects ${CMAKE_SOURCE_DIR}/plugins/goal_selection/data/enactive_vision_objects.csv
                    ${CMAKE_SOURCE_DIR}/plugins/goal_selection/data/enactive_vision_objects_random.csv
          --stride 4 40 7 --model ${CMAKE_CURRENT_BINARY_DIR}/unpaired.model)
set_tests_properties(enactive.goal_selection_train_refuses_unpaired_strides PROPERTIES
  LABELS enactive PASS_REGULAR_EXPRESSION "one --stride for every --objects file.*2 files, 3 strides")

# The shipped heard PBs are what the shipped speech model infers (espeak-ng says one training
# voice's 28 commands again; about 3 s).
add_test(NAME enactive.heard_pbs_match_the_speech_model
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/heard_pbs_match_the_speech_model.sh
          $<TARGET_FILE:speech_corpus> $<TARGET_FILE:goal_selection_pbs> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/heard_pbs_scratch)
set_tests_properties(enactive.heard_pbs_match_the_speech_model PROPERTIES LABELS enactive
  PASS_REGULAR_EXPRESSION "the shipped heard PBs are the speech model's")

# Bad input to the heard-PB tools names what is wrong.
add_test(NAME enactive.goal_selection_pbs_names_a_missing_corpus
  COMMAND goal_selection_pbs --speech-model ${CMAKE_SOURCE_DIR}/models/commands.speech-model
          --corpus ${CMAKE_CURRENT_BINARY_DIR}/no_such_corpus --out ${CMAKE_CURRENT_BINARY_DIR}/x.csv)
set_tests_properties(enactive.goal_selection_pbs_names_a_missing_corpus PROPERTIES
  LABELS enactive PASS_REGULAR_EXPRESSION "goal_selection_pbs: .*no_such_corpus")
add_test(NAME enactive.goal_selection_train_names_a_broken_heard_pbs_file
  COMMAND goal_selection_train --speech-model ${CMAKE_SOURCE_DIR}/models/commands.speech-model
          --objects ${CMAKE_SOURCE_DIR}/plugins/goal_selection/data/enactive_vision_objects.csv
          --heard-pbs ${CMAKE_SOURCE_DIR}/plugins/goal_selection/data/enactive_vision_objects.csv
          --model ${CMAKE_CURRENT_BINARY_DIR}/broken.model)
set_tests_properties(enactive.goal_selection_train_names_a_broken_heard_pbs_file PROPERTIES
  LABELS enactive PASS_REGULAR_EXPRESSION "enactive_vision_objects.csv: the header must be")

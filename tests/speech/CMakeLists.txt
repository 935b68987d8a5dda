add_executable(speech_tests audio_io_test.cpp features_test.cpp speech_model_test.cpp
               spoken_cue_test.cpp utterance_segmenter_test.cpp shipped_model_test.cpp
               shipped_vocabularies_test.cpp espeak_synthesiser_test.cpp
               template_projection_test.cpp rejection_verifier_test.cpp
               phoneme_alignment_test.cpp near_words_test.cpp fraction_interval_test.cpp)
target_link_libraries(speech_tests PRIVATE cubsim_speech_synthesis GTest::gtest_main)
target_compile_definitions(speech_tests PRIVATE CUBSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(speech_tests PROPERTIES LABELS speech)

# The whole chain through the real host: a small corpus from espeak-ng, the evaluation world
# (shortened training), then the microphone and speech plugins hearing a scheduled word, and
# the shipped commands model hearing a command the microphone speaks.
if(TARGET cubsim AND TARGET speech_eval AND TARGET speech_corpus)
  add_test(NAME speech.world_runs_train_evaluate_and_hear
           COMMAND ${CMAKE_COMMAND}
             -DCUBSIM=$<TARGET_FILE:cubsim>
             -DCORPUS_TOOL=$<TARGET_FILE:speech_corpus>
             -DEVAL_WORLD=${CMAKE_SOURCE_DIR}/worlds/speech_eval.world.xml
             -DLISTEN_WORLD=${CMAKE_SOURCE_DIR}/worlds/speech_listen.world.xml
             -DOUT=${CMAKE_CURRENT_BINARY_DIR}/world_run
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_worlds.cmake)
  set_tests_properties(speech.world_runs_train_evaluate_and_hear PROPERTIES
                       LABELS "speech;integration" TIMEOUT 240)
  add_test(NAME speech.microphone_says_a_command_the_speech_plugin_hears
           COMMAND ${CMAKE_COMMAND}
             -DCUBSIM=$<TARGET_FILE:cubsim>
             -DLISTEN_WORLD=${CMAKE_SOURCE_DIR}/worlds/speech_listen.world.xml
             -DOUT=${CMAKE_CURRENT_BINARY_DIR}/say_run
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_say.cmake)
  set_tests_properties(speech.microphone_says_a_command_the_speech_plugin_hears PROPERTIES
                       LABELS "speech;integration" TIMEOUT 120
                       WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()

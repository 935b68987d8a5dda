# Goal selection (thesis section 6.5, Figure 59): the command vocabulary of the enactive
# experiment, the 9-15-4 network, its training set and trainer, and the plugin. The vocabulary and
# the object selection rule are shared with the task sequencer (plugins/task_sequencer).
find_package(OpenCV REQUIRED core imgproc imgcodecs)

add_library(cubsim_enactive_core STATIC
  src/commands.cpp
  src/goal_network.cpp
  src/goal_training_data.cpp
  src/heard_pbs.cpp
  src/heard_word.cpp
  src/rmse_plot.cpp
  src/seen_objects.cpp)
target_include_directories(cubsim_enactive_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cubsim_enactive_core PUBLIC cubsim_nnkit
                      PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(cubsim_enactive_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_features(cubsim_enactive_core PUBLIC cxx_std_20)
set_target_properties(cubsim_enactive_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

cubsim_add_plugin(goal_selection src/goal_selection_plugin.cpp)
target_link_libraries(goal_selection PRIVATE cubsim_enactive_core)

# The trainer reads the learned PBs out of the speech model, so it links the speech library
# (plugins/speech, added after this folder; CMake resolves the name when it generates).
add_executable(goal_selection_train tools/goal_selection_train.cpp)
target_link_libraries(goal_selection_train PRIVATE cubsim_enactive_core cubsim_speech_core
                      CLI11::CLI11)

# Hears a corpus's spoken commands with a speech model and records the inferred PBs (the heard
# PBs the trainer learns from and checks on).
add_executable(goal_selection_pbs tools/goal_selection_pbs.cpp)
target_link_libraries(goal_selection_pbs PRIVATE cubsim_enactive_core cubsim_speech_core
                      CLI11::CLI11)

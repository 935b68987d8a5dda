# The enactive experiment's experimenter and judge: says commands (espeak-ng), lays out scenes,
# checks outcomes against the simulator's truth (worlds/enactive*.world.xml).
find_package(OpenCV REQUIRED core imgproc imgcodecs)

add_library(enactive_eval_core STATIC episode_record.cpp ground_truth.cpp scene_layout.cpp
                                      spoken_command.cpp text_command.cpp)
target_include_directories(enactive_eval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(enactive_eval_core PUBLIC cubsim_sdk cubsim_enactive_core Eigen3::Eigen
                      PRIVATE cubsim_speech_synthesis cubsim_speech_core
                              nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(enactive_eval_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(enactive_eval_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

cubsim_add_plugin(enactive_eval enactive_eval_plugin.cpp)
target_link_libraries(enactive_eval PRIVATE enactive_eval_core nlohmann_json::nlohmann_json)

# Tests of plugins/vision: its image processing on synthetic pictures, and the vision plugin in
# the real cubsim executable against the simulator's truth (worlds/vision_eval.world.xml).
add_executable(vision_tests
  roundness_test.cpp
  closed_contour_test.cpp
  colour_classes_test.cpp
  template_tracker_test.cpp
  gaze_controller_test.cpp
  stereo_match_test.cpp
  colour_boundary_test.cpp
  vision_eval_run_test.cpp)
target_link_libraries(vision_tests PRIVATE vision_core GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(vision_tests PRIVATE
  CUBSIM_EXE="env -u DISPLAY $<TARGET_FILE:cubsim>"
  CUBSIM_WORLDS_DIR="${CMAKE_SOURCE_DIR}/worlds"
  CUBSIM_TEST_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(vision_tests cubsim physics_ode icub_control camera_osmesa vision vision_eval
  colour_tracking_eval)
gtest_discover_tests(vision_tests TEST_PREFIX "vision." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 150 LABELS vision)

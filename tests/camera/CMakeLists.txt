# Tests of the eye cameras: camera_osmesa in the real cubsim executable, measured by an
# experiment plugin (camera_probe), and the --record image recorder of the host.
set(CAMERA_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(camera_probe MODULE camera_probe.cpp)
target_link_libraries(camera_probe PRIVATE cubsim_sdk)
set_target_properties(camera_probe PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CAMERA_TEST_PLUGIN_DIR})

find_package(OpenCV REQUIRED COMPONENTS core imgcodecs videoio)
add_executable(camera_tests camera_projection_test.cpp camera_run_test.cpp image_recorder_test.cpp
  rgba_to_rgb_test.cpp)
target_link_libraries(camera_tests PRIVATE cubsim_host_core camera_osmesa_render GTest::gtest_main
  nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core opencv_imgcodecs opencv_videoio)
target_compile_definitions(camera_tests PRIVATE
  CUBSIM_EXE="env -u DISPLAY CUBSIM_PLUGIN_PATH=${CAMERA_TEST_PLUGIN_DIR} $<TARGET_FILE:cubsim>"
  CAMERA_TEST_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(camera_tests cubsim camera_probe camera_osmesa icub_control physics_ode)
gtest_discover_tests(camera_tests TEST_PREFIX "camera." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS camera)

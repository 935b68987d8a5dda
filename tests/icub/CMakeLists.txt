# Tests of the iCub body: the URDF and part map as files, and the robot under icub_control in
# the real cubsim executable (an experiment plugin, icub_probe, drives it and reports figures).
set(ICUB_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(icub_probe MODULE icub_probe.cpp)
target_link_libraries(icub_probe PRIVATE cubsim_sdk)
set_target_properties(icub_probe PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${ICUB_TEST_PLUGIN_DIR})

add_executable(icub_tests icub_urdf_test.cpp icub_behaviour_test.cpp)
target_link_libraries(icub_tests PRIVATE GTest::gtest_main tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
target_compile_definitions(icub_tests PRIVATE
  ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots"
  ICUB_TEST_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds"
  CUBSIM_EXE="CUBSIM_PLUGIN_PATH=${ICUB_TEST_PLUGIN_DIR} $<TARGET_FILE:cubsim>"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(icub_tests cubsim icub_probe icub_control physics_ode)
gtest_discover_tests(icub_tests TEST_PREFIX "icub." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 400 LABELS icub)

add_executable(pick_and_place_tests pick_and_place_test.cpp)
target_link_libraries(pick_and_place_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(pick_and_place_tests PRIVATE
  WORLDS_DIR="${CMAKE_SOURCE_DIR}/worlds"
  CUBSIM_EXE="cd ${CMAKE_SOURCE_DIR} && $<TARGET_FILE:cubsim>"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(pick_and_place_tests cubsim pick_and_place icub_control physics_ode)
gtest_discover_tests(pick_and_place_tests TEST_PREFIX "icub." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 200 LABELS icub)

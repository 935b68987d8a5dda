# Integration tests: the real cubsim executable on real worlds.
set(TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(random_push MODULE random_push.cpp)
target_link_libraries(random_push PRIVATE cubsim_sdk)
set_target_properties(random_push PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR})

add_library(place_object MODULE place_object.cpp)
target_link_libraries(place_object PRIVATE cubsim_sdk)
set_target_properties(place_object PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR})

add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE
  CUBSIM_EXE="CUBSIM_PLUGIN_PATH=${TEST_PLUGIN_DIR} $<TARGET_FILE:cubsim>"
  WORLDS_DIR="${CMAKE_SOURCE_DIR}/worlds"
  TEST_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/worlds"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(cli_tests cubsim random_push place_object)
gtest_discover_tests(cli_tests TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

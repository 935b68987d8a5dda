# Batch tests: the real cubsim executable runs batches of episodes, each in its own process.
set(BATCH_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(seeded_crasher MODULE seeded_crasher.cpp)
target_link_libraries(seeded_crasher PRIVATE cubsim_sdk)
set_target_properties(seeded_crasher PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${BATCH_PLUGIN_DIR})

add_executable(batch_tests batch_test.cpp)
target_include_directories(batch_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration)
# The host core gives the test the random streams the episodes will draw from.
target_link_libraries(batch_tests PRIVATE cubsim_host_core GTest::gtest_main)
target_compile_definitions(batch_tests PRIVATE
  CUBSIM_EXE="env -u DISPLAY CUBSIM_PLUGIN_PATH=${BATCH_PLUGIN_DIR} $<TARGET_FILE:cubsim>"
  WORLDS_DIR="${CMAKE_SOURCE_DIR}/worlds"
  CRASH_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/worlds/crash.world.xml"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(batch_tests cubsim physics_ode seeded_crasher)
gtest_discover_tests(batch_tests TEST_PREFIX "batch." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

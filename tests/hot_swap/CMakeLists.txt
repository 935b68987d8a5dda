# Hot-swap tests: the real cubsim executable swaps copies of a learning test plugin mid-run.
# Each copy of swap_learner is built into its own folder under the same file name, as a
# rebuilt plugin would be: v1 runs first, v2 is a visible change, v3 writes and reads only a
# newer state version (so it refuses v1's state), and not_a_plugin has no entry point.
set(SWAP_PLUGIN_ROOT ${CMAKE_CURRENT_BINARY_DIR})
foreach(spec "v1|1.0.0|1|1" "v2|2.0.0|1|1" "v3|3.0.0|2|2")
  string(REPLACE "|" ";" fields ${spec})
  list(GET fields 0 tag)
  list(GET fields 1 version)
  list(GET fields 2 state_version)
  list(GET fields 3 oldest)
  add_library(swap_learner_${tag} MODULE swap_learner.cpp)
  target_link_libraries(swap_learner_${tag} PRIVATE cubsim_sdk cubsim_nnkit)
  target_compile_definitions(swap_learner_${tag} PRIVATE LEARNER_VERSION="${version}"
                             STATE_VERSION=${state_version} OLDEST_STATE_VERSION=${oldest})
  set_target_properties(swap_learner_${tag} PROPERTIES PREFIX "" OUTPUT_NAME swap_learner
                        LIBRARY_OUTPUT_DIRECTORY ${SWAP_PLUGIN_ROOT}/${tag})
endforeach()
add_library(not_a_plugin MODULE not_a_plugin.cpp)
set_target_properties(not_a_plugin PROPERTIES PREFIX ""
                      LIBRARY_OUTPUT_DIRECTORY ${SWAP_PLUGIN_ROOT}/bad)

add_executable(hot_swap_tests hot_swap_test.cpp)
target_include_directories(hot_swap_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration)
target_link_libraries(hot_swap_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(hot_swap_tests PRIVATE
  CUBSIM_EXE="CUBSIM_PLUGIN_PATH=${SWAP_PLUGIN_ROOT}/v1 $<TARGET_FILE:cubsim>"
  SWAP_PLUGIN_ROOT="${SWAP_PLUGIN_ROOT}"
  PHYSICS_LIBRARY="$<TARGET_FILE:physics_ode>"
  SWAP_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/worlds/learning.world.xml"
  SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_dependencies(hot_swap_tests cubsim physics_ode swap_learner_v1 swap_learner_v2
                 swap_learner_v3 not_a_plugin)
gtest_discover_tests(hot_swap_tests TEST_PREFIX "hot_swap." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300)

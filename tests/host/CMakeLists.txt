add_executable(host_tests port_bus_test.cpp random_stream_test.cpp)
target_link_libraries(host_tests PRIVATE cubsim_host_core GTest::gtest_main)
gtest_discover_tests(host_tests TEST_PREFIX "host." DISCOVERY_TIMEOUT 60)

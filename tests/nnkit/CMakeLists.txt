add_executable(nnkit_tests
  arp_test.cpp
  gradient_check.hpp
  jordan_test.cpp
  mlp_test.cpp
  model_file_test.cpp
  rnnpb_test.cpp
  som_test.cpp)
target_link_libraries(nnkit_tests PRIVATE cubsim_nnkit GTest::gtest_main)
gtest_discover_tests(nnkit_tests PROPERTIES LABELS nnkit)

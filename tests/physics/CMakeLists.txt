# Analytic tests of the ODE backend, driving the built plugin through its C ABI with a small
# in-memory host (harness.cpp), independent of the cubsim executable.
add_executable(physics_ode_tests
  harness.cpp
  scene_builder.cpp
  free_fall_test.cpp
  pendulum_test.cpp
  contact_test.cpp
  joint_control_test.cpp
  robustness_test.cpp
  reproducibility_test.cpp
  ports_test.cpp
  freeze_test.cpp
  self_collide_test.cpp
  rolling_test.cpp
  rest_test.cpp
  iterations_test.cpp
  armature_test.cpp
  effort_limits_test.cpp
  substeps_test.cpp
  step_softness_test.cpp




)
target_link_libraries(physics_ode_tests PRIVATE cubsim_sdk GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(physics_ode_tests PRIVATE
  CUBSIM_PHYSICS_ODE_LIBRARY="$<TARGET_FILE:physics_ode>")
add_dependencies(physics_ode_tests physics_ode)
gtest_discover_tests(physics_ode_tests PROPERTIES LABELS physics)

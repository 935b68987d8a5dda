# The default physics backend: the scene in ODE (double precision, Debian's libode).
cubsim_add_plugin(physics_ode
  physics_ode_plugin.cpp
  ode_world.cpp
  body_set.cpp
  joint_set.cpp
  contact_stage.cpp
  joint_controllers.cpp
  model_ports.cpp
  settings.cpp
  freeze_plan.cpp
  solver_islands.cpp
  solver_log.cpp
  armature.cpp
  effort_limits.cpp
  substep_plan.cpp
  step_softness.cpp)
target_link_libraries(physics_ode PRIVATE PkgConfig::ODE Eigen3::Eigen nlohmann_json::nlohmann_json)

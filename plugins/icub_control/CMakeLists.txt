# The iCub control boards: per-part motor control, skin and inertial ports over the physics
# backend's joint ports.
cubsim_add_plugin(icub_control
  icub_control_plugin.cpp
  motor_map.cpp
  part_controller.cpp
  inertial_sensor.cpp
  hand_skin.cpp)
target_link_libraries(icub_control PRIVATE Eigen3::Eigen)

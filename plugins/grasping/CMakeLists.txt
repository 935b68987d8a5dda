# Touch-driven grasping (thesis section 6.3.2): the network and its helpers are a static library
# so that tests drive them directly; two plugins wrap them for the host.
find_package(OpenCV REQUIRED core imgproc imgcodecs)

add_library(cubsim_grasping_core STATIC
  src/attempt_log.cpp
  src/finger_stop_rule.cpp
  src/grasp_policy.cpp
  src/hand_layout.cpp
  src/hand_signals.cpp
  src/placement.cpp)
target_include_directories(cubsim_grasping_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cubsim_grasping_core PUBLIC cubsim_nnkit CubSim::sdk PRIVATE ${OpenCV_LIBS})
target_include_directories(cubsim_grasping_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_features(cubsim_grasping_core PUBLIC cxx_std_20)
set_target_properties(cubsim_grasping_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The controller: /grasping/command in, finger position commands out.
cubsim_add_plugin(grasping src/grasping_plugin.cpp)
target_link_libraries(grasping PRIVATE cubsim_grasping_core)

# The training and evaluation experiment (worlds/grasping_train.world.xml, grasping_eval).
cubsim_add_plugin(grasp_experiment src/grasp_experiment_plugin.cpp)
target_link_libraries(grasp_experiment PRIVATE cubsim_grasping_core)

# Reaching (thesis section 6.3.1): motor babbling, the 3-10-5 network, its use and its
# evaluation. The maths and the I/O are a static library so that tests drive them directly;
# the plugins wrap them for the host.
find_package(OpenCV REQUIRED core imgproc imgcodecs)

add_library(cubsim_reaching_core STATIC
  src/arm.cpp
  src/arm_state.cpp
  src/babble_sample.cpp
  src/babbling_plan.cpp
  src/hand_finder.cpp
  src/outlier_filter.cpp
  src/plots.cpp
  src/progress.cpp
  src/range.cpp
  src/reaching_model.cpp
  src/scene_limits.cpp
  src/training.cpp)
target_include_directories(cubsim_reaching_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cubsim_reaching_core PUBLIC cubsim_nnkit Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
target_include_directories(cubsim_reaching_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_features(cubsim_reaching_core PUBLIC cxx_std_20)
set_target_properties(cubsim_reaching_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

cubsim_add_plugin(reaching_babble src/babble_plugin.cpp)
target_link_libraries(reaching_babble PRIVATE cubsim_reaching_core)

cubsim_add_plugin(reaching src/reaching_plugin.cpp)
target_link_libraries(reaching PRIVATE cubsim_reaching_core)

cubsim_add_plugin(reaching_eval src/eval_plugin.cpp)
target_link_libraries(reaching_eval PRIVATE cubsim_reaching_core)

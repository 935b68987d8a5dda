# NMFT concept formation (thesis chapter 4). The maths and the simulations are a static
# library so that tests drive them directly; the plugin wraps them for the host.
find_package(OpenCV REQUIRED core imgproc imgcodecs)

add_library(cubsim_nmft_core STATIC
  src/field_plot.cpp
  src/lexicon.cpp
  src/modelling_fields.cpp
  src/simulations.cpp
  src/teacher_robot.cpp)
target_include_directories(cubsim_nmft_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cubsim_nmft_core PUBLIC Eigen3::Eigen PRIVATE ${OpenCV_LIBS})
target_include_directories(cubsim_nmft_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_features(cubsim_nmft_core PUBLIC cxx_std_20)
set_target_properties(cubsim_nmft_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

cubsim_add_plugin(nmft src/nmft_plugin.cpp)
target_link_libraries(nmft PRIVATE cubsim_nmft_core)

# The teacher–learner imitation experiment (worlds/teacher_learner.world.xml).
cubsim_add_plugin(nmft_imitation src/imitation_plugin.cpp)
target_link_libraries(nmft_imitation PRIVATE cubsim_nmft_core)

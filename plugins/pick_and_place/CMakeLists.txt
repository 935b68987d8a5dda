# The pick-and-place dynamic analysis (thesis section 5.1.4): drives the iCub through a
# keyframed routine, records the actuating torques and plots them like Figures 25-26.
find_package(OpenCV REQUIRED core imgproc imgcodecs)

cubsim_add_plugin(pick_and_place
  pick_and_place_plugin.cpp
  keyframes.cpp
  contact_log.cpp
  torque_plot.cpp)
target_include_directories(pick_and_place SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(pick_and_place PRIVATE ${OpenCV_LIBS})

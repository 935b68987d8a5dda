# Vision: stereo disparity and depth discontinuities, edge segmentation, closed contours,
# roundness, HSV colour classes, template tracking, depth from disparity and vergence, gaze.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d features2d imgcodecs)

# The image processing, also used by the unit tests and the evaluation plugin.
add_library(vision_core STATIC
  colour_classes.cpp
  stereo_rectifier.cpp
  disparity.cpp
  edge_segmentation.cpp
  roundness.cpp
  object_finder.cpp
  stereo_match.cpp
  template_tracker.cpp
  gaze_controller.cpp
  colour_tracker.cpp
  attention_features.cpp
  vision_pipeline.cpp)
set_target_properties(vision_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vision_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(vision_core PUBLIC opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs
                      PRIVATE cubsim_sdk)

cubsim_add_plugin(vision vision_plugin.cpp vision_settings.cpp)
target_link_libraries(vision PRIVATE vision_core cubsim_sdk)

# Compares the vision plugin's output with the simulator's truth (worlds/vision_eval.world.xml).
cubsim_add_plugin(vision_eval vision_eval_plugin.cpp scene_layout.cpp eval_scoring.cpp)
target_link_libraries(vision_eval PRIVATE vision_core cubsim_sdk)

# The colour-tracking experiment: a moving green disc on a screen (worlds/colour_tracking.world.xml).
cubsim_add_plugin(colour_tracking_eval colour_tracking_eval_plugin.cpp moving_target.cpp eval_scoring.cpp)
target_link_libraries(colour_tracking_eval PRIVATE vision_core cubsim_sdk)

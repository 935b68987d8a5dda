# Eye cameras rendered offscreen with OSMesa (software OpenGL: no display, no GPU).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# The drawing code, also used by bench/camera for its bare OSMesa baseline.
add_library(camera_osmesa_render STATIC
  mesh.cpp
  pinhole_camera.cpp
  osmesa_context.cpp
  rgba_to_rgb.cpp
  scene_renderer.cpp
  screen.cpp)
set_target_properties(camera_osmesa_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(camera_osmesa_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(camera_osmesa_render PUBLIC cubsim_sdk PkgConfig::OSMESA Eigen3::Eigen)

cubsim_add_plugin(camera_osmesa camera_osmesa_plugin.cpp screen_feed.cpp)
target_link_libraries(camera_osmesa PRIVATE camera_osmesa_render opencv_core opencv_imgproc
  opencv_imgcodecs opencv_videoio)
target_include_directories(camera_osmesa PRIVATE ${OpenCV_INCLUDE_DIRS})

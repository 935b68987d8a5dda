add_executable(bench_camera camera_bench.cpp bare_osmesa.cpp)
target_link_libraries(bench_camera PRIVATE cubsim_host_core camera_osmesa_render)
target_compile_definitions(bench_camera PRIVATE
  CUBSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CUBSIM_EXE="$<TARGET_FILE:cubsim>")
add_dependencies(bench_camera cubsim camera_osmesa physics_ode icub_control)

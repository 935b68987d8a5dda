add_executable(bench_host_overhead host_overhead.cpp bare_ode.cpp)
target_link_libraries(bench_host_overhead PRIVATE cubsim_host_core PkgConfig::ODE)
target_compile_definitions(bench_host_overhead PRIVATE CUBSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(bench_host_overhead physics_ode)

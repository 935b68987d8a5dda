# The neural-network kit: a static library shared by every learning plugin (Eigen only; the
# SDK's header-only state blobs give its models one versioned binary layout).
add_library(cubsim_nnkit STATIC
  src/activation.cpp
  src/arp.cpp
  src/jordan.cpp
  src/mlp.cpp
  src/model_file.cpp
  src/random.cpp
  src/rnnpb.cpp
  src/serialize.cpp
  src/som.cpp)
add_library(CubSim::nnkit ALIAS cubsim_nnkit)
target_include_directories(cubsim_nnkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cubsim_nnkit PUBLIC Eigen3::Eigen cubsim_sdk)
target_compile_features(cubsim_nnkit PUBLIC cxx_std_20)
# Plugins are shared modules: the kit must be position independent to link into them.
set_target_properties(cubsim_nnkit PROPERTIES POSITION_INDEPENDENT_CODE ON)

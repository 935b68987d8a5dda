# The SDK: the C ABI header, the header-only C++ wrapper and the CMake package.
add_library(cubsim_sdk INTERFACE)
add_library(CubSim::sdk ALIAS cubsim_sdk)
set_target_properties(cubsim_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(cubsim_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(cubsim_sdk INTERFACE cxx_std_17)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/CubSimPlugin.cmake)

include(CMakePackageConfigHelpers)
set(CUBSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CubSim)
install(DIRECTORY include/cubsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cubsim_sdk EXPORT CubSimTargets)
install(EXPORT CubSimTargets NAMESPACE CubSim:: DESTINATION ${CUBSIM_CMAKE_DIR})
configure_package_config_file(cmake/CubSimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CubSimConfig.cmake INSTALL_DESTINATION ${CUBSIM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CubSimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CubSimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CubSimConfigVersion.cmake
              cmake/CubSimPlugin.cmake
        DESTINATION ${CUBSIM_CMAKE_DIR})

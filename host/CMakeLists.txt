# host/: the cubsim executable. Everything but main.cpp is a library so that tests and
# benchmarks drive the same code the executable runs.
file(GLOB CUBSIM_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CUBSIM_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

# OpenCV writes the frames of --record (image_recorder.cpp).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

add_library(cubsim_host_core STATIC ${CUBSIM_HOST_SOURCES})
target_include_directories(cubsim_host_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cubsim_host_core PUBLIC
  cubsim_sdk Eigen3::Eigen tinyxml2::tinyxml2 Boost::filesystem ${CMAKE_DL_LIBS}
  CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_compile_definitions(cubsim_host_core PUBLIC
  CUBSIM_VERSION="${PROJECT_VERSION}"
  CUBSIM_PLUGIN_INSTALL_SUBDIR="${CUBSIM_PLUGIN_INSTALL_DIR}")

add_executable(cubsim main.cpp)
target_link_libraries(cubsim PRIVATE cubsim_host_core)
# Plugins call nothing in the host directly, but keep the executable's symbols out of their way.
install(TARGETS cubsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

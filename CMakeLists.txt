cmake_minimum_required(VERSION 3.25)
project(cubsim VERSION 0.1.0 DESCRIPTION "Simulator and cognitive-architecture host for developmental robotics"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CUBSIM_BUILD_TESTS "Build the test suite" ON)
option(CUBSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(CUBSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Every bundled plugin lands here; the host finds this folder beside its own bin/.
set(CUBSIM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
set(CUBSIM_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cubsim/plugins)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CUBSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(sdk)
add_subdirectory(host)

# The neural-network kit comes first so that every plugin, whatever its name, can link it.
add_subdirectory(plugins/nnkit ${CMAKE_BINARY_DIR}/plugin_build/nnkit)
# One folder per plugin; shared code (kits) is built first by the folders that need it.
file(GLOB CUBSIM_PLUGIN_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/plugins/*)
list(SORT CUBSIM_PLUGIN_DIRS)
list(REMOVE_ITEM CUBSIM_PLUGIN_DIRS ${CMAKE_SOURCE_DIR}/plugins/nnkit)
foreach(dir IN LISTS CUBSIM_PLUGIN_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    # Build trees live apart so that build/plugins/ holds the plugin libraries only.
    get_filename_component(plugin_name ${dir} NAME)
    add_subdirectory(${dir} ${CMAKE_BINARY_DIR}/plugin_build/${plugin_name})
  endif()
endforeach()

if(CUBSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CUBSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cubsim/worlds)
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cubsim/robots)

# Loader tests: URDF, part maps, world files, the scene and describe; plus the broken-file suite,
# both through the library and through the real cubsim executable.
add_executable(loaders_test
  urdf_loader_test.cpp part_map_test.cpp world_loader_test.cpp scene_test.cpp describe_test.cpp
  broken_files_test.cpp xml_reading_test.cpp)
target_link_libraries(loaders_test PRIVATE cubsim_host_core GTest::gtest_main)
target_compile_definitions(loaders_test PRIVATE
  CUBSIM_LOADERS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(loaders_test)

if(TARGET cubsim)
  file(GLOB broken_urdfs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/broken/*.urdf)
  file(GLOB broken_worlds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/broken/*.world.xml)
  foreach(file IN LISTS broken_urdfs broken_worlds)
    get_filename_component(name ${file} NAME)
    if(name MATCHES "\\.world\\.xml$")
      set(command check)
    else()
      set(command describe)
    endif()
    add_test(NAME cli_${command}_${name}
             COMMAND ${CMAKE_COMMAND} -DCUBSIM=$<TARGET_FILE:cubsim> -DCOMMAND=${command}
                     -DFILE=${file} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  endforeach()
endif()

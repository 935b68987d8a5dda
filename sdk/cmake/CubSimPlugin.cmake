# cubsim_add_plugin(<name> <sources>...)
#
# Builds a cubsim plugin: a shared module named <name>.so that exports only the entry point.
# The host finds it by <name> in the world file's folder, --plugin-path, CUBSIM_PLUGIN_PATH and
# its install folder. Inside the cubsim tree, plugins land in the build's plugins/ folder.
function(cubsim_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  if(TARGET CubSim::sdk)
    target_link_libraries(${name} PRIVATE CubSim::sdk)
  else()
    target_link_libraries(${name} PRIVATE cubsim_sdk)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
  # Static libraries linked into a plugin must not leak their symbols either.
  target_link_options(${name} PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
  if(DEFINED CUBSIM_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CUBSIM_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED CUBSIM_PLUGIN_INSTALL_DIR)
    install(TARGETS ${name} LIBRARY DESTINATION ${CUBSIM_PLUGIN_INSTALL_DIR})
  endif()
endfunction()

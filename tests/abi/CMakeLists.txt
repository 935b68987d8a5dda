# ABI tests: plugins built out of tree against the installed SDK (with gcc and with clang), and
# plugins declaring ABIs the host must refuse.
set(ABI_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME abi.out_of_tree_gcc
  COMMAND ${ABI_DIR}/run_out_of_tree.sh ${CMAKE_BINARY_DIR} ${ABI_DIR}/out_of_tree g++ gcc)
find_program(CLANGXX clang++)
if(CLANGXX)
  add_test(NAME abi.out_of_tree_clang
    COMMAND ${ABI_DIR}/run_out_of_tree.sh ${CMAKE_BINARY_DIR} ${ABI_DIR}/out_of_tree ${CLANGXX} clang)
endif()
set_tests_properties(abi.out_of_tree_gcc PROPERTIES RESOURCE_LOCK cubsim_install TIMEOUT 600)
if(CLANGXX)
  set_tests_properties(abi.out_of_tree_clang PROPERTIES RESOURCE_LOCK cubsim_install TIMEOUT 600)
endif()

# name, major, minor: a newer major and a newer minor than the host's are both refused.
set(REFUSED_DIR ${CMAKE_CURRENT_BINARY_DIR}/refused)
foreach(spec "abi_two_zero;2;0" "abi_one_next;1;99")
  list(GET spec 0 name)
  list(GET spec 1 major)
  list(GET spec 2 minor)
  add_library(${name} MODULE refused/future_abi.cpp)
  target_link_libraries(${name} PRIVATE cubsim_sdk)
  target_compile_definitions(${name} PRIVATE DECLARED_ABI_MAJOR=${major}
                             DECLARED_ABI_MINOR=${minor} PLUGIN_NAME="${name}")
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${REFUSED_DIR})
  configure_file(refused/refused.world.xml ${REFUSED_DIR}/${name}.world.xml @ONLY)
  add_test(NAME abi.refuses_${name}
    COMMAND $<TARGET_FILE:cubsim> check ${REFUSED_DIR}/${name}.world.xml)
  set_tests_properties(abi.refuses_${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${name}.so is built for plugin ABI ${major}.${minor}, but this host speaks plugin ABI 1.2"
    DEPENDS ${name})
endforeach()

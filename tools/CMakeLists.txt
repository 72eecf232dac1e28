# The jist command-line program: thin subcommands that parse arguments, call the library,
# catch InputError and print it. The subcommands form a library of their own, so the Python
# package's `jist` command runs the very same code.
file(GLOB jist_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jist/*.cc)
list(REMOVE_ITEM jist_cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/jist/main.cc)
add_library(jist_cli STATIC ${jist_cli_sources})
target_link_libraries(jist_cli PUBLIC jist_all CLI11::CLI11)
target_include_directories(jist_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/jist)
set_target_properties(jist_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(jist jist/main.cc)
target_link_libraries(jist PRIVATE jist_cli)
# The installed program finds libmujoco where the build did (the mujoco package's folder).
set_target_properties(jist PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                                      INSTALL_RPATH "${JIST_MUJOCO_LIBRARY_DIR}")
if(NOT SKBUILD)
  install(TARGETS jist RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

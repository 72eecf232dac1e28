# The jist command-line program: thin subcommands that parse arguments, call the library,
# catch InputError and print it.
file(GLOB jist_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jist/*.cc)
add_executable(jist ${jist_cli_sources})
target_link_libraries(jist PRIVATE jist_all CLI11::CLI11)
set_target_properties(jist PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS jist RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

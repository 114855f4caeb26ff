# The `reach` command-line program: `reach ik`, and later `reach run`, ...
file(GLOB REACH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reach/*.cc)
add_executable(reach ${REACH_CLI_SOURCES})
target_link_libraries(reach PRIVATE reach::ik reach_warnings)

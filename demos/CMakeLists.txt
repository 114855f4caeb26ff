# reach::render: headless EGL/OpenGL renderer (demos/render owns its CMake).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

# The `reach` command-line program: `reach ik`, and later `reach run`, ...
file(GLOB REACH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reach/*.cc)
add_executable(reach ${REACH_CLI_SOURCES})
target_link_libraries(reach PRIVATE reach::ik reach_warnings)

# game_loop: the embedding example (create a world, add a character, set
# targets, tick, read poses and outcomes).
if(TARGET reach_engine AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/game_loop/main.cc)
  add_executable(game_loop game_loop/main.cc)
  target_link_libraries(game_loop PRIVATE reach::engine reach_warnings)
endif()

# reach::render: headless EGL/OpenGL renderer (demos/render owns its CMake).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

# The `reach` command-line program: `reach ik`, and with the scene and render
# layers `reach run`, `reach swing-plane` and the figure demos.
file(GLOB REACH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reach/*.cc)
if(NOT (TARGET reach_scene AND TARGET reach_render))
  # Without them only `reach ik` is built.
  list(FILTER REACH_CLI_SOURCES INCLUDE REGEX "/(main|ik_command|ik_csv)\\.cc$")
endif()
add_executable(reach ${REACH_CLI_SOURCES})
target_link_libraries(reach PRIVATE reach::ik reach_warnings)
if(TARGET reach_scene AND TARGET reach_render)
  target_link_libraries(reach PRIVATE reach::scene reach::render)
  target_compile_definitions(reach PRIVATE REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             REACH_WITH_RENDER=1)
endif()

# game_loop: the embedding example (create a world, add a character, set
# targets, tick, read poses and outcomes).
if(TARGET reach_engine AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/game_loop/main.cc)
  add_executable(game_loop game_loop/main.cc)
  target_link_libraries(game_loop PRIVATE reach::engine reach_warnings)
endif()

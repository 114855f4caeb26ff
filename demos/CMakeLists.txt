# The `reach` command-line program: `reach ik` always; with reach::scene also
# reach::render (demos/render), `reach run`, `reach swing-plane` and the
# figure demos.
set(REACH_CLI_SOURCES reach/main.cc reach/ik_command.cc reach/ik_csv.cc)
if(REACH_BUILD_SCENE)
  add_subdirectory(render)
  list(APPEND REACH_CLI_SOURCES
    reach/body_report.cc
    reach/inspect_command.cc
    reach/options.cc
    reach/png_sink.cc
    reach/render_sink.cc
    reach/run_command.cc
    reach/scene_view.cc
    reach/sheet_sink.cc
    reach/swing_plane_command.cc
    reach/video_sink.cc)
else()
  message(STATUS "REACH_BUILD_SCENE is off: `reach` has only its ik command")
endif()
add_executable(reach ${REACH_CLI_SOURCES})
target_link_libraries(reach PRIVATE reach::ik reach_warnings)
if(REACH_BUILD_SCENE)
  target_link_libraries(reach PRIVATE reach::scene reach::render)
  target_compile_definitions(reach PRIVATE REACH_WITH_RENDER=1)
endif()

# Installed beside the libraries: it finds share/reachik/resources from bin/.
install(TARGETS reach RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# game_loop: the embedding example (create a world, add a character, set
# targets, tick, read poses and outcomes).
if(REACH_BUILD_ENGINE)
  add_executable(game_loop game_loop/main.cc)
  target_link_libraries(game_loop PRIVATE reach::engine reach_warnings)
endif()

# reach_render_tests: the renderer on this machine's EGL (Mesa llvmpipe
# without a GPU). No EGL is a failure with the reason, never a skip; only the
# ffmpeg tests skip when ffmpeg is not installed.
add_executable(reach_render_tests
  camera_test.cc
  character_image_test.cc
  image_test.cc
  mesh_test.cc
  progress_test.cc
  renderer_test.cc
  video_test.cc)
target_include_directories(reach_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(reach_render_tests PRIVATE reach::render GTest::gtest GTest::gtest_main
                      reach_warnings)
target_compile_definitions(reach_render_tests PRIVATE
  REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REACH_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(reach_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# reach_render_tests: the renderer on this machine's EGL (Mesa llvmpipe
# without a GPU). No EGL is a failure with the reason, never a skip; only the
# ffmpeg tests skip when ffmpeg is not installed.
file(GLOB REACH_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(NOT REACH_RENDER_TEST_SOURCES)
  return()
endif()
add_executable(reach_render_tests ${REACH_RENDER_TEST_SOURCES})
target_link_libraries(reach_render_tests PRIVATE reach::render GTest::gtest GTest::gtest_main
                      reach_warnings)
target_compile_definitions(reach_render_tests PRIVATE
  REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REACH_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(reach_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

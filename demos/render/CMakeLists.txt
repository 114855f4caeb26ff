# reach::render: the headless EGL/OpenGL renderer, images, video through
# ffmpeg and the progress bar. GL, EGL and libpng stay private: the public
# headers speak Eigen and the engine's types.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(PNG REQUIRED)

add_library(reach_render
  camera.cc
  egl_context.cc
  gl_api.cc
  image.cc
  mesh.cc
  passes/opaque_pass.cc
  passes/overlay_pass.cc
  passes/read_back_pass.cc
  passes/render_passes.cc
  passes/shadow_pass.cc
  passes/translucent_pass.cc
  passes/upload_pass.cc
  progress.cc
  renderer.cc
  renderer_core.cc
  video.cc)
add_library(reach::render ALIAS reach_render)
target_include_directories(reach_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reach_render PUBLIC reach::engine
                      PRIVATE OpenGL::EGL OpenGL::OpenGL PNG::PNG reach_warnings)

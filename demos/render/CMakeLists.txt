# reach::render: the headless EGL/OpenGL renderer, images, video through
# ffmpeg and the progress bar. GL, EGL and libpng stay private: the public
# headers speak Eigen and the engine's types.
if(NOT TARGET reach_engine)
  message(STATUS "reach::render needs reach::engine; not built")
  return()
endif()
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(PNG REQUIRED)

file(GLOB REACH_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(reach_render ${REACH_RENDER_SOURCES})
add_library(reach::render ALIAS reach_render)
target_include_directories(reach_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reach_render PUBLIC reach::engine
                      PRIVATE OpenGL::EGL OpenGL::OpenGL PNG::PNG reach_warnings)

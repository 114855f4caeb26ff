# reach::scene: engine + tinyxml2 + assimp. Their headers stay in scene/src.
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)

add_library(reach_scene
  src/asset_import.cc
  src/behavior_desc.cc
  src/bvh_sink.cc
  src/csv_sink.cc
  src/export.cc
  src/file_formats.cc
  src/file_sink.cc
  src/gltf_export.cc
  src/gltf_sink.cc
  src/gltf_check.cc
  src/json_writer.cc
  src/limb_guess.cc
  src/load_error.cc
  src/paths.cc
  src/ply_check.cc
  src/recorder.cc
  src/resources.cc
  src/retarget.cc
  src/rig_inspect.cc
  src/scene_build.cc
  src/scene_run.cc
  src/xml_read.cc
  src/xml_util.cc
  src/xml_write.cc)
add_library(reach::scene ALIAS reach_scene)
set_target_properties(reach_scene PROPERTIES EXPORT_NAME scene OUTPUT_NAME reach_scene
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(reach_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(reach_scene PUBLIC reach::engine
                      PRIVATE tinyxml2::tinyxml2 assimp::assimp ${CMAKE_DL_LIBS}
                              $<BUILD_INTERFACE:reach_warnings>)

# The shipped resources at run time (resources.h): an installed program or
# shared library finds share/reachik/resources by these relative paths from
# its own directory; a build tree falls back to the source tree's.
set(REACH_INSTALL_RESOURCES_DIR ${CMAKE_INSTALL_DATADIR}/reachik/resources)
file(RELATIVE_PATH _bin_to_resources ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${REACH_INSTALL_RESOURCES_DIR})
file(RELATIVE_PATH _lib_to_resources ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${REACH_INSTALL_RESOURCES_DIR})
set_source_files_properties(src/resources.cc PROPERTIES COMPILE_DEFINITIONS
  "REACH_BIN_TO_RESOURCES=\"${_bin_to_resources}\";REACH_LIB_TO_RESOURCES=\"${_lib_to_resources}\";REACH_BUILD_TREE_RESOURCES=\"${PROJECT_SOURCE_DIR}/resources\"")

install(TARGETS reach_scene EXPORT ReachIK-scene
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/reach DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${REACH_INSTALL_RESOURCES_DIR})
set(REACH_INSTALL_RESOURCES_DIR ${REACH_INSTALL_RESOURCES_DIR} PARENT_SCOPE)

# reach::scene: engine + tinyxml2 + assimp. Their headers stay in scene/src.
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)

add_library(reach_scene
  src/asset_import.cc
  src/behavior_desc.cc
  src/bvh_sink.cc
  src/csv_sink.cc
  src/export.cc
  src/file_sink.cc
  src/gltf_export.cc
  src/gltf_sink.cc
  src/json_writer.cc
  src/limb_guess.cc
  src/load_error.cc
  src/paths.cc
  src/recorder.cc
  src/scene_build.cc
  src/scene_run.cc
  src/xml_read.cc
  src/xml_util.cc
  src/xml_write.cc)
add_library(reach::scene ALIAS reach_scene)
target_include_directories(reach_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(reach_scene PUBLIC reach::engine
                      PRIVATE tinyxml2::tinyxml2 assimp::assimp reach_warnings)
# Where the Debian assimp-testmodels package puts its files (the default
# character and the CMU BVH come from there, not from this repository).
target_compile_definitions(reach_scene PUBLIC
  REACH_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
  REACH_ASSIMP_MODELS_DIR="/usr/share/assimp/models")

# One GoogleTest executable per layer, its sources listed here.
if(REACH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)

  # reach_layer_tests(<layer> SOURCES <file>... LIBS <target>...)
  function(reach_layer_tests layer)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    list(TRANSFORM ARG_SOURCES PREPEND ${layer}/)
    add_executable(reach_${layer}_tests ${ARG_SOURCES})
    target_link_libraries(reach_${layer}_tests PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main
                          reach_warnings)
    target_include_directories(reach_${layer}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(reach_${layer}_tests PRIVATE
      REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REACH_BINARY_DIR="${PROJECT_BINARY_DIR}"
      REACH_ASSIMP_MODELS_DIR="/usr/share/assimp/models")
    gtest_discover_tests(reach_${layer}_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${layer})
  endfunction()

  reach_layer_tests(ik LIBS reach::ik SOURCES
    behavior_test.cc
    limb_test.cc
    limits_test.cc
    no_allocation_test.cc
    posture_test.cc
    predicates_test.cc
    reach_motion_test.cc
    solve_test.cc
    swing_twist_test.cc
    swivel_plan_test.cc
    swivel_search_test.cc
    tracking_test.cc
    triangulation_test.cc
    weight_test.cc)
  if(REACH_BUILD_ENGINE)
    # reach::bullet: the allocation counter routes Bullet's allocator too,
    # and white-box tests read engine/src.
    reach_layer_tests(engine LIBS reach::engine reach::bullet SOURCES
      allocation_counter_test.cc
      character_test.cc
      collision_world_test.cc
      physics_tick_test.cc
      physics_world_test.cc
      reach_test.cc
      skeleton_test.cc
      stance_test.cc
      thread_pool_test.cc
      world_test.cc)
  endif()
  if(REACH_BUILD_SCENE)
    # assimp converts a rig to other formats (asset_conversion_test.cc).
    find_package(assimp REQUIRED)
    reach_layer_tests(scene LIBS reach::scene assimp::assimp SOURCES
      asset_conversion_test.cc
      asset_import_test.cc
      export_test.cc
      gltf_export_test.cc
      malformed_test.cc
      resource_scene_test.cc
      retarget_test.cc
      rig_inspect_test.cc
      rig_reach_test.cc
      scene_test.cc
      scene_xml_test.cc)
    add_subdirectory(render)
  endif()
  if(REACH_BUILD_DEMOS)
    add_subdirectory(demos)
  endif()

  # An outside project finds the installed package, its three components,
  # and uses them from a prefix outside the source tree.
  if(NOT REACH_SANITIZE AND REACH_BUILD_SCENE)
    string(MD5 _work "${PROJECT_BINARY_DIR}")
    add_test(NAME ReachIKPackage.ConsumerBuildsAgainstInstall
             COMMAND ${CMAKE_COMMAND}
               -DREACH_BINARY_DIR=${PROJECT_BINARY_DIR}
               -DREACH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
               -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
               -DWORK_NAME=reachik_consumer_${_work}
               -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
    set_tests_properties(ReachIKPackage.ConsumerBuildsAgainstInstall PROPERTIES
                         LABELS package TIMEOUT 600)
  endif()
endif()

if(REACH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# libFuzzer targets (clang only): configure a separate build with
# -DCMAKE_CXX_COMPILER=clang++ -DREACH_BUILD_FUZZERS=ON (scripts/fuzz.sh does).
option(REACH_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
if(REACH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# One GoogleTest executable per layer; sources are every *_test.cc in its folder.
if(REACH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)

  function(reach_layer_tests layer)
    file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cc)
    if(NOT _srcs)
      return()
    endif()
    add_executable(reach_${layer}_tests ${_srcs})
    target_link_libraries(reach_${layer}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main
                          reach_warnings)
    target_include_directories(reach_${layer}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(reach_${layer}_tests PRIVATE
      REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REACH_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(reach_${layer}_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${layer})
  endfunction()

  reach_layer_tests(ik reach::ik)
  if(TARGET reach_engine)
    reach_layer_tests(engine reach::engine)
  endif()
  if(TARGET reach_scene)
    reach_layer_tests(scene reach::scene)
  endif()
  if(TARGET reach)
    add_subdirectory(demos)
  endif()
  if(TARGET reach_render AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
    add_subdirectory(render)
  endif()

  # An outside project finds the installed package and links reach::ik.
  if(NOT REACH_SANITIZE)
    add_test(NAME ReachIKPackage.ConsumerBuildsAgainstInstall
             COMMAND ${CMAKE_COMMAND}
               -DREACH_BINARY_DIR=${PROJECT_BINARY_DIR}
               -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
               -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
               -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
    set_tests_properties(ReachIKPackage.ConsumerBuildsAgainstInstall PROPERTIES
                         LABELS package TIMEOUT 300)
  endif()
endif()

if(REACH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# libFuzzer targets (clang only): configure a separate build with
# -DCMAKE_CXX_COMPILER=clang++ -DREACH_BUILD_FUZZERS=ON (scripts/fuzz.sh does).
option(REACH_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
if(REACH_BUILD_FUZZERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

cmake_minimum_required(VERSION 3.25)
project(ReachIK VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Analytical whole-body reaching IK (Kallmann 2008) as an engine module")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(REACH_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(REACH_BUILD_BENCH "Build the Google Benchmark suite (tests/bench)" ${PROJECT_IS_TOP_LEVEL})
option(REACH_BUILD_ENGINE "Build reach::engine (needs Bullet)" ON)
option(REACH_BUILD_DEMOS "Build the command-line programs in demos/" ON)
option(REACH_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (with float-cast-overflow)" OFF)
option(REACH_WARNINGS_AS_ERRORS "Treat compiler warnings in the project's own code as errors" OFF)
option(REACH_BUILD_SCENE "Build reach::scene (needs tinyxml2, assimp)" ${REACH_BUILD_ENGINE})
# reach::render and the scene commands of `reach` need reach::scene; without
# it REACH_BUILD_DEMOS builds `reach ik` only.
if(REACH_BUILD_SCENE AND NOT REACH_BUILD_ENGINE)
  message(FATAL_ERROR "REACH_BUILD_SCENE needs REACH_BUILD_ENGINE")
endif()

include(GNUInstallDirs)
include(cmake/ReachWarnings.cmake)

if(REACH_SANITIZE)
  # float-cast-overflow is not in UBSan's default set: a double beyond the
  # integer it is converted to (a frame count from a time) is undefined.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(ik)
if(REACH_BUILD_ENGINE)
  add_subdirectory(engine)
endif()
if(REACH_BUILD_SCENE)
  add_subdirectory(scene)
endif()
if(REACH_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(REACH_BUILD_TESTS OR REACH_BUILD_BENCH)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tools)

# Package export: find_package(ReachIK CONFIG COMPONENTS ik engine scene)
# gives outside projects reach::ik, reach::engine and reach::scene, one
# targets file per component (cmake/ReachIKConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(_reach_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ReachIK)
install(EXPORT ReachIK-ik NAMESPACE reach:: FILE ReachIK-ik-targets.cmake DESTINATION ${_reach_cmake_dir})
if(REACH_BUILD_ENGINE)
  install(EXPORT ReachIK-engine NAMESPACE reach:: FILE ReachIK-engine-targets.cmake
          DESTINATION ${_reach_cmake_dir})
  install(FILES cmake/ReachBullet.cmake DESTINATION ${_reach_cmake_dir})
endif()
if(REACH_BUILD_SCENE)
  install(EXPORT ReachIK-scene NAMESPACE reach:: FILE ReachIK-scene-targets.cmake
          DESTINATION ${_reach_cmake_dir})
else()
  set(REACH_INSTALL_RESOURCES_DIR ${CMAKE_INSTALL_DATADIR}/reachik/resources)
endif()
configure_package_config_file(cmake/ReachIKConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ReachIKConfig.cmake
  INSTALL_DESTINATION ${_reach_cmake_dir}
  PATH_VARS REACH_INSTALL_RESOURCES_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ReachIKConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ReachIKConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ReachIKConfigVersion.cmake
        DESTINATION ${_reach_cmake_dir})

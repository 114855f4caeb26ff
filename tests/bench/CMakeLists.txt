# reach_bench: Google Benchmark, every *_bench.cc in this folder, with the KDL
# peer in the same binary so ratios are read from one run (scripts/bench.sh).
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

# Debian's orocos_kdl config defines no target, only orocos_kdl_LIBRARIES set
# to the bare name "orocos-kdl" and the include dirs of its dependencies: wrap
# it in an imported target of our own with absolute paths. A config that does
# export the target (upstream's newer ones) is used as it is.
if(TARGET orocos-kdl)
  set(_reach_kdl_target orocos-kdl)
else()
  find_library(REACH_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} orocos-kdl
               HINTS ${orocos_kdl_DIR}/../.. REQUIRED)
  find_path(REACH_KDL_INCLUDE_DIR kdl/chain.hpp
            HINTS ${orocos_kdl_DIR}/../../../../include REQUIRED)
  add_library(reach_kdl UNKNOWN IMPORTED)
  set_target_properties(reach_kdl PROPERTIES IMPORTED_LOCATION ${REACH_KDL_LIBRARY})
  target_include_directories(reach_kdl SYSTEM INTERFACE ${REACH_KDL_INCLUDE_DIR}
                             ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(reach_kdl INTERFACE Eigen3::Eigen)
  set(_reach_kdl_target reach_kdl)
endif()

file(GLOB REACH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
# A benchmark of a layer is built when that layer is: scene_bench needs
# reach::scene, render_bench reach::render, the engine's reach::engine.
set(_reach_bench_needs
    engine_bench reach_engine collision_bench reach_engine
    scene_bench reach_scene render_bench reach_render)
list(LENGTH _reach_bench_needs _n)
math(EXPR _last "${_n} - 1")
foreach(_i RANGE 0 ${_last} 2)
  math(EXPR _j "${_i} + 1")
  list(GET _reach_bench_needs ${_i} _bench)
  list(GET _reach_bench_needs ${_j} _target)
  if(NOT TARGET ${_target})
    list(FILTER REACH_BENCH_SOURCES EXCLUDE REGEX "/${_bench}\\.cc$")
  endif()
endforeach()
if(NOT REACH_BENCH_SOURCES)
  return()
endif()
add_executable(reach_bench ${REACH_BENCH_SOURCES})
target_link_libraries(reach_bench PRIVATE reach::ik ${_reach_kdl_target}
                      benchmark::benchmark benchmark::benchmark_main reach_warnings)
foreach(_target reach_engine reach_scene reach_render)
  if(TARGET ${_target})
    target_link_libraries(reach_bench PRIVATE ${_target})
  endif()
endforeach()
target_compile_definitions(reach_bench PRIVATE REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Smoke test: every benchmark runs briefly and its self-checks pass (a
# benchmark whose setup finds a wrong result reports an error). Never a
# timing assert; timings come from scripts/bench.sh.
add_test(NAME ReachBench.RunsOnce
         COMMAND reach_bench --benchmark_min_time=0.001)
set_tests_properties(ReachBench.RunsOnce PROPERTIES LABELS bench TIMEOUT 300
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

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

# A benchmark of a layer is built when that layer is.
set(REACH_BENCH_SOURCES bench_context.cc behavior_bench.cc limb_bench.cc)
set(REACH_BENCH_LIBS reach::ik)
if(REACH_BUILD_ENGINE)
  list(APPEND REACH_BENCH_SOURCES collision_bench.cc engine_bench.cc)
  list(APPEND REACH_BENCH_LIBS reach::engine)
endif()
if(REACH_BUILD_SCENE)
  list(APPEND REACH_BENCH_SOURCES render_bench.cc scene_bench.cc)
  list(APPEND REACH_BENCH_LIBS reach::scene reach::render)
endif()
add_executable(reach_bench ${REACH_BENCH_SOURCES})
target_include_directories(reach_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(reach_bench PRIVATE ${REACH_BENCH_LIBS} ${_reach_kdl_target}
                      benchmark::benchmark benchmark::benchmark_main reach_warnings)
# The build type and its flags, for the JSON's context (bench_context.cc).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _reach_build_type)
string(REGEX REPLACE " +" " " _reach_bench_flags
       "${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_reach_build_type}}")
string(STRIP "${_reach_bench_flags}" _reach_bench_flags)
target_compile_definitions(reach_bench PRIVATE REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           REACH_ASSIMP_MODELS_DIR="/usr/share/assimp/models"
                           REACH_BENCH_BUILD_FLAGS="${_reach_bench_flags}")

# Smoke test: every benchmark runs briefly and its self-checks pass (a
# benchmark whose setup finds a wrong result reports an error). Never a
# timing assert; timings come from scripts/bench.sh.
add_test(NAME ReachBench.RunsOnce
         COMMAND reach_bench --benchmark_min_time=0.001)
set_tests_properties(ReachBench.RunsOnce PROPERTIES LABELS bench TIMEOUT 300
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# libFuzzer targets, one <name>_fuzzer per input the module takes, built with
# clang only. scripts/fuzz.sh configures a build for them:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DREACH_BUILD_FUZZERS=ON
#         -DREACH_SANITIZE=ON -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link
# so that the libraries they link carry the coverage instrumentation and
# ASan+UBSan too. Each target gets a ctest test replaying its seed corpus
# (tests/fuzz/corpus/<name>/, regression inputs included).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "REACH_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(REACH_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# reach_fuzzer(<name> [SOURCES extra.cc...] LIBS <targets>...)
function(reach_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  set(target ${name}_fuzzer)
  add_executable(${target} ${name}_fuzzer.cc ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} reach_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  # The targets themselves are always instrumented, whatever the libraries got.
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined,float-cast-overflow)
  target_compile_definitions(${target} PRIVATE REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Replays the committed corpus once (-runs=0 runs each input, no mutation).
  if(NOT IS_DIRECTORY ${REACH_FUZZ_CORPUS_DIR}/${name})
    message(FATAL_ERROR "fuzzer ${name} has no seed corpus in ${REACH_FUZZ_CORPUS_DIR}/${name}")
  endif()
  add_test(NAME Fuzz.${name}.ReplaysCorpus
           COMMAND ${target} -runs=0 -rss_limit_mb=2048 -timeout=10
                   ${REACH_FUZZ_CORPUS_DIR}/${name})
  set_tests_properties(Fuzz.${name}.ReplaysCorpus PROPERTIES LABELS fuzz TIMEOUT 300
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  set_property(GLOBAL APPEND PROPERTY REACH_FUZZERS ${name})
endfunction()

reach_fuzzer(ik_solve LIBS reach::ik)
reach_fuzzer(ik_behavior LIBS reach::ik)
reach_fuzzer(ik_motion LIBS reach::ik)
reach_fuzzer(ik_swing_twist LIBS reach::ik)
reach_fuzzer(physics_api LIBS reach::engine)

# The engine's API in random sequences, and the collision world's.
if(REACH_BUILD_ENGINE)
  reach_fuzzer(engine_api LIBS reach::engine)
  reach_fuzzer(collision_world LIBS reach::engine)
endif()

# `reach ik`'s CSV reader and command, compiled in (demos/reach has no library).
if(REACH_BUILD_DEMOS)
  reach_fuzzer(ik_csv
    SOURCES ${PROJECT_SOURCE_DIR}/demos/reach/ik_csv.cc ${PROJECT_SOURCE_DIR}/demos/reach/ik_command.cc
    INCLUDES ${PROJECT_SOURCE_DIR}/demos/reach
    LIBS reach::ik)
endif()

# The XML scene and behavior loaders, and a short run of what they build.
if(REACH_BUILD_SCENE)
  reach_fuzzer(scene_xml LIBS reach::scene)
  reach_fuzzer(behavior_xml LIBS reach::scene)
  # Asset import from memory, and the exporters (BVH, glTF, CSV, frame names).
  reach_fuzzer(asset_import LIBS reach::scene)
  reach_fuzzer(exporters LIBS reach::scene)
endif()

# The targets configured, for scripts/fuzz.sh.
get_property(_reach_fuzzers GLOBAL PROPERTY REACH_FUZZERS)
string(REPLACE ";" "\n" _reach_fuzzers "${_reach_fuzzers}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzzers.txt "${_reach_fuzzers}\n")

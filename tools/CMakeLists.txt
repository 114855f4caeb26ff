# Generators for committed resources. Add with add_subdirectory(tools).
#   make_environment: resources/meshes/environment.obj (the collision scene)
add_executable(make_environment make_environment.cc)
target_link_libraries(make_environment PRIVATE reach_warnings)

# The committed file is exactly what the generator writes.
if(REACH_BUILD_TESTS)
  add_test(NAME MakeEnvironment.MatchesCommittedFile
           COMMAND ${CMAKE_COMMAND}
             -DGENERATOR=$<TARGET_FILE:make_environment>
             -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/environment.obj
             -DEXPECTED=${PROJECT_SOURCE_DIR}/resources/meshes/environment.obj
             -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
  set_tests_properties(MakeEnvironment.MatchesCommittedFile PROPERTIES LABELS tools)
endif()

# Hardening tools: long-running measurements, not unit tests. Each
# gets a smoke test (a few ticks, every check on) so that it keeps building
# and running; the figures come from full runs (README, docs/limits.md).
if(REACH_BUILD_ENGINE)
  add_executable(reach_soak soak/main.cc)
  target_link_libraries(reach_soak PRIVATE reach::engine reach_warnings)
  if(REACH_BUILD_TESTS)
    add_test(NAME ReachSoak.RunsAFewTicksWithEveryCheck
             COMMAND reach_soak --characters 3 --ticks 400 --retarget-ticks 8
                     --report-ticks 200 --threads 2)
    set_tests_properties(ReachSoak.RunsAFewTicksWithEveryCheck PROPERTIES
                         LABELS tools TIMEOUT 300)
  endif()
endif()
if(REACH_BUILD_ENGINE)
  add_executable(reach_continuity continuity/main.cc continuity/cases.cc continuity/measure.cc)
  target_link_libraries(reach_continuity PRIVATE reach::engine reach_warnings)
  if(REACH_BUILD_SCENE)
    target_link_libraries(reach_continuity PRIVATE reach::scene)
    target_compile_definitions(reach_continuity PRIVATE REACH_CONTINUITY_SCENES=1)
  endif()
  if(REACH_BUILD_TESTS)
    add_test(NAME ReachContinuity.RunsEveryCaseForAFewTicks
             COMMAND reach_continuity --max-ticks 40 --list 1)
    set_tests_properties(ReachContinuity.RunsEveryCaseForAFewTicks PROPERTIES
                         LABELS tools TIMEOUT 300)
    # The sweep's first 12,720 ticks on the built-in rig flip no elbow: a
    # tracked target set every tick while its hand was catching up counted
    # as a jump there, and the elbow turned 125 degrees at tick 12,718.
    add_test(NAME ReachContinuity.SweepTrackedWhileCatchingUpFlipsNoElbow
             COMMAND reach_continuity --only sweep-builtin --max-ticks 12720 --max-flips 0)
    set_tests_properties(ReachContinuity.SweepTrackedWhileCatchingUpFlipsNoElbow PROPERTIES
                         LABELS tools TIMEOUT 300)
    # The shipped scenes keep the thresholds (measure.h Limits), whole.
    if(REACH_BUILD_SCENE)
      add_test(NAME ReachContinuity.ShippedScenesKeepTheThresholds
               COMMAND reach_continuity --only scene- --check)
      set_tests_properties(ReachContinuity.ShippedScenesKeepTheThresholds PROPERTIES
                           LABELS tools TIMEOUT 600)
    endif()
  endif()
endif()

# Scene files of at most 1 MiB built to cost the most, given to `reach run`:
# each reaches its first frame (or is refused) within 60 s and 2 GiB.
if(REACH_BUILD_SCENE AND REACH_BUILD_DEMOS)
  add_executable(reach_scene_limits scene_limits/main.cc)
  target_link_libraries(reach_scene_limits PRIVATE reach_warnings)
  target_compile_definitions(reach_scene_limits PRIVATE REACH_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
  # Not under the sanitizers: their memory and time are not reach's.
  if(REACH_BUILD_TESTS AND NOT REACH_SANITIZE)
    add_test(NAME ReachSceneLimits.EveryCaseWithinTimeAndMemory
             COMMAND reach_scene_limits --reach $<TARGET_FILE:reach>
                     --dir ${CMAKE_CURRENT_BINARY_DIR}/scene_limits)
    set_tests_properties(ReachSceneLimits.EveryCaseWithinTimeAndMemory PROPERTIES
                         LABELS tools TIMEOUT 1800 RUN_SERIAL ON)
  endif()
endif()

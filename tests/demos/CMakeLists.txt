# Tests of the `reach` program: its parsing and solving functions as a
# GoogleTest executable, and the program itself run by ctest on the files in
# data/ (run_reach.cmake checks exit code, header and the status of each row).

# The command sources without main.cc, so the tests call them directly.
set(_reach_demos_tests ik_command_test.cc ik_csv_test.cc)
set(_reach_cli_sources ${PROJECT_SOURCE_DIR}/demos/reach/ik_command.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/ik_csv.cc)
if(REACH_BUILD_SCENE)
  list(APPEND _reach_demos_tests gltf_reimport_test.cc scene_view_test.cc)
  list(APPEND _reach_cli_sources
    ${PROJECT_SOURCE_DIR}/demos/reach/body_report.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/inspect_command.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/options.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/png_sink.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/render_sink.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/run_command.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/scene_view.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/sheet_sink.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/swing_plane_command.cc
    ${PROJECT_SOURCE_DIR}/demos/reach/video_sink.cc)
endif()
add_executable(reach_demos_tests ${_reach_demos_tests} ${_reach_cli_sources})
target_include_directories(reach_demos_tests PRIVATE ${PROJECT_SOURCE_DIR}/demos/reach
                           ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(reach_demos_tests PRIVATE reach::ik GTest::gtest GTest::gtest_main
                      reach_warnings)
target_compile_definitions(reach_demos_tests PRIVATE REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(REACH_BUILD_SCENE)
  # assimp reads the exported .glb back as a third-party reader would.
  find_package(assimp REQUIRED)
  target_link_libraries(reach_demos_tests PRIVATE reach::scene reach::render assimp::assimp)
  target_compile_definitions(reach_demos_tests PRIVATE REACH_WITH_RENDER=1)
endif()
gtest_discover_tests(reach_demos_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS demos)

set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)

# reach_cli_test(<name> EXIT <code> [ARGS "<command line>"] [INPUT <file>]
#                [STATUSES s1,s2,...] [STDOUT <regex>] [STDERR <regex>] [NO_STDERR])
function(reach_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "NO_STDERR" "EXIT;ARGS;INPUT;STATUSES;STDOUT;STDERR;CLEAN;FILES;NO_FILES;TIMEOUT" "")
  set(defs -DREACH=$<TARGET_FILE:reach> "-DARGS=${T_ARGS}" -DEXPECT_EXIT=${T_EXIT})
  if(DEFINED T_INPUT)
    list(APPEND defs -DINPUT=${T_INPUT})
  endif()
  if(DEFINED T_STATUSES)
    list(APPEND defs -DEXPECT_STATUSES=${T_STATUSES})
  endif()
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
  endif()
  if(T_NO_STDERR)
    list(APPEND defs -DEXPECT_NO_STDERR=ON)
  endif()
  foreach(key CLEAN FILES NO_FILES)
    if(DEFINED T_${key})
      set(_var ${key})
      if(key STREQUAL "CLEAN")
        set(_var CLEAN_DIR)
      else()
        set(_var EXPECT_${key})
      endif()
      list(APPEND defs "-D${_var}=${T_${key}}")
    endif()
  endforeach()
  if(NOT DEFINED T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  # Each test runs in a directory of its own: a scene's <output> names are
  # relative to the working directory (the shipped scenes name files), and
  # tests of the same scene run in parallel.
  set(_cwd ${CMAKE_CURRENT_BINARY_DIR}/cwd/${name})
  file(MAKE_DIRECTORY ${_cwd})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/run_reach.cmake WORKING_DIRECTORY ${_cwd})
  set_tests_properties(${name} PROPERTIES LABELS demos TIMEOUT ${T_TIMEOUT})
  if(REACH_SANITIZE)
    # GCC 12's LeakSanitizer crashes at the exit of a process that rendered
    # through EGL ("Tracer caught signal 11" reading the thread-local storage
    # of the driver's threads) depending on the memory layout, which the
    # output path alone changes. The reach program runs here with
    # AddressSanitizer and UBSan but without the leak check; the unit tests
    # keep it.
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endfunction()

# The dispatcher.
reach_cli_test(ReachCli.HelpListsCommands ARGS "--help" EXIT 0
               STDOUT "usage: reach <command>.*\n  ik " NO_STDERR)
reach_cli_test(ReachCli.NoCommandIsAUsageError ARGS "" EXIT 2 STDERR "usage: reach")
reach_cli_test(ReachCli.UnknownCommandIsAUsageError ARGS "frobnicate" EXIT 2
               STDERR "unknown command 'frobnicate'")

# reach ik: answers.
reach_cli_test(ReachIk.HelpExitsZero ARGS "ik --help" EXIT 0
               STDOUT "usage: reach ik.*x,y,z,qw,qx,qy,qz,swivel.*radians" NO_STDERR)
reach_cli_test(ReachIk.SolvesReachablePoseGoals ARGS "ik --limb right-arm"
               INPUT ${_data}/reachable.csv EXIT 0 NO_STDERR
               STATUSES reached,reached,reached,reached,reached,reached)
reach_cli_test(ReachIk.SolvesPositionOnlyGoals ARGS "ik"
               INPUT ${_data}/position_only.csv EXIT 0 NO_STDERR
               STATUSES reached,reached,reached,reached)
reach_cli_test(ReachIk.ReportsWhyGoalsAreUnreachable ARGS "ik"
               INPUT ${_data}/unreachable.csv EXIT 0 NO_STDERR
               STATUSES unreachable_far,unreachable_near,degenerate,unreachable_far,joint_limit)
reach_cli_test(ReachIk.ClosestModeKeepsTheUnreachableStatus ARGS "ik --closest"
               INPUT ${_data}/unreachable.csv EXIT 0 NO_STDERR
               STATUSES unreachable_far,unreachable_near,degenerate,unreachable_far,joint_limit)
reach_cli_test(ReachIk.NoLimitsAcceptsAnyFlexion ARGS "ik --no-limits"
               INPUT ${_data}/unreachable.csv EXIT 0 NO_STDERR
               STATUSES unreachable_far,unreachable_near,degenerate,unreachable_far,reached)
reach_cli_test(ReachIk.SolvesTheLeftLegWithItsOwnLengths
               ARGS "ik --limb=left-leg --upper 0.44 --lower=0.42"
               INPUT ${_data}/left_leg.csv EXIT 0 NO_STDERR STATUSES reached,reached,unreachable_far)
reach_cli_test(ReachIk.SearchOptionsInDegreesAndRadians
               ARGS "ik --initial 0.5 --min -15deg --max 130deg --step 1deg --growth 0.1deg --max-tests 40 --no-intervals"
               INPUT ${_data}/reachable.csv EXIT 0 NO_STDERR
               STATUSES reached,reached,reached,reached,reached,reached)
reach_cli_test(ReachIk.AcceptsCrlfSpacesAndBlankLines ARGS "ik"
               INPUT ${_data}/crlf_spaces.csv EXIT 0 NO_STDERR STATUSES reached,unreachable_far)
reach_cli_test(ReachIk.MalformedRowsGetInvalidInputAndTheRestIsSolved ARGS "ik"
               INPUT ${_data}/malformed_rows.csv EXIT 0
               STATUSES reached,invalid_input,reached,invalid_input,invalid_input,invalid_input,invalid_input,invalid_input,invalid_input,invalid_input,reached
               STDERR "line 3: column x: 'abc' is not a number.*line 5: 7 fields.*line 6: partial quaternion.*line 7: column y: 'nan' is not finite.*line 8: column swivel: 'inf' is not finite.*line 9: quaternion norm.*line 10: column z is empty.*line 11: 9 fields")
reach_cli_test(ReachIk.HeaderOnlyGivesHeaderOnly ARGS "ik"
               INPUT ${_data}/header_only.csv EXIT 0 NO_STDERR
               STDOUT "^status,v0,v1,v2,v3,v4,v5,v6,swivel,tests\n$")

# reach ik: usage errors, exit 2 and nothing on stdout.
reach_cli_test(ReachIk.MalformedHeaderIsAUsageError ARGS "ik"
               INPUT ${_data}/bad_header.csv EXIT 2
               STDERR "line 1: header field 4 is 'qx', expected 'qw'")
reach_cli_test(ReachIk.EmptyInputIsAUsageError ARGS "ik"
               INPUT ${_data}/empty.csv EXIT 2 STDERR "no input: expected the header")
reach_cli_test(ReachIk.UnknownOptionIsAUsageError ARGS "ik --frobnicate"
               INPUT ${_data}/reachable.csv EXIT 2 STDERR "unknown option --frobnicate")
reach_cli_test(ReachIk.UnknownLimbIsAUsageError ARGS "ik --limb tail"
               INPUT ${_data}/reachable.csv EXIT 2 STDERR "'tail' is not one of right-arm")
reach_cli_test(ReachIk.NonPositiveLengthIsAUsageError ARGS "ik --upper -0.3"
               INPUT ${_data}/reachable.csv EXIT 2 STDERR "--upper: length must be > 0")
reach_cli_test(ReachIk.NanOptionIsAUsageError ARGS "ik --lower nan"
               INPUT ${_data}/reachable.csv EXIT 2 STDERR "--lower: 'nan' is not finite")
reach_cli_test(ReachIk.InitialOutsideTheRangeIsAUsageError ARGS "ik --initial 200deg"
               INPUT ${_data}/reachable.csv EXIT 2 STDERR "--initial .* is outside the search range")
reach_cli_test(ReachIk.MissingValueIsAUsageError ARGS "ik --step"
               INPUT ${_data}/reachable.csv EXIT 2 STDERR "option --step needs a value")
reach_cli_test(ReachIk.BadMaxTestsIsAUsageError ARGS "ik --max-tests 0"
               INPUT ${_data}/reachable.csv EXIT 2 STDERR "--max-tests: '0' is not an integer >= 1")

# The example goals scripts/run.sh solves keep running.
reach_cli_test(ReachIk.SolvesTheExampleGoals ARGS "ik --limb right-arm"
               INPUT ${PROJECT_SOURCE_DIR}/resources/goals/example.csv EXIT 0 NO_STDERR
               STATUSES reached,reached,reached,reached,reached,reached,reached,unreachable_far)

# The rendering programs (reach::scene and reach::render): each demo runs
# headless for a few small frames (fast, and under ASan too).
if(REACH_BUILD_SCENE)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/demo_out)
  set(_fast "--size 96x64 --max-frames 3 --samples 0 --shadow-map 256 --quiet --no-video")
  # Long enough for the first reaches to start (they start at 0.2-0.3 s).
  set(_figure "--size 96x64 --max-frames 16 --samples 0 --shadow-map 256 --quiet --no-video --frames 5 --sheet 4")

  reach_cli_test(ReachCli.HelpListsTheDemos ARGS "--help" EXIT 0
                 STDOUT "  run .*  swing-plane .*  figure10 .*  figure11 .*  two-arms .*  ik " NO_STDERR)

  # reach run: the default scene, and every output it writes (video when ffmpeg is there).
  find_program(_ffmpeg ffmpeg)
  set(_default_files ${_out}/default/default.csv,${_out}/default/default.bvh,${_out}/default/default.glb,${_out}/default/default_sheet.png,${_out}/default/summary.txt,${_out}/default/frames/default_0000.png,${_out}/default/frames/default_0002.png)
  set(_video_args "--no-video")
  if(_ffmpeg)
    set(_video_args "")
    string(APPEND _default_files ",${_out}/default/default.mp4,${_out}/default/default.gif")
  endif()
  reach_cli_test(ReachRun.DefaultSceneWritesVideoReportFramesAndSheet
                 ARGS "run --size 96x64 --max-frames 3 --samples 0 --quiet --frames all --out ${_out}/default ${_video_args}"
                 EXIT 0 CLEAN ${_out}/default FILES ${_default_files}
                 STDOUT "scene default .*targets +reached.*failures by reason: .*IK time per tick: median .* us, p99 .* us.*render: 3 frames at 96x64.*render CPU: "
                 TIMEOUT 300)
  reach_cli_test(ReachRun.FramesOptionPicksEveryNth
                 ARGS "run ${PROJECT_SOURCE_DIR}/resources/scenes/figure11.xml ${_fast} --frames 2 --sheet 0 --out ${_out}/every2"
                 EXIT 0 CLEAN ${_out}/every2
                 FILES ${_out}/every2/frames/figure11_0000.png,${_out}/every2/frames/figure11_0002.png,${_out}/every2/figure11.csv
                 NO_FILES ${_out}/every2/frames/figure11_0001.png,${_out}/every2/figure11_sheet.png,${_out}/every2/figure11.mp4)
  reach_cli_test(ReachRun.EndTimeStopsTheRun
                 ARGS "run ${PROJECT_SOURCE_DIR}/resources/scenes/figure11.xml --size 64x48 --samples 0 --quiet --no-video --frames none --end-time 0.1 --out ${_out}/end_time"
                 EXIT 0 CLEAN ${_out}/end_time STDOUT "render: 4 frames at 64x48" FILES ${_out}/end_time/figure11.csv)

  # The files the scene's <output> names, relative to the working directory,
  # besides the output directory's; their directories made; the frames that
  # --frames picks.
  set(_named ${CMAKE_CURRENT_BINARY_DIR}/cwd/ReachRun.SceneOutputNamesAreWritten/named)
  reach_cli_test(ReachRun.SceneOutputNamesAreWritten
                 ARGS "run ${_data}/output_names.xml ${_fast} --frames 2 --sheet 0 --out named/out"
                 EXIT 0 CLEAN ${_named} NO_STDERR
                 FILES ${_named}/motion.bvh,${_named}/report.csv,${_named}/deep/motion.glb,${_named}/shots/f_000.png,${_named}/shots/f_002.png,${_named}/out/output_names.bvh,${_named}/out/output_names.csv,${_named}/out/frames/output_names_0002.png
                 NO_FILES ${_named}/shots/f_001.png
                 STDOUT "wrote the scene's <output> names: named/report.csv named/motion.bvh named/deep/motion.glb named/shots/f_%03d.png [(]2 PNG[)]")
  # A name that cannot be written: exit 1 saying which, before the run (no
  # CSV in the output directory) when its directory cannot be made.
  set(_unwritable ${CMAKE_CURRENT_BINARY_DIR}/cwd/ReachRun.UnwritableOutputNameFailsBeforeTheRun/out)
  reach_cli_test(ReachRun.UnwritableOutputNameFailsBeforeTheRun
                 ARGS "run ${_data}/output_unwritable.xml ${_fast} --out out"
                 EXIT 1 CLEAN ${_unwritable} NO_FILES ${_unwritable}/output_unwritable.csv
                 STDERR "reach: <output bvh=./dev/null/motion.bvh.>: cannot create the directory /dev/null: ")
  set(_is_a_directory ${CMAKE_CURRENT_BINARY_DIR}/cwd/ReachRun.OutputNameThatIsADirectoryFailsBeforeTheRun/out)
  reach_cli_test(ReachRun.OutputNameThatIsADirectoryFailsBeforeTheRun
                 ARGS "run ${_data}/output_is_a_directory.xml ${_fast} --out out"
                 EXIT 1 CLEAN ${_is_a_directory} NO_FILES ${_is_a_directory}/output_is_a_directory.csv
                 STDERR "reach: <output csv>: cannot write [.]: Is a directory [(]checked before the run[)]")
  # A fallback runs, with a warning that names the missing file.
  reach_cli_test(ReachRun.FallbackWarnsNamingTheMissingAsset
                 ARGS "run ${_data}/fallback_missing_asset.xml ${_fast} --sheet 0 --frames none --out out"
                 EXIT 0 STDERR "reach: warning: [^\n]*fallback_missing_asset.xml:5: character 'hero': <character> 'asset': file not found: [^\n]*/not_installed.X; the built-in character [(]fallback=.builtin:default.[)] runs instead")
  # What the files a scene names cost is bounded while it loads: memory
  # (an asset asking for terabytes fails at once) and time. The memory cap
  # is off under AddressSanitizer (its shadow is terabytes of address
  # space), where the asset pages the machine instead: not run there.
  if(NOT REACH_SANITIZE)
    reach_cli_test(ReachRun.AnAssetAskingForTerabytesFailsToLoad
                   ARGS "run ${_data}/asset_asks_for_terabytes.xml ${_fast} --out out"
                   EXIT 1 TIMEOUT 30
                   STDERR "asset_asks_for_terabytes.xml:8: <mesh> 'file': [^\n]*OutOfMemory.off: assimp cannot read the file: std::bad_alloc")
  endif()
  reach_cli_test(ReachRun.LoadSecondsStopsASlowLoad
                 ARGS "run ${_data}/three_rooms.xml ${_fast} --load-seconds 0.000001 --out out"
                 EXIT 1 STDERR "three_rooms.xml:[0-9]+: <[a-z]+>: the scene has taken [0-9.e-]+ s to load by here [(][0-9] assets read[)]; the load stops at 1e-06 s")
  reach_cli_test(ReachRun.LoadSecondsMustBeATime ARGS "run --load-seconds -1" EXIT 2
                 STDERR "option --load-seconds: '-1' is not a time >= 0 in seconds")
  reach_cli_test(ReachRun.LoadMemoryMustBeASize ARGS "run --load-memory 1.5" EXIT 2
                 STDERR "option --load-memory: '1.5' is not a size >= 0 in MiB")
  # Times past the scene range: a message at the line, not an abort.
  reach_cli_test(ReachRun.TaskStartPastTheRangeIsAnError
                 ARGS "run ${_data}/task_start_too_late.xml ${_fast} --out out"
                 EXIT 1 STDERR "task_start_too_late.xml:7: <reach> 'start' must be in [[]0, 86400[]] s, got '1e9'")
  # Names too long for the file system fail before the run: the scene's own,
  # and the output directory's files of a long scene name.
  set(_too_long ${CMAKE_CURRENT_BINARY_DIR}/cwd/ReachRun.OutputNameTooLongFailsBeforeTheRun/out)
  reach_cli_test(ReachRun.OutputNameTooLongFailsBeforeTheRun
                 ARGS "run ${_data}/output_name_too_long.xml ${_fast} --out out"
                 EXIT 1 CLEAN ${_too_long} NO_FILES ${_too_long}/output_name_too_long.csv
                 STDERR "reach: <output bvh>: cannot write m+[.]bvh: File name too long [(]checked before the run[)]")
  set(_long_scene ${CMAKE_CURRENT_BINARY_DIR}/cwd/ReachRun.LongSceneNameFailsBeforeTheRun/out)
  reach_cli_test(ReachRun.LongSceneNameFailsBeforeTheRun
                 ARGS "run ${_data}/long_scene_name.xml ${_fast} --sheet 4 --out out"
                 EXIT 1 CLEAN ${_long_scene} NO_FILES ${_long_scene}/summary.txt
                 STDERR "reach: cannot write out/s+_sheet[.]png: File name too long [(]checked before the run[)]")
  reach_cli_test(ReachRun.OutputGltfNeedsGltfOrGlb
                 ARGS "run ${_data}/output_bad_gltf.xml ${_fast} --out out"
                 EXIT 1 STDERR "reach: <output gltf=.motion.fbx.>: glTF export: .motion.fbx. needs the extension .glb or .gltf")

  # The figure demos.
  reach_cli_test(ReachDemos.Figure10Runs ARGS "figure10 ${_figure} --out ${_out}/figure10"
                 EXIT 0 CLEAN ${_out}/figure10 STDOUT "scene figure10 .*normal +right +3 .*tired +right +3 .*head_left_arm +right +3 "
                 FILES ${_out}/figure10/figure10_sheet.png,${_out}/figure10/figure10_normal.bvh,${_out}/figure10/figure10_tired.bvh,${_out}/figure10/figure10_head_left_arm.bvh
                 TIMEOUT 120)
  reach_cli_test(ReachDemos.Figure11Runs ARGS "figure11 ${_figure} --out ${_out}/figure11"
                 EXIT 0 CLEAN ${_out}/figure11 STDOUT "scene figure11 .*hero +right +3 "
                 FILES ${_out}/figure11/figure11_sheet.png,${_out}/figure11/figure11.csv)
  # A scene of bodies: the summary lists where each one is, and the book
  # dropped on the table has come to rest there (y = 0.75 + its 0.02).
  reach_cli_test(ReachDemos.BodiesSceneRunsAndSaysWhereTheBodiesRest
                 ARGS "run ${PROJECT_SOURCE_DIR}/demos/scenes/bodies.xml --size 96x64 --max-frames 60 --samples 0 --shadow-map 256 --quiet --no-video --frames 20 --sheet 4 --out ${_out}/bodies"
                 EXIT 0 CLEAN ${_out}/bodies
                 STDOUT "bodies:.*book +dynamic +at [(]0[.][34][0-9]+, 0[.]77[0-9], 0[.]9[0-9]+[)], at rest since .*bar +kinematic"
                 FILES ${_out}/bodies/bodies_sheet.png,${_out}/bodies/bodies.csv
                 TIMEOUT 120)
  reach_cli_test(ReachDemos.TwoArmsRuns ARGS "two-arms ${_figure} --out ${_out}/two_arms"
                 EXIT 0 CLEAN ${_out}/two_arms STDOUT "scene two_arms .*hero +right +3 .*hero +left +3 "
                 FILES ${_out}/two_arms/two_arms_sheet.png,${_out}/two_arms/two_arms.csv)
  reach_cli_test(ReachSwingPlane.DefaultBehaviorWritesThePng
                 ARGS "swing-plane --size 200x100 --out ${_out}/swing/normal.png"
                 EXIT 0 CLEAN ${_out}/swing STDOUT "swing plane of normal .*triangle of keys .*wrote "
                 FILES ${_out}/swing/normal.png)
  reach_cli_test(ReachSwingPlane.SceneFileAndQuery
                 ARGS "swing-plane ${PROJECT_SOURCE_DIR}/resources/scenes/figure10.xml --character tired --query 40,30 --size 200x100 --out ${_out}/swing_scene/tired.png"
                 EXIT 0 CLEAN ${_out}/swing_scene STDOUT "swing plane of tired .*query .40.0, 30.0. deg"
                 FILES ${_out}/swing_scene/tired.png)

  # The Khronos glTF-Validator (Node.js; scripts/deps.sh installs both) on
  # the .glb of every shipped scene, the whole run at a small size: no error,
  # no warning.
  find_program(REACH_NODE NAMES node nodejs)
  foreach(pair "Default|run" "Figure10|figure10" "Figure11|figure11" "TwoArms|two-arms")
    string(REPLACE "|" ";" pair "${pair}")
    list(GET pair 0 _name)
    list(GET pair 1 _cmd)
    add_test(NAME GltfValidator.${_name}ExportHasNoErrorOrWarning
             COMMAND ${CMAKE_COMMAND} -DREACH=$<TARGET_FILE:reach>
                     "-DARGS=${_cmd} --size 64x48 --samples 0 --shadow-map 0 --quiet --no-video --frames none --sheet 0"
                     -DOUT_DIR=${_out}/gltf_${_name} -DNODE=${REACH_NODE}
                     -DVALIDATOR=${PROJECT_SOURCE_DIR}/tools/gltf_validator/validate.mjs
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.cmake)
    set_tests_properties(GltfValidator.${_name}ExportHasNoErrorOrWarning PROPERTIES LABELS demos TIMEOUT 300)
    # GCC 12's LeakSanitizer reads a garbage dynamic-TLS range of the EGL
    # driver's dlopen'ed libraries at exit and crashes ("Tracer caught signal
    # 11", after "DTLS ... at 0x...112d-0x...222f" with
    # LSAN_OPTIONS=verbosity=1), depending on the heap's layout: `reach
    # figure11 --size 64x48 --no-video --frames none --sheet 0 --out <a long
    # path>` in build-asan. These tests check the file; the ReachRun tests
    # keep reach under LeakSanitizer.
    if(REACH_SANITIZE)
      set_tests_properties(GltfValidator.${_name}ExportHasNoErrorOrWarning PROPERTIES
                           ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
    endif()
  endforeach()

  # reach inspect: a rig's report; a file without a skeleton; usage errors.
  set(_models /usr/share/assimp/models)
  reach_cli_test(ReachInspect.PrintsTheRigOfABvh ARGS "inspect ${_models}/BVH/Boxing_Toes.bvh" EXIT 0 NO_STDERR
                 STDOUT "Boxing_Toes.bvh: 26 joints.*scale=.0[.]01.*skeleton .*limbs .*roles .*spine of 2 joints.*stance:.*<character name=.Boxing_Toes.")
  reach_cli_test(ReachInspect.AFileWithoutASkeletonSaysWhy ARGS "inspect ${_models}/IQM/mrfixit.iqm" EXIT 1
                 STDERR "reach inspect: .*mrfixit.iqm: no skeleton: .*its IQM header declares 75 joints")
  reach_cli_test(ReachInspect.HelpExitsZero ARGS "inspect --help" EXIT 0 NO_STDERR
                 STDOUT "usage: reach inspect ASSET .*--scale S.*--up y[|]z.*--forward X,Y,Z")
  reach_cli_test(ReachInspect.NoAssetIsAUsageError ARGS "inspect" EXIT 2 STDERR "which asset[?]")
  reach_cli_test(ReachInspect.BadScaleIsAUsageError ARGS "inspect a.bvh --scale -1" EXIT 2
                 STDERR "--scale: '-1' is not a number > 0")
  reach_cli_test(ReachInspect.BadForwardIsAUsageError ARGS "inspect a.bvh --forward 0,1,0" EXIT 2
                 STDERR "--forward: '0,1,0' is not X,Y,Z with Y = 0")

  # --help, and usage errors: exit 2, nothing on stdout, and what was wrong.
  foreach(cmd run figure10 figure11 two-arms)
    reach_cli_test(ReachRun.${cmd}HelpExitsZero ARGS "${cmd} --help" EXIT 0
                   STDOUT "usage: reach ${cmd} .scene.xml. .options.*--end-time.*Exit status" NO_STDERR)
  endforeach()
  reach_cli_test(ReachSwingPlane.HelpExitsZero ARGS "swing-plane --help" EXIT 0
                 STDOUT "usage: reach swing-plane.*--query SX,SY" NO_STDERR)
  reach_cli_test(ReachRun.UnknownOptionIsAUsageError ARGS "run --frobnicate" EXIT 2
                 STDERR "unknown option --frobnicate")
  reach_cli_test(ReachRun.BadSizeIsAUsageError ARGS "run --size 640by480" EXIT 2
                 STDERR "--size: '640by480' is not WIDTHxHEIGHT")
  reach_cli_test(ReachRun.MissingValueIsAUsageError ARGS "run --out" EXIT 2
                 STDERR "option --out needs a value")
  reach_cli_test(ReachRun.BadShadowMapIsAUsageError ARGS "run --shadow-map -1" EXIT 2
                 STDERR "--shadow-map: '-1' is not an integer in 0..16384")
  reach_cli_test(ReachRun.BadFramesIsAUsageError ARGS "run --frames sometimes" EXIT 2
                 STDERR "--frames: 'sometimes' is not 'all', 'none' or an integer")
  reach_cli_test(ReachRun.TwoScenesIsAUsageError ARGS "run a.xml b.xml" EXIT 2
                 STDERR "unexpected argument 'b.xml'")
  reach_cli_test(ReachSwingPlane.BadQueryIsAUsageError ARGS "swing-plane --query 30" EXIT 2
                 STDERR "--query: '30' is not SX,SY in degrees")

  # Runtime failures: exit 1 with a message saying what to fix.
  reach_cli_test(ReachRun.MissingSceneFileFails ARGS "run ${_data}/no_such_scene.xml" EXIT 1
                 STDERR "cannot load the scene: .*no_such_scene.xml")
  reach_cli_test(ReachRun.BrokenSceneSaysWhereAndWhat ARGS "run ${_data}/broken_scene.xml ${_fast} --out ${_out}/broken"
                 EXIT 1 STDERR "broken_scene.xml:[0-9]+: .*")
  reach_cli_test(ReachSwingPlane.FileWithoutBehaviorFails
                 ARGS "swing-plane ${PROJECT_SOURCE_DIR}/resources/scenes/figure11.xml --arm left --out ${_out}/none.png"
                 EXIT 1 STDERR "no character has a behavior .on the left arm.")
  # The broken scene fails (the test passes because the program exits non-zero).
  add_test(NAME ReachRun.BrokenSceneFails
           COMMAND reach run ${_data}/broken_scene.xml --size 96x64 --max-frames 2 --quiet --no-video
                   --out ${_out}/broken_will_fail)
  set_tests_properties(ReachRun.BrokenSceneFails PROPERTIES WILL_FAIL TRUE LABELS demos TIMEOUT 60)
endif()

# game_loop, the embedding example: it exits 0 only when the last frame has
# every target reached; it says how to use it and refuses a bad argument.
if(REACH_BUILD_ENGINE)
  add_test(NAME GameLoop.ReachesEveryTarget COMMAND game_loop)
  set_tests_properties(GameLoop.ReachesEveryTarget PROPERTIES LABELS demos TIMEOUT 120)
  # With a physics world: a box off a moving platform (never held back by the
  # platform it rested on), carried to the table.
  add_test(NAME GameLoop.PhysicsPutsTheBoxOnTheTable COMMAND game_loop --physics)
  set_tests_properties(GameLoop.PhysicsPutsTheBoxOnTheTable PROPERTIES LABELS demos TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "grasp: ok.*held back 0 frames.*the box rests on the table where it was put")
  add_test(NAME GameLoop.HelpSaysHowToUseIt COMMAND game_loop --help)
  set_tests_properties(GameLoop.HelpSaysHowToUseIt PROPERTIES LABELS demos
                       PASS_REGULAR_EXPRESSION "usage: game_loop \\[frames\\]")
  add_test(NAME GameLoop.BadFramesIsAUsageError COMMAND game_loop 12abc)
  set_tests_properties(GameLoop.BadFramesIsAUsageError PROPERTIES LABELS demos
                       PASS_REGULAR_EXPRESSION "frames must be a whole number in \\[1, 1000000\\], got '12abc'")
endif()

# Tests of the `reach` program: its parsing and solving functions as a
# GoogleTest executable, and the program itself run by ctest on the files in
# data/ (run_reach.cmake checks exit code, header and the status of each row).

# The command sources without main.cc, so the tests call them directly.
file(GLOB _reach_cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/reach/*.cc)
list(FILTER _reach_cli_sources EXCLUDE REGEX "/main\\.cc$")
file(GLOB _reach_demos_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(_reach_demos_tests)
  add_executable(reach_demos_tests ${_reach_demos_tests} ${_reach_cli_sources})
  target_include_directories(reach_demos_tests PRIVATE ${PROJECT_SOURCE_DIR}/demos/reach)
  target_link_libraries(reach_demos_tests PRIVATE reach::ik GTest::gtest GTest::gtest_main
                        reach_warnings)
  target_compile_definitions(reach_demos_tests PRIVATE REACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(reach_demos_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS demos)
endif()

set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)

# reach_cli_test(<name> EXIT <code> [ARGS "<command line>"] [INPUT <file>]
#                [STATUSES s1,s2,...] [STDOUT <regex>] [STDERR <regex>] [NO_STDERR])
function(reach_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "NO_STDERR" "EXIT;ARGS;INPUT;STATUSES;STDOUT;STDERR" "")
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
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/run_reach.cmake)
  set_tests_properties(${name} PROPERTIES LABELS demos TIMEOUT 60)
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

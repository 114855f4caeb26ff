# Google Benchmark JSON -> CSV, one row per run or aggregate, one column per
# counter (the union over all benchmarks; empty where a benchmark has none).
# Benchmark's own CSV reporter refuses benchmarks with different counters.
#   cmake -DJSON=out/bench/bench.json -DCSV=out/bench/bench.csv -P bench_csv.cmake
cmake_minimum_required(VERSION 3.25)
file(READ "${JSON}" json)
# Benchmark writes NaN and Infinity (the cv of a counter that is 0
# everywhere), which JSON has not: they become empty cells.
string(REGEX REPLACE ": -?(NaN|Infinity)" ": null" json "${json}")
set(fixed name run_name run_type aggregate_name aggregate_unit family_index
    per_family_instance_index repetitions repetition_index threads iterations
    real_time cpu_time time_unit error_occurred error_message label)
string(JSON n LENGTH "${json}" benchmarks)
math(EXPR last "${n} - 1")

set(counters)
foreach(i RANGE ${last})
  string(JSON run GET "${json}" benchmarks ${i})
  string(JSON n_keys LENGTH "${run}")
  math(EXPR last_key "${n_keys} - 1")
  foreach(k RANGE ${last_key})
    string(JSON key MEMBER "${run}" ${k})
    if(NOT key IN_LIST fixed AND NOT key IN_LIST counters)
      list(APPEND counters ${key})
    endif()
  endforeach()
endforeach()

set(columns name aggregate_name iterations real_time cpu_time time_unit error_message)
list(JOIN columns "," header)
set(text "${header}")
foreach(c IN LISTS counters)
  string(APPEND text ",${c}")
endforeach()
string(APPEND text "\n")
foreach(i RANGE ${last})
  string(JSON run GET "${json}" benchmarks ${i})
  set(row)
  foreach(c IN LISTS columns counters)
    string(JSON value ERROR_VARIABLE missing GET "${run}" ${c})
    if(missing)
      set(value "")
    elseif(value MATCHES "[,\"]")
      string(REPLACE "\"" "\"\"" value "${value}")
      set(value "\"${value}\"")
    endif()
    list(APPEND row "${value}")
  endforeach()
  list(JOIN row "," line)
  string(APPEND text "${line}\n")
endforeach()
file(WRITE "${CSV}" "${text}")

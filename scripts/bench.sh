#!/usr/bin/env bash
# Builds reach_bench (RelWithDebInfo) and runs every benchmark 5 times,
# keeping the aggregates (mean, median, stddev, cv) of each: the console table
# on the terminal and in out/bench/bench.txt, JSON in out/bench/bench.json,
# CSV (a column per counter) in out/bench/bench.csv, and the medians as
# Markdown: docs/perf.md for a run of every benchmark (commit it: README
# quotes it), out/bench/perf.md when arguments narrow the run. Read cpu_time
# on a loaded machine. Extra arguments go to the benchmark, e.g.
#   scripts/bench.sh --benchmark_filter=Limb
# REACH_BENCH_BUILD_DIR picks the build tree (default build/).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/deps.sh
build="${REACH_BENCH_BUILD_DIR:-build}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREACH_BUILD_BENCH=ON >/dev/null
cmake --build "$build" -j "${REACH_JOBS:-2}" --target reach_bench

mkdir -p out/bench
"$build/tests/bench/reach_bench" \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out=out/bench/bench.json --benchmark_out_format=json "$@" \
  | tee out/bench/bench.txt
cmake -DJSON=out/bench/bench.json -DCSV=out/bench/bench.csv -P tests/bench/bench_csv.cmake
perf=docs/perf.md
if [ $# -gt 0 ]; then perf=out/bench/perf.md; fi
node tests/bench/perf_md.mjs out/bench/bench.json "$perf"
echo "wrote out/bench/bench.txt, out/bench/bench.json, out/bench/bench.csv, $perf"

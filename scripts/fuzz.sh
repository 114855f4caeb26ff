#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan in
# build-fuzz/, replays each committed corpus (seeds and regression inputs),
# then fuzzes each target for a bounded time and prints its exec count.
# Exits non-zero on any crash, leak, timeout, out-of-memory or sanitizer
# report; the input that did it is left in build-fuzz/fuzz-artifacts/<name>/
# (timed runs), fuzz-artifacts/replay/<name>/ or fuzz-artifacts/open/<name>/,
# never in the working directory (libFuzzer's default).
# scripts/test.sh runs it last, with the CI budget of 60 s per target (11
# targets, 2 at a time: about 6 min after the build); locally run longer,
# e.g. a 10-minute run:
#   FUZZ_SECONDS=600 FUZZ_SEED=0 scripts/fuzz.sh
#
#   FUZZ_SECONDS          fuzzing time per target, whole s (default 60; 0: replay only)
#   FUZZ_TIMED_FATAL      1 (default): a finding of the timed runs fails the script;
#                         0: it is reported (log, artifact, summary line) and the
#                         exit status is the corpus replay's alone
#   FUZZ_SEED             libFuzzer's seed (default 1, so that a CI run explores the
#                         same inputs each time and its result is reproducible;
#                         FUZZ_SEED=0 lets libFuzzer pick one, to explore further)
#   REACH_FUZZ_JOBS       targets fuzzed at the same time (default 2)
#   REACH_FUZZ_TARGETS    a space-separated subset, e.g. "ik_solve ik_csv" (default: all)
#   REACH_FUZZ_BUILD_DIR  the build directory (default build-fuzz)
#   REACH_FUZZ_OPEN=1     fuzz without skipping the open findings (below)
#   REACH_JOBS            build parallelism (default 2)
#
# New inputs the fuzzers find go to build-fuzz/fuzz-corpus/<name>/ (kept
# between runs, never the repository). A crash gets a minimized copy
# committed as tests/fuzz/corpus/<name>/crash-<what> and a fix. A crash whose
# fix is not in yet goes to tests/fuzz/open/<name>/ instead: those inputs are
# replayed and reported (still open, or fixed: move it to corpus/) without
# failing, and the timed runs skip their input class (REACH_FUZZ_SKIP_OPEN=1,
# see the fuzzers) so that they look past them.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${FUZZ_SECONDS:-${REACH_FUZZ_SECONDS:-60}}"
seed="${FUZZ_SEED:-1}"
timed_fatal="${FUZZ_TIMED_FATAL:-1}"
fuzz_jobs="${REACH_FUZZ_JOBS:-2}"
build_jobs="${REACH_JOBS:-2}"
build="${REACH_FUZZ_BUILD_DIR:-build-fuzz}"
start_time=$(date +%s)

if ! [[ "$seconds" =~ ^[0-9]+$ ]]; then
  echo "fuzz: FUZZ_SECONDS must be a non-negative integer (seconds), got '$seconds'" >&2
  exit 2
fi
seconds=$((10#$seconds))
if ! [[ "$seed" =~ ^[0-9]+$ ]]; then
  echo "fuzz: FUZZ_SEED must be a non-negative integer, got '$seed'" >&2
  exit 2
fi

if ! command -v clang++ > /dev/null; then
  echo "fuzz: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
fi

echo "== $build/ (clang, libFuzzer + AddressSanitizer + UndefinedBehaviorSanitizer)"
mkdir -p "$build"
# REACH_SANITIZE puts ASan+UBSan on every library; fuzzer-no-link adds the
# coverage instrumentation libFuzzer steers by. Tests must be on for tests/
# to be configured, but only the fuzz targets are built.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DREACH_BUILD_FUZZERS=ON -DREACH_SANITIZE=ON -DREACH_BUILD_TESTS=ON -DREACH_BUILD_BENCH=OFF \
      -DREACH_WARNINGS_AS_ERRORS=ON \
      -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }

list="$build/tests/fuzz/fuzzers.txt"
if [ ! -f "$list" ]; then
  echo "fuzz: $list missing (tests/fuzz not configured?)" >&2
  exit 1
fi
targets="${REACH_FUZZ_TARGETS:-$(tr '\n' ' ' < "$list")}"
build_targets=()
for t in $targets; do build_targets+=("${t}_fuzzer"); done
cmake --build "$build" -j "$build_jobs" --target "${build_targets[@]}"
built_time=$(date +%s)
echo "fuzz: built ${#build_targets[@]} targets in $((built_time - start_time)) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
# Leaks inside assimp's own loaders are not ours (tests/fuzz/lsan.supp).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# -timeout: one input taking longer is a finding (hang); generous, because
# the machine running this may be shared.
common=(-rss_limit_mb=2048 -timeout=25 -print_final_stats=1)
logs="$build/fuzz-logs"
mkdir -p "$logs"
# libFuzzer writes crash-/timeout-/oom-/leak-<sha1> files to the working
# directory unless told otherwise: the repository root. Each run gets its own.
artifacts_root="$build/fuzz-artifacts"
echo "fuzz: crash artifacts go to $artifacts_root/{replay,open,<target>}/"
failed=0

# 1. Replay: every committed input once, no mutation.
for t in $targets; do
  corpus="tests/fuzz/corpus/$t"
  [ -d "$corpus" ] || continue
  replay_artifacts="$artifacts_root/replay/$t/"
  mkdir -p "$replay_artifacts"
  if "$build/tests/fuzz/${t}_fuzzer" "${common[@]}" -runs=0 -artifact_prefix="$replay_artifacts" \
       "$corpus" > "$logs/$t.replay.log" 2>&1; then
    echo "fuzz: $t: replayed $(find "$corpus" -type f | wc -l) inputs"
  else
    echo "fuzz: $t: REPLAY FAILED (tests/fuzz/corpus/$t); log: $logs/$t.replay.log; artifacts: $replay_artifacts" >&2
    grep -E "FUZZ_CHECK|REACH_ASSERT|ERROR: |runtime error|Running: " "$logs/$t.replay.log" | tail -6 >&2 || true
    failed=1
  fi
done

# Open findings: replayed, reported, not failed on. An input found past the
# other open findings may fail only with their skips on: both are tried.
for t in $targets; do
  open_artifacts="$artifacts_root/open/$t/"
  for f in tests/fuzz/open/"$t"/*; do
    [ -f "$f" ] || continue
    mkdir -p "$open_artifacts"
    open_args=(-rss_limit_mb=2048 -timeout=5 -runs=0 -artifact_prefix="$open_artifacts")
    if "$build/tests/fuzz/${t}_fuzzer" "${open_args[@]}" "$f" > "$logs/$t.open.log" 2>&1 &&
       REACH_FUZZ_SKIP_OPEN=1 "$build/tests/fuzz/${t}_fuzzer" "${open_args[@]}" "$f" \
         > "$logs/$t.open.log" 2>&1; then
      echo "fuzz: $f no longer fails: FIXED? move it to tests/fuzz/corpus/$t/"
    else
      what=$(grep -m1 -oE "(FUZZ_CHECK|REACH_ASSERT)\(.*\) failed|runtime error: .*|ERROR: AddressSanitizer: [a-z-]+|ERROR: libFuzzer: timeout" \
               "$logs/$t.open.log" || echo crash)
      echo "fuzz: $f: still open (${what:0:100})"
    fi
  done
done

# 2. Fuzz each target for $seconds, $fuzz_jobs at a time, past the open findings.
if [ "${REACH_FUZZ_OPEN:-0}" != 1 ]; then export REACH_FUZZ_SKIP_OPEN=1; fi
run_one() {
  local t="$1"
  local scratch="$build/fuzz-corpus/$t" artifacts="$artifacts_root/$t/"
  mkdir -p "$scratch" "$artifacts"
  local corpus=("$scratch")
  [ -d "tests/fuzz/corpus/$t" ] && corpus+=("tests/fuzz/corpus/$t")
  if "$build/tests/fuzz/${t}_fuzzer" "${common[@]}" -max_total_time="$seconds" -seed="$seed" \
       -artifact_prefix="$artifacts" "${corpus[@]}" > "$logs/$t.log" 2>&1; then
    echo ok > "$logs/$t.result"
  else
    echo failed > "$logs/$t.result"
  fi
}

if [ "$seconds" -gt 0 ]; then
  running=0
  for t in $targets; do
    rm -f "$logs/$t.result"
    run_one "$t" &
    running=$((running + 1))
    if [ "$running" -ge "$fuzz_jobs" ]; then
      wait -n || true
      running=$((running - 1))
    fi
  done
  wait || true

  printf '%-16s %12s %10s %8s  %s\n' target execs exec/s corpus result
  for t in $targets; do
    log="$logs/$t.log"
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    size=$(find "$build/fuzz-corpus/$t" -type f | wc -l)
    result=$(cat "$logs/$t.result" 2>/dev/null || echo failed)
    printf '%-16s %12s %10s %8s  %s\n' "$t" "${execs:-?}" "${rate:-?}" "$size" "$result"
    if [ "$result" != ok ]; then
      if [ "$timed_fatal" = 1 ]; then failed=1; fi
      echo "fuzz: $t FAILED; log: $log; artifacts: $artifacts_root/$t/" >&2
      grep -E "FUZZ_CHECK|REACH_ASSERT|ERROR: |runtime error|SUMMARY|Test unit written" "$log" | tail -8 >&2 || true
    fi
  done
fi

echo "fuzz: total $(( $(date +%s) - start_time )) s (build $((built_time - start_time)) s)"
exit "$failed"

#!/usr/bin/env bash
# Installs what it needs, builds, and passes the whole test suite twice: once
# in build/ (RelWithDebInfo), once in build-asan/ under AddressSanitizer +
# UndefinedBehaviorSanitizer; then builds the libFuzzer targets with clang in
# build-fuzz/, replays their corpora and fuzzes each for FUZZ_SECONDS
# (default 60: CI's budget; scripts/fuzz.sh). Any failure fails the command:
# a test, a sanitizer report, a crash while replaying a corpus, or a finding
# of the timed runs (FUZZ_TIMED_FATAL=0 only reports those).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/deps.sh
jobs="${REACH_JOBS:-2}"

# Line tables only (-g1): full -g doubled the compile time of the test suite
# (Eigen, GoogleTest), and stack traces, sanitizer reports included, keep
# their file:line. ASan's build is -O1, as ASan recommends: -O2 cost another
# 20% of its compile time for no finding it would make.
echo "== build/ (RelWithDebInfo)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== build-asan/ (AddressSanitizer + UndefinedBehaviorSanitizer)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREACH_SANITIZE=ON \
      -DREACH_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"

echo "== build-fuzz/ (libFuzzer targets, clang)"
# The corpus replay (every seed and every fixed finding) and the timed runs
# both fail the command. The timed runs are seeded (FUZZ_SEED, default 1),
# and on a clean clone start from an empty scratch corpus, so CI explores the
# first inputs of the same sequence every time; 600 s runs of that sequence
# found nothing (README), and a finding there is a new bug to fix.
FUZZ_TIMED_FATAL="${FUZZ_TIMED_FATAL:-1}" scripts/fuzz.sh

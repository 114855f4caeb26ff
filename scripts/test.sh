#!/usr/bin/env bash
# Installs what it needs, builds, and passes the whole test suite twice: once
# in build/ (RelWithDebInfo), once in build-asan/ under AddressSanitizer +
# UndefinedBehaviorSanitizer; then builds the libFuzzer targets with clang in
# build-fuzz/, replays their corpora and fuzzes each for FUZZ_SECONDS
# (default 60: CI's budget; scripts/fuzz.sh). Any failure, a crash while
# replaying a corpus included, fails the command; what the timed runs find is
# reported (FUZZ_TIMED_FATAL=1 makes it fatal too).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/deps.sh
jobs="${REACH_JOBS:-2}"

# Line tables only (-g1): full -g doubled the compile time of the test suite
# (Eigen, GoogleTest), and stack traces, sanitizer reports included, keep
# their file:line. ASan's build is -O1, as ASan recommends: -O2 cost another
# 20% of its compile time for no finding it would make.
echo "== build/ (RelWithDebInfo)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREACH_WARNINGS_AS_ERRORS=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== build-asan/ (AddressSanitizer + UndefinedBehaviorSanitizer)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREACH_SANITIZE=ON -DREACH_WARNINGS_AS_ERRORS=ON \
      -DREACH_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"

echo "== build-fuzz/ (libFuzzer targets, clang)"
# The corpus replay (every seed and every fixed finding) fails the command.
# The timed runs report what they find without failing it: ik_solve's still
# finds open solver edge cases within its 60 s (tests/fuzz/open/README.md),
# which would otherwise block every change until they are fixed.
FUZZ_TIMED_FATAL="${FUZZ_TIMED_FATAL:-0}" scripts/fuzz.sh

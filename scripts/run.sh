#!/usr/bin/env bash
# Installs what it needs, builds, and runs the main job: `reach ik` on the
# example goals in resources/goals/example.csv, printing one solution per goal.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${REACH_JOBS:-2}" --target reach
build/demos/reach ik --limb right-arm < resources/goals/example.csv

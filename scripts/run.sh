#!/usr/bin/env bash
# The main job: installs what it needs, builds the `reach` program and runs
# `reach run` on the default scene (resources/scenes/default.xml), rendered
# headless (EGL on Mesa's llvmpipe: no display or GPU needed). It prints the
# summary table (targets reached, failures by reason, IK time per tick,
# render frame rate) and writes out/default/: default.mp4 and default.gif
# (ffmpeg), default.csv (the per-frame report), default.bvh, PNG frames,
# default_sheet.png (the contact sheet) and default.glb (the motion as glTF).
#
# Arguments go to `reach run`: scripts/run.sh --size 640x480, or another
# scene: scripts/run.sh resources/scenes/figure10.xml.
# `reach ik` (limb IK on CSV goals) keeps working:
#   build/demos/reach ik --limb right-arm < resources/goals/example.csv
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "${REACH_JOBS:-2}" --target reach
build/demos/reach run "$@"

#!/usr/bin/env bash
# Installs the Debian 12 packages ReachIK builds, tests and benchmarks with.
# Safe to rerun: apt-get skips what is already there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev          # reach::ik
  libbullet-dev          # reach::engine (float64 build)
  libgtest-dev libgmock-dev libbenchmark-dev  # tests, tests/bench
  liborocos-kdl-dev      # the KDL peer in tests/bench
  libtinyxml2-dev libassimp-dev  # reach::scene
  assimp-testmodels      # the default character (X/BCN_Epileptic.X) and CMU BVH
  libegl-dev libopengl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri  # reach::render, headless EGL on llvmpipe
  libpng-dev             # PNG frames
  ffmpeg                 # MP4 and GIF output of the demos
  clang libclang-rt-14-dev  # the libFuzzer targets in tests/fuzz (scripts/fuzz.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

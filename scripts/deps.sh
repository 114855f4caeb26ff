#!/usr/bin/env bash
# Installs the Debian 12 packages ReachIK builds, tests and benchmarks with,
# and the Khronos glTF-Validator (npm) that the test suite runs on the
# exports, into tools/gltf_validator/node_modules (gitignored) at the version
# its package-lock.json pins. Safe to rerun: what is there is skipped.
set -euo pipefail
cd "$(dirname "$0")/.."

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
# Node.js and npm run the glTF-Validator; a node and npm already on the PATH
# (another distribution's) do as well.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

validator=tools/gltf_validator
if ! (cd "$validator" && node -e "
    const want = require('./package.json').dependencies['gltf-validator'];
    process.exit(require('./node_modules/gltf-validator/package.json').version === want ? 0 : 1);" 2>/dev/null); then
  echo "deps: installing the glTF-Validator into $validator/node_modules"
  (cd "$validator" && npm ci --no-audit --no-fund --loglevel=error)
fi

#!/usr/bin/env bash
# Sets skinpose up on a fresh Debian 12 machine: installs every dependency from Debian's
# packages by name, builds Release into build/, and runs the main job on the shipped defaults.
# Re-running is cheap: apt skips what is installed, the build is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  g++ cmake ninja-build pkg-config
  libtorch-dev libopenblas0-pthread      # LibTorch 1.13 (CPU) with the threaded OpenBLAS
  libeigen3-dev libfmt-dev nlohmann-json3-dev libcli11-dev
  libtinygltf-dev libstb-dev libassimp-dev libmeshoptimizer-dev zlib1g-dev libzip-dev
  libcpp-httplib-dev                     # skinpose serve
  libgloo-dev                            # headers of c10d's Gloo backend (data-parallel training)
  libgtest-dev libgmock-dev libbenchmark-dev
  assimp-testmodels                      # characters made elsewhere, read by tests in place
  assimp-utils                           # the assimp CLI: converts one of them to an animated GLB in a test
  pybind11-dev python3-dev python3-numpy python3-pytest  # `import skinpose` (build/python) and its tests
  nodejs                                 # the serve page's three.js and its browser test come from the npm registry
  clang libfuzzer-14-dev                 # the fuzz targets (scripts/fuzz.sh; CI runs their smoke)
  dpkg-dev file                          # cpack -G DEB reads the packages' dependencies with dpkg-shlibdeps
)
# Debian's Blender runs the add-on's test (tests/blender/); without its recommends it installs in ~35 s.
# Debian's Chromium runs the page's browser test (tests/web/).
# minetest-data's blocky player (player_api/models/character.b3d) is read by the assimp, animation and real-character tests.
lean_packages=(blender chromium minetest-data)

# The packages among "$@" that are not installed, one per line.
not_installed() {
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || echo "$package"
  done
}
mapfile -t missing < <(not_installed "${packages[@]}")
mapfile -t lean_missing < <(not_installed "${lean_packages[@]}")
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
if ((${#missing[@]} + ${#lean_missing[@]})); then
  echo "setup: installing ${missing[*]} ${lean_missing[*]}"
  $sudo apt-get update -qq
  ((${#missing[@]} == 0)) || DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
  ((${#lean_missing[@]} == 0)) || DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${lean_missing[@]}"
fi

# npm ships with some builds of nodejs; Debian's own has it as a package of its own.
if ! command -v npm > /dev/null; then
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends npm
fi
# three.js for the page (web/, put beside the binary by the build) and playwright-core for its
# test (no browser download: the test drives Debian's Chromium), pinned by their lock files.
npm ci --prefix web --no-audit --no-fund --loglevel=error
npm ci --prefix tests/web --no-audit --no-fund --loglevel=error

jobs=$(nproc)
# SKINPOSE_TORCH_PREFIX builds against another LibTorch than Debian's, e.g. a CUDA one from pip:
#   SKINPOSE_TORCH_PREFIX=$(python3 -c 'import torch; print(torch.utils.cmake_prefix_path)') bash scripts/setup.sh
torch_prefix=()
[[ -z ${SKINPOSE_TORCH_PREFIX:-} ]] || torch_prefix=(-DCMAKE_PREFIX_PATH="$SKINPOSE_TORCH_PREFIX")
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${torch_prefix[@]}"
cmake --build build --parallel "$jobs"

# The page's example bodies and poses (generated; needs MakeHuman's data).
bash scripts/web_examples.sh
# The main job on the shipped defaults: a transfer between two generated bodies, OBJ and PNG.
bash scripts/main_job.sh

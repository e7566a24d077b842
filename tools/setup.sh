#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install the packages, build, render the default room.
#   ./tools/setup.sh            (as root, or with sudo available)
# Result: build/lampa and build/room.png. Environment: LAMPA_BUILD_TYPE (default Release),
# LAMPA_SKIP_APT=1 to skip the package step.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(libxml2-utils 
  build-essential cmake ninja-build pkg-config git python3
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglm-dev libtinygltf-dev nlohmann-json3-dev libpng-dev libstb-dev libcli11-dev
  libglfw3-dev libimgui-dev
  libosmesa6-dev libgl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  libgtest-dev libbenchmark-dev
  xvfb xauth python3-jsonschema python3-yaml chromium jq
  apitrace apitrace-tracers mesa-utils libsnappy-dev libx11-dev
  clang libclang-rt-14-dev ccache
)

if [ "${LAMPA_SKIP_APT:-0}" != "1" ]; then
  SUDO=""
  if [ "$(id -u)" != "0" ]; then SUDO="sudo"; fi
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  # Node.js runs the Khronos glTF-Validator in the tests; keep an existing installation (e.g. NodeSource's,
  # which bundles npm and conflicts with Debian's npm package).
  command -v node >/dev/null || missing+=(nodejs)
  command -v npm >/dev/null || missing+=(npm)
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "setup: all packages present"
  fi
fi

echo "setup: configuring and building (build/)"
source tools/ccache_env.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${LAMPA_BUILD_TYPE:-Release}" "${lampa_launcher[@]}" >/dev/null
ninja -C build

echo "setup: rendering the default room"
./build/lampa render scenes/room.gltf -o build/room.png --size 1280x720
echo "setup: done. The room is at build/room.png; run the tests with: ctest --test-dir build --output-on-failure"

#!/usr/bin/env bash
# Installs the Debian 12 packages glint needs to build, test and benchmark.
# Idempotent: packages that are already installed are skipped, and apt is only
# touched when something is missing. Safe to call from every entry point.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  # Test scripts (tests/check_*.py, scripts/make-environment.py, the fuzz seeds): CMake
  # requires Python 3 for the tests, and a minimal Debian 12 image does not have it.
  python3
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools libglm-dev libtinygltf-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libstb-dev libcli11-dev libbenchmark-dev
  # SPIR-V reflection of every shader's bindings (engine/gpu/shader_reflection.cpp)
  libspirv-cross-c-shared-dev
  # The asan preset (CI): clang 14, its sanitizer and libFuzzer runtimes, llvm-symbolizer.
  clang-14 libclang-rt-14-dev llvm-14
  # glint-view: window, panel, and its CTests under a virtual X server
  libglfw3-dev libimgui-dev xvfb xauth
  # glint-reference: the ray-traced reference (Embree 3)
  libembree-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian 12 packages odam builds, runs and tests with. Nothing else is fetched.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config
  clang-format-14                     # the C++ style check (tools/format.sh)
  clang-14 libclang-rt-14-dev         # the fuzz targets (tools/fuzz.sh): clang++-14, libFuzzer, ASan, UBSan
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools spirv-tools vulkan-tools
  libeigen3-dev nlohmann-json3-dev libgtest-dev
  libopencv-dev libceres-dev
  python3 python3-torch python3-torchvision
  libopenblas0-pthread                # PyTorch's BLAS in the benchmarks' baseline (docs/kernels.md, "Baselines")
  libjs-three                         # three.js, inlined into map.html (docs/viewer.md)
  chromium python3-pil python3-numpy  # map.html's test in a headless browser
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

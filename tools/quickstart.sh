#!/usr/bin/env bash
# The README's first command: install, build, and run the main job on this machine's GPU (or
# lavapipe): list the Vulkan devices, then run the demo network against its CPU reference.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
./build/tools/odam devices
./build/tools/odam demo

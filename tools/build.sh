#!/usr/bin/env bash
# Configures and builds odam in ./build (warnings are errors). Usage: tools/build.sh [cmake args]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DODAM_WERROR=ON "$@" >/dev/null
cmake --build build --parallel "$(nproc)"

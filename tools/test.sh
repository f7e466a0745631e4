#!/usr/bin/env bash
# The README's second command (and CI's): install, build, and run the whole test suite with the
# Khronos validation layer on. The output ends with ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
cd build
ctest --output-on-failure --parallel "$(nproc)" --timeout 600

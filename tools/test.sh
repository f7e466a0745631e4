#!/usr/bin/env bash
# The README's second command (and CI's): install, build, and run the whole test suite with the
# Khronos validation layer on. The output ends with ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/format.sh --check
bash tools/build.sh -DBUILD_TESTING=ON
# odam must also build without its tests (-DBUILD_TESTING=OFF): nothing in the product may need
# a target of tests/. Reconfiguring this tree relinks odam if that changes its link line, which
# is the failure to catch, in seconds; a second tree would compile two thirds of the build again.
cmake -S . -B build -DBUILD_TESTING=OFF >/dev/null
cmake --build build --target odam
cmake -S . -B build -DBUILD_TESTING=ON >/dev/null
# The fuzz targets, briefly (about a minute; tools/fuzz.sh --runs N for a long run).
bash tools/fuzz.sh
cd build
ctest --output-on-failure --parallel "$(nproc)" --timeout 600

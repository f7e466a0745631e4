#!/usr/bin/env bash
# The README's second command (and CI's): install, build, and run the whole test suite with the
# Khronos validation layer on, then the fuzz targets and the sanitizer job. The output ends with
# the sanitizer job's ctest summary.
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
(cd build && ctest --output-on-failure --parallel "$(nproc)" --timeout 600)
# The fuzz targets, briefly (about a minute; tools/fuzz.sh --runs N for a long run).
bash tools/fuzz.sh
# The sanitizer job (docs/reliability.md): the readers', evaluation's, back-end's and CLI tests
# again under ASan and UBSan.
bash tools/test_sanitized.sh --ci

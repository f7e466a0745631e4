#!/usr/bin/env bash
# The sanitizer build (docs/reliability.md, "Sanitizer build"): odam and its tests built with ASan
# and UBSan in ./build-asan, and the whole suite run with leak detection and the Khronos
# validation layer on. Usage: tools/test_sanitized.sh [ctest args, e.g. -R Gemm]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DODAM_SANITIZE=address,undefined \
  -DBUILD_TESTING=ON >/dev/null
cmake --build build-asan --parallel "$(nproc)"
# abort_on_error=0: a report ends the process with an exit code, which ctest shows as a failure.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ODAM_VALIDATION=1  # also for the python tests' odam runs; a test that sets it keeps its own
cd build-asan
ctest --output-on-failure --parallel "$(nproc)" --timeout 900 "$@"

#!/usr/bin/env bash
# The sanitizer build (docs/reliability.md, "Sanitizer build"): odam and its tests built with ASan
# and UBSan, run with leak detection and the Khronos validation layer on.
#   tools/test_sanitized.sh [ctest args, e.g. -R Gemm]   the whole suite, in ./build-asan
#                                                        (RelWithDebInfo: stacks with lines)
#   tools/test_sanitized.sh --ci [ctest args]            CI's job, in ./build-asan-ci: -O1 without
#       debug info, the tests of the readers (io), the evaluation, the back-end and every CLI test,
#       plus the command-line and leak-probe checks; the Python mirrors' checks and the GPU-check
#       script's test (it needs the runtime tests) are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
ci=0
if [ "${1:-}" = "--ci" ]; then
  ci=1
  shift
fi
if [ $ci = 1 ]; then
  build=build-asan-ci
  cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DODAM_SANITIZE=address,undefined -DODAM_HOST_TEST_DIRS="io;eval;backend" -DBUILD_TESTING=ON >/dev/null
  cmake --build $build --parallel "$(nproc)" --target odam odam_host_tests odam_leak_probe
  # Not built here: the Python mirrors' checks, and the runtime tests (ctest's placeholder for them,
  # and their 8-lane run), which tools/gpu_check.sh also runs, so its check is left out too (the
  # main suite runs them all).
  set -- -E '^python\.|^odam_runtime_tests_NOT_BUILT$|^runtime\.kernels_at_8_lanes$|^tools\.gpu_check_quick$' "$@"
else
  build=build-asan
  cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DODAM_SANITIZE=address,undefined \
    -DODAM_HOST_TEST_DIRS="" -DBUILD_TESTING=ON >/dev/null
  cmake --build $build --parallel "$(nproc)"
fi
# abort_on_error=0: a report ends the process with an exit code, which ctest shows as a failure.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
# lavapipe stays loaded until the process ends. Mesa 22.3.6-1+deb12u2 allocates 128 bytes once,
# in vkCreateInstance and keeps them while it is loaded; when the loader unloads the driver at
# vkDestroyInstance, LeakSanitizer reports the block, with "<unknown module>"
# frames that no suppression can name (leak_probe clean showed it, destroying everything).
# Loaded, the block stays reachable and is not a leak, while a VkBuffer that odam forgets is still
# reported (leak_probe vulkan). verify_asan_link_order=0 lets the preload sit before ASan's runtime.
lvp=$(sed -n 's/.*"library_path": *"\([^"]*\)".*/\1/p' /usr/share/vulkan/icd.d/lvp_icd.*.json 2>/dev/null | head -1)
if [ -n "$lvp" ] && [ -f "$lvp" ]; then
  export LD_PRELOAD="$lvp${LD_PRELOAD:+:$LD_PRELOAD}"
  ASAN_OPTIONS="$ASAN_OPTIONS:verify_asan_link_order=0"
fi
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ODAM_VALIDATION=1  # also for the python tests' odam runs; a test that sets it keeps its own
cd $build
ctest --output-on-failure --parallel "$(nproc)" --timeout 900 "$@"

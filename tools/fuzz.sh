#!/usr/bin/env bash
# The fuzz targets of tests/fuzz (docs/reliability.md, "Fuzzing"): builds them with clang-14,
# ASan, UBSan and libFuzzer in ./build-fuzz, writes the seed corpora from the project's fixtures,
# and runs each target on its seeds, its regression inputs (tests/fuzz/regressions/<target>/) and
# then mutations. Any finding fails the script: a crash, a sanitizer report, a hang of 10 s, more
# than 2 GB of memory, or an exception other than odam::Error; libFuzzer keeps the input in
# build-fuzz/fuzz/findings/<target>/. New coverage accumulates in build-fuzz/fuzz/corpus/<target>/.
# Usage: tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]   (default 4 s each, about a minute in all)
#        tools/fuzz.sh --runs N [TARGET...]               (N executions each, for long runs)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
limit=(-max_total_time=4)
if [ "${1:-}" = --runs ]; then
  limit=(-runs="$2")
  shift 2
elif [[ "${1:-}" =~ ^[0-9]+$ ]]; then
  limit=(-max_total_time="$1")
  shift
fi

# $CMAKE_CXX_COMPILER_LAUNCHER (e.g. ccache), when set, is passed on.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DODAM_FUZZ=ON \
  -DBUILD_TESTING=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER"} \
  >/dev/null
cmake --build build-fuzz --target odam_fuzz --parallel "$(nproc)"

work=$root/build-fuzz/fuzz
if [ ! -f "$work/checkpoints/expected.json" ]; then
  /usr/bin/python3 tools/python/make_checkpoint_fixtures.py "$work/checkpoints"
fi
rm -rf "$work/seeds"
build-fuzz/tests/fuzz/odam_fuzz_seeds "$work/seeds" "$root" "$work/checkpoints"

export ASAN_OPTIONS=abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
dict_of() {
  case "$1" in
    pickle | zip | checkpoint_pth) echo pickle ;;
    associator_config) echo yaml ;;
    ply) echo ply ;;
    matrix_rows | intrinsics) ;;
    *) echo json ;;
  esac
}
# From libFuzzer's last status line ("#N DONE cov: C ft: F corp: K/S ...") and its final statistics.
status_field() { sed -nE "s/.* $2: ([0-9]+).*/\\1/p" <<<"$1"; }
final_stat() { sed -nE "s/^stat::$2: *([0-9]+).*/\\1/p" "$1" | tail -n 1; }
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(pickle zip checkpoint_pth checkpoint_safetensors detections ground_truth predictions
  map fit_input associator_config ply matrix_rows intrinsics scan2cad)
failed=()
printf '%-24s %12s %9s %7s %7s %7s\n' target executions exec/s cov ft corpus
for t in "${targets[@]}"; do
  bin=build-fuzz/tests/fuzz/fuzz_$t
  [ -x "$bin" ] || { echo "fuzz.sh: no fuzz target '$t' ($bin)" >&2; exit 2; }
  mkdir -p "$work/corpus/$t" "$work/findings/$t" "$work/logs"
  dirs=("$work/corpus/$t" "$work/seeds/$t")
  [ -d "tests/fuzz/regressions/$t" ] && dirs+=("tests/fuzz/regressions/$t")
  dict=$(dict_of "$t")
  log=$work/logs/$t.log
  status=0
  "$bin" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/findings/$t/" ${dict:+-dict="tests/fuzz/dicts/$dict.dict"} "${dirs[@]}" >"$log" 2>&1 &
  pid=$!
  wait "$pid" || status=$?
  # A target that fails leaves its scratch directory behind (tests/fuzz/harness.h removes it at exit).
  rm -rf "/dev/shm/odam_fuzz_$pid" "${TMPDIR:-/tmp}/odam_fuzz_$pid"
  last=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
  printf '%-24s %12s %9s %7s %7s %7s\n' "$t" "$(final_stat "$log" number_of_executed_units)" \
    "$(final_stat "$log" average_exec_per_sec)" "$(status_field "$last" cov)" "$(status_field "$last" ft)" \
    "$(status_field "$last" corp)"
  if [ "$status" -ne 0 ]; then
    failed+=("$t")
    echo "---- $t: finding (exit $status), from $log:" >&2
    grep -E 'ERROR|SUMMARY|runtime error|deadly signal|terminate called|what\(\)|Test unit written|^ +#[0-9]+ ' "$log" |
      head -n 40 >&2 || true
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz.sh: findings in ${failed[*]}; the inputs are in $work/findings/<target>/" >&2
  exit 1
fi

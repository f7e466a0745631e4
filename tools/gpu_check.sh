#!/usr/bin/env bash
# One prepared check for a machine with a GPU (docs/kernels.md, "GPU check"): builds odam (Release,
# with tests), lists the Vulkan devices, picks the GPU (else lavapipe), runs the kernel and network
# tests there with the validation layer, `odam bench kernels`, `odam profile` of the full detector
# at 1071x800 and `odam bench associate`, each beside PyTorch CUDA in the same run where torch sees
# CUDA, and writes one Markdown report. Every step is timed; a failed step is recorded and the
# script goes on; after the budget the remaining steps are listed as skipped. It needs no GPU.
#
# Usage: tools/gpu_check.sh [--out FILE] [--budget S] [--quick] [--no-build] [--build-dir DIR]
#                           [--device NAME|INDEX] [--jobs N]
#   --out FILE      the report (default gpu_check_report.md)
#   --budget S      seconds for the whole run, build included (default 480); steps that would start
#                   after it are skipped, a step still running at it is stopped
#   --quick         small sizes and test subsets (about a minute on lavapipe without the build)
#   --no-build      use the build folder as it is
#   --build-dir DIR the build folder (default build)
#   --device D      the Vulkan device (index or name substring) instead of the first GPU
#   --jobs N        build and test parallelism (default: the number of cores)
# Exit code: 0 when no step failed (skipped steps included), 1 when one did, 2 on bad arguments.
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
out=gpu_check_report.md
budget=480
quick=0
build=1
build_dir=build
device=""
jobs=$(nproc 2>/dev/null || echo 2)
python=/usr/bin/python3
usage() { sed -n '2,/^# Exit code/s/^# \{0,1\}//p' "$0"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs a file}; shift 2 ;;
    --budget) budget=${2:?--budget needs seconds}; shift 2 ;;
    --quick) quick=1; shift ;;
    --no-build) build=0; shift ;;
    --build-dir) build_dir=${2:?--build-dir needs a folder}; shift 2 ;;
    --device) device=${2:?--device needs a name or index}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "gpu_check.sh: unknown option $1 (--help lists them)" >&2; exit 2 ;;
  esac
done
case "$budget" in ''|*[!0-9]*) echo "gpu_check.sh: --budget expects seconds, got '$budget'" >&2; exit 2 ;; esac
case "$jobs" in ''|*[!0-9]*|0) echo "gpu_check.sh: --jobs expects a positive number, got '$jobs'" >&2; exit 2 ;; esac
case "$build_dir" in /*) ;; *) build_dir=$root/$build_dir ;; esac
case "$out" in /*) ;; *) out=$PWD/$out ;; esac
cd "$root" || exit 2
export root python build_dir jobs  # for the steps that are functions of this script

start=$(date +%s)
deadline=$((start + budget - 15))  # the last seconds write the report
work=$(mktemp -d "${TMPDIR:-/tmp}/odam_gpu_check.XXXXXX")
trap 'rm -rf "$work"' EXIT
odam=$build_dir/tools/odam

# ---- step bookkeeping -------------------------------------------------------------------------
names=() statuses=() seconds=() figures=() commands=() logs=()
failed=0
note() { echo "gpu_check: $*"; }
left() { echo $((deadline - $(date +%s))); }
# record NAME STATUS SECONDS FIGURES COMMAND LOG
record() {
  names+=("$1") statuses+=("$2") seconds+=("$3") figures+=("$4") commands+=("$5") logs+=("$6")
  note "$1: $2 (${3}s)${4:+ - $4}"
}
# skip NAME REASON
skip() { record "$1" "skipped ($2)" 0 "" "" ""; }
# step NAME MIN_SECONDS MAX_SECONDS FIGURES_FN CMD... : runs CMD for at most MAX_SECONDS and what is
# left of the budget (skipped when less than MIN_SECONDS is left), so that one slow step (the
# kernel tests on lavapipe) leaves time to the others; FIGURES_FN LOG prints the one-line figures.
step() {
  local name=$1 min=$2 max=$3 fig=$4
  shift 4
  local remaining limit
  remaining=$(left)
  if [ "$remaining" -lt "$min" ]; then
    skip "$name" "budget: ${remaining}s left, needs about ${min}s"
    return 99
  fi
  limit=$((remaining < max ? remaining : max))
  local log=$work/step${#names[@]}.log t0 rc status
  t0=$(date +%s)
  if [ "$(type -t "$1")" = function ]; then  # a function of this script, in a shell of its own
    timeout --kill-after=10 "$limit" bash -o pipefail -c "$(declare -f "$1"); $1" > "$log" 2>&1
  else
    timeout --kill-after=10 "$limit" "$@" > "$log" 2>&1
  fi
  rc=$?
  local took=$(($(date +%s) - t0))
  if [ $rc -eq 0 ]; then
    status=ok
  elif [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
    [ "$limit" -lt "$max" ] && status="stopped (budget spent after ${took}s)" || status="stopped (step limit of ${max}s)"
  else
    status="FAILED (exit $rc)"
    failed=1
  fi
  record "$name" "$status" "$took" "$($fig "$log" 2>/dev/null | tr '\n' ' ' | sed 's/ *$//')" "$*" "$log"
  return $rc
}
no_figures() { :; }

# ---- prerequisites ----------------------------------------------------------------------------
missing=()
need_cmd() { command -v "$1" > /dev/null 2>&1 || missing+=("$2 (command $1; apt-get install $2)"); }
need_file() {
  local pkg=$1 what=$2
  shift 2
  local f
  for f in "$@"; do [ -e "$f" ] && return 0; done
  missing+=("$pkg ($what; apt-get install $pkg)")
}
if [ $build -eq 1 ]; then
  need_cmd cmake cmake
  need_cmd ninja ninja-build
  need_cmd g++ g++
  need_cmd glslangValidator glslang-tools
  need_file libvulkan-dev vulkan/vulkan.h /usr/include/vulkan/vulkan.h
  need_file libeigen3-dev Eigen /usr/include/eigen3/Eigen/Core
  need_file libceres-dev Ceres /usr/include/ceres/ceres.h
  need_file libopencv-dev OpenCV /usr/include/opencv4/opencv2/core.hpp
  need_file nlohmann-json3-dev nlohmann/json.hpp /usr/include/nlohmann/json.hpp
  need_file libgtest-dev GoogleTest /usr/include/gtest/gtest.h
fi
vk_dirs=(/usr/share/vulkan /etc/vulkan /usr/local/share/vulkan "$HOME/.local/share/vulkan")
need_file libvulkan1 "the Vulkan loader libvulkan.so.1" /usr/lib/x86_64-linux-gnu/libvulkan.so.1 /usr/lib/aarch64-linux-gnu/libvulkan.so.1 /usr/lib64/libvulkan.so.1 /usr/lib/libvulkan.so.1
layer_files=()
for d in "${vk_dirs[@]}" ${VK_LAYER_PATH:+${VK_LAYER_PATH//:/ }} ${VK_ADD_LAYER_PATH:+${VK_ADD_LAYER_PATH//:/ }}; do
  layer_files+=("$d/explicit_layer.d/VkLayer_khronos_validation.json" "$d/VkLayer_khronos_validation.json")
done
need_file vulkan-validationlayers "VK_LAYER_KHRONOS_validation, which the tests run with" "${layer_files[@]}"
icds=$(ls /usr/share/vulkan/icd.d/*.json /etc/vulkan/icd.d/*.json 2> /dev/null | tr '\n' ' ')
[ -n "$icds" ] || missing+=("a Vulkan driver (no ICD file in /usr/share/vulkan/icd.d or /etc/vulkan/icd.d; apt-get install mesa-vulkan-drivers for lavapipe)")
have_torch=0 torch_cuda=0 torch_line="no $python"
if [ -x "$python" ]; then
  torch_line=$("$python" - 2>&1 <<'PY' | tail -1
try:
    import torch
    cuda = torch.cuda.is_available()
    name = torch.cuda.get_device_name(0) if cuda else "-"
    print(f"torch {torch.__version__} cuda {int(cuda)} CUDA {torch.version.cuda}, device {name}")
except Exception as e:
    print(f"error {type(e).__name__}: {e}")
PY
  )
  case "$torch_line" in
    torch*) have_torch=1; [ "$(echo "$torch_line" | cut -d' ' -f4)" = 1 ] && torch_cuda=1 ;;
  esac
fi
[ $have_torch -eq 1 ] || missing+=("python3-torch (PyTorch baselines and test fixtures: $torch_line; apt-get install python3-torch python3-torchvision)")
for m in "${missing[@]}"; do echo "missing: $m"; done
record prerequisites "$([ ${#missing[@]} -eq 0 ] && echo ok || echo "${#missing[@]} missing")" 0 \
  "$([ ${#missing[@]} -eq 0 ] && echo "all found" || printf '%s; ' "${missing[@]}" | sed 's/; $//')" "" ""
build_missing=$(printf '%s\n' "${missing[@]}" | grep -v -e '^python3-torch' -e '^libvulkan1' -e '^vulkan-validationlayers' -e '^a Vulkan driver' | cut -d' ' -f1 | tr '\n' ' ')

# ---- build ------------------------------------------------------------------------------------
build_figures() { grep -Eo '\[[0-9]+/[0-9]+\]' "$1" | tail -1 | sed 's/^/ninja steps /'; }
do_build() {
  local launcher=()
  command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON "${launcher[@]}" &&
    cmake --build "$build_dir" --parallel "$jobs"
}
if [ $build -eq 0 ]; then
  skip build "--no-build: using $build_dir"
elif [ -n "${build_missing// /}" ]; then
  skip build "missing prerequisites: $build_missing"
else
  step build 30 "$budget" build_figures do_build
fi
for bin in "$odam" "$build_dir/tests/odam_runtime_tests" "$build_dir/tests/host/odam_host_tests"; do
  [ -x "$bin" ] || continue
  libs=$(ldd "$bin" 2> /dev/null | awk '/not found/ {print $1}' | tr '\n' ' ')
  if [ -n "$libs" ]; then
    echo "missing: shared libraries of $bin: $libs"
    record "shared libraries" "FAILED" 0 "${bin#"$build_dir"/} needs $libs" "" ""
    failed=1
  fi
done

# ---- devices ----------------------------------------------------------------------------------
devices_log=$work/devices.txt
pick=""
pick_name="" pick_type="" pick_tier="" pick_driver="" pick_api=""
if [ ! -x "$odam" ]; then
  record devices "FAILED (no $odam)" 0 "" "" ""
  failed=1
else
  step devices 5 60 no_figures "$odam" devices
  cp "${logs[-1]}" "$devices_log" 2> /dev/null || : > "$devices_log"
  # One line per device: index|name|type|tier|driver|api
  table=$(awk '
    /^[* ] \[[0-9]+\] / { if (idx != "") print idx "|" name "|" type "|" tier "|" drv "|" api;
                          idx = $2; gsub(/[\[\]]/, "", idx); name = $0; sub(/^[* ] \[[0-9]+\] /, "", name);
                          type = tier = drv = api = "" }
    /^    type /        { type = $0; sub(/^    type +/, "", type) }
    /^    kernel tier / { tier = $0; sub(/^    kernel tier +/, "", tier) }
    /^    driver /      { drv = $0; sub(/^    driver +/, "", drv) }
    /^    api version / { api = $0; sub(/^    api version +/, "", api) }
    END { if (idx != "") print idx "|" name "|" type "|" tier "|" drv "|" api }' "$devices_log")
  if [ -n "$device" ]; then
    line=$(echo "$table" | awk -F'|' -v d="$device" 'BEGIN { d = tolower(d) }
      ($1 == d) || (d !~ /^[0-9]+$/ && index(tolower($2), d)) { print; exit }')
    [ -n "$line" ] || note "--device '$device' matches no device; odam will refuse it"
  else
    line=$(echo "$table" | awk -F'|' '$3 == "discrete GPU"' | head -1)
    [ -n "$line" ] || line=$(echo "$table" | awk -F'|' '$3 == "integrated GPU" || $3 == "virtual GPU"' | head -1)
    if [ -z "$line" ]; then
      echo "no GPU: running on lavapipe"
      line=$(echo "$table" | awk -F'|' 'tolower($2) ~ /llvmpipe|lavapipe/' | head -1)
      [ -n "$line" ] || line=$(echo "$table" | head -1)
    fi
  fi
  IFS='|' read -r pick pick_name pick_type pick_tier pick_driver pick_api <<< "$line"
  [ -n "$device" ] && [ -z "$pick" ] && pick=$device
  figures[-1]="${pick:+device $pick: $pick_name ($pick_type, $pick_tier tier)}"
fi
on_gpu=0
case "$pick_type" in *GPU*) on_gpu=1 ;; esac
export ODAM_DEVICE=$pick
[ "$pick_tier" = cpu-driver ] && tier_test=CpuTier tier_cfg=cpu || tier_test=PortableTier tier_cfg=portable

# ---- tests ------------------------------------------------------------------------------------
gtest_figures() {
  local p f s
  grep -q '^\[==========\] .* ran' "$1" || { echo "no summary (the run did not end)"; return; }
  p=$(grep -Eo '^\[  PASSED  \] [0-9]+' "$1" | grep -Eo '[0-9]+$' | tail -1)
  f=$(grep -Eo '^\[  FAILED  \] [0-9]+ test' "$1" | grep -Eo '[0-9]+' | tail -1)
  s=$(grep -Eo '^\[  SKIPPED \] [0-9]+ test' "$1" | grep -Eo '[0-9]+' | tail -1)
  # The binaries fail on any validation message a test does not provoke on purpose (ValidationTest does).
  echo "${p:-0} passed, ${f:-0} failed, ${s:-0} skipped; $(grep -c 'odam: vulkan validation' "$1") validation lines in the log"
}
runtime_tests=$build_dir/tests/odam_runtime_tests
host_tests=$build_dir/tests/host/odam_host_tests
if [ $quick -eq 1 ]; then
  kernel_filter="Configs/*${tier_cfg}_spec_f32_min*:Workgroup1d.*:Capabilities.*"
  network_filter="DetectorParity.Tiny${tier_test}:DetectorParity.TinyMinimumLimits${tier_test}:AssociatorParity.Small${tier_test}"
  fixture_configs=tiny
else
  kernel_filter="*"
  network_filter="DetectorParity.*:AssociatorParity.*"
  fixture_configs=full,tiny,tiny_dc5
fi
if [ -x "$runtime_tests" ]; then
  step "kernel tests" 20 "$((budget * 3 / 10))" gtest_figures env ODAM_VALIDATION=1 ODAM_PIPELINE_CACHE=0 "$runtime_tests" --gtest_brief=1 "--gtest_filter=$kernel_filter"
else
  record "kernel tests" "FAILED (no $runtime_tests)" 0 "" "" ""
  failed=1
fi

fixtures=$build_dir/tests/host
export fixtures fixture_configs
# The parity tests' PyTorch fixtures, where the build folder lacks them.
make_fixtures() {
  local c todo=""
  for c in ${fixture_configs//,/ }; do
    [ -f "$fixtures/detector_fixtures/$c/raw.json" ] || todo=${todo:+$todo,}$c
  done
  if [ -n "$todo" ]; then
    "$python" "$root/tools/python/make_detector_fixtures.py" "$fixtures/detector_fixtures" --configs "$todo" || return
  fi
  if [ ! -f "$fixtures/associator_fixtures/small/problems.json" ]; then
    "$python" "$root/tools/python/make_associator_fixtures.py" "$fixtures/associator_fixtures" || return
  fi
  echo "detector fixtures made: ${todo:-none}"
}
if [ ! -x "$host_tests" ]; then
  record "network tests" "FAILED (no $host_tests)" 0 "" "" ""
  failed=1
else
  fixtures_ok=1
  for c in ${fixture_configs//,/ }; do [ -f "$fixtures/detector_fixtures/$c/raw.json" ] || fixtures_ok=0; done
  [ -f "$fixtures/associator_fixtures/small/problems.json" ] || fixtures_ok=0
  if [ $fixtures_ok -eq 0 ] && [ $have_torch -eq 1 ]; then
    step "test fixtures (PyTorch)" 20 "$((budget / 5))" no_figures make_fixtures && fixtures_ok=1
  fi
  if [ $fixtures_ok -eq 1 ]; then
    step "network tests" 20 "$((budget / 5))" gtest_figures env ODAM_VALIDATION=1 ODAM_PIPELINE_CACHE=0 ODAM_DETECTOR_FIXTURES="$fixtures/detector_fixtures" \
      ODAM_ASSOCIATOR_FIXTURES="$fixtures/associator_fixtures" "$host_tests" --gtest_brief=1 "--gtest_filter=$network_filter"
  else
    skip "network tests" "no fixtures in $fixtures and none could be made"
  fi
fi

# ---- benchmarks -------------------------------------------------------------------------------
# "gemm 1000x256x2048 FFN down, packed   12.34 ms    60.6 GFLOP/s ..." -> "gemm ... packed 60.6 GFLOP/s"
# "%-38s %8.2f ms %8.2f GFLOP/s %9.2f ms(gpu) | eigen %8.2f ms %8.2f GFLOP/s | x%.2f of eigen | err %.1e"
bench_figures() {
  awk '/GFLOP\/s/ { name = substr($0, 1, 38); sub(/ +$/, "", name); split(substr($0, 39), f, " ");
                    printf "%s %s GFLOP/s (Eigen %s);\n", name, f[3], f[11] }
       /^dispatch overhead/ { printf "dispatch %s us\n", $3 }' "$1"
}
[ $quick -eq 1 ] && bench_args=(--quick --repeat 2) || bench_args=(--repeat 5)
if [ -x "$odam" ]; then
  step "odam bench kernels" 15 "$((budget / 6))" bench_figures "$odam" bench kernels "${bench_args[@]}"
else
  skip "odam bench kernels" "no $odam"
fi

# The profile's image: 1296x968 (resized to 1071x800 as ScanNet frames are), written without torch.
image=$work/frame.png
py=$python
[ -x "$py" ] || py=python3
"$py" - "$image" <<'PY'
import struct, sys, zlib
w, h = 1296, 968
rows = []
for y in range(h):
    r = bytearray(3 * w)
    for x in range(0, w, 8):
        v = (x * 255 // w, y * 255 // h, ((x // 64 + y // 64) % 2) * 40 + (200 if 300 <= x < 800 and 200 <= y < 600 else 40))
        r[3 * x:3 * x + 24] = bytes(v) * 8
    rows.append(b"\0" + bytes(r[:3 * w]))
chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(b"".join(rows), 6)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
weights=$fixtures/detector_fixtures/full/detector.pth
weights_note="the test suite's random full detector (ResNet-50, 6+6 layers)"
if [ ! -f "$weights" ] && [ $have_torch -eq 1 ] && [ "$(left)" -gt 60 ]; then
  step "full detector weights (PyTorch)" 20 "$((budget / 6))" no_figures "$python" tools/python/make_detector_fixtures.py \
    "$fixtures/detector_fixtures" --configs full
fi
if [ ! -f "$weights" ]; then
  weights=$root/assets/detector.pth
  weights_note="the bundled small detector (no full random model: it needs python3-torch)"
fi
profile_figures() {
  sed -n 's/^network: .*; input \(.*\)/input \1;/p' "$1"
  sed -n 's/^  GPU (sum of dispatches) *\([0-9.]*\) ms/GPU \1 ms;/p' "$1"
  sed -n 's/^  wall per image (host) *\([0-9.]*\) ms.*/wall \1 ms per image;/p' "$1"
  sed -n 's/^  first run (records, builds pipelines) \(.*\)/first run \1;/p' "$1"
  sed -n '/^per stage:/,/^$/s/^  \([a-z_0-9]*\) *\([0-9.]*\) ms.*/\1 \2 ms/p' "$1" | tr '\n' ',' | sed 's/,$//'
}
if [ $quick -eq 1 ]; then
  profile_args=(--short-side 240 --max-size 320 --repeat 1)
  det_size=(--height 240 --width 320 --repeat 2)
  profile_name="odam profile (detector, quick: 320x240)"
else
  profile_args=(--repeat 3)
  det_size=(--height 800 --width 1071 --repeat 5)
  profile_name="odam profile (detector at 1071x800)"
fi
if [ -x "$odam" ] && [ -f "$image" ]; then
  step "$profile_name" 20 "$((budget / 4))" profile_figures "$odam" profile --weights "$weights" --image "$image" "${profile_args[@]}"
else
  skip "$profile_name" "no $odam or no test image"
fi
cuda_figures() { grep -E 'ms per (image|step)' "$1" | head -1 | sed 's/^ *//'; }
if [ $torch_cuda -eq 1 ]; then
  step "PyTorch CUDA detector" 15 "$((budget / 6))" cuda_figures "$python" tools/python/bench_detector.py --device cuda "${det_size[@]}"
else
  skip "PyTorch CUDA detector" "torch.cuda.is_available() is False or no python3-torch"
fi

assoc_figures() {
  sed -n 's/^Vulkan *\([0-9.]* ms per step\).*/Vulkan \1;/p' "$1"
  sed -n 's/^\(PyTorch CPU, 2 threads\) *\([0-9.]* ms per step\).*/\1 \2/p' "$1"
}
[ $quick -eq 1 ] && assoc_args=(--repeat 1) || assoc_args=(--repeat 5)
[ $have_torch -eq 1 ] || assoc_args+=(--weights "$root/assets/associator.pth" --config "$root/assets/associator.yaml")
if [ -x "$odam" ]; then
  step "odam bench associate" 15 "$((budget / 6))" assoc_figures "$odam" bench associate "${assoc_args[@]}"
else
  skip "odam bench associate" "no $odam"
fi
if [ $torch_cuda -eq 1 ]; then
  step "PyTorch CUDA associator" 10 "$((budget / 8))" cuda_figures "$python" tools/python/bench_associator.py --device cuda "${assoc_args[@]}"
else
  skip "PyTorch CUDA associator" "torch.cuda.is_available() is False or no python3-torch"
fi

# ---- report -----------------------------------------------------------------------------------
total=$(($(date +%s) - start))
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2> /dev/null | head -1)
mem=$(awk '/^MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo 2> /dev/null)
os=$(. /etc/os-release 2> /dev/null && echo "$PRETTY_NAME")
gpu_smi="nvidia-smi: not found"
command -v nvidia-smi > /dev/null &&
  gpu_smi=$(nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 | head -4 | tr '\n' ';')
vkinfo="vulkaninfo: not found (apt-get install vulkan-tools)"
command -v vulkaninfo > /dev/null && vkinfo=$(timeout 10 vulkaninfo --summary 2>&1 | head -60)
commit=$(git -C "$root" rev-parse --short HEAD 2> /dev/null || echo unknown)
[ -n "$(git -C "$root" status --porcelain 2> /dev/null)" ] && commit="$commit (with local changes)"
{
  echo "# odam GPU check"
  echo
  echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC'); commit $commit"
  echo "- command: \`tools/gpu_check.sh$([ $quick -eq 1 ] && echo ' --quick')$([ $build -eq 0 ] && echo ' --no-build') --build-dir ${build_dir#$root/} --budget $budget\`"
  echo "- total: ${total} s of a ${budget} s budget; result: $([ $failed -eq 0 ] && echo "no step failed" || echo "SOME STEPS FAILED")"
  [ $on_gpu -eq 1 ] || echo "- **no GPU: running on lavapipe**"
  echo
  echo "## Machine"
  echo
  echo "- CPU: ${cpu:-unknown}, $(nproc 2> /dev/null) cores, ${mem:-?} memory; ${os:-unknown OS}"
  echo "- GPU (nvidia-smi): $gpu_smi"
  echo "- Vulkan device used: ${pick:-none} — ${pick_name:-?} (${pick_type:-?}; driver ${pick_driver:-?}; Vulkan ${pick_api:-?}; ${pick_tier:-?} tier)"
  case "$torch_line" in
    torch*) echo "- PyTorch: $(echo "$torch_line" | cut -d' ' -f2) (/usr/bin/python3); torch.cuda.is_available(): $([ $torch_cuda -eq 1 ] && echo "yes, $(echo "$torch_line" | cut -d' ' -f5-)" || echo no)" ;;
    *) echo "- PyTorch: unavailable ($torch_line)" ;;
  esac
  echo
  echo "## Steps"
  echo
  echo "| step | status | seconds | figures |"
  echo "| --- | --- | --- | --- |"
  for i in "${!names[@]}"; do
    echo "| ${names[$i]} | ${statuses[$i]} | ${seconds[$i]} | ${figures[$i]//|/\\|} |"
  done
  echo
  echo "## Details"
  for i in "${!names[@]}"; do
    [ -n "${logs[$i]}" ] || continue
    echo
    echo "### ${names[$i]}"
    echo
    echo "\`${commands[$i]//$root\//}\`: ${statuses[$i]} in ${seconds[$i]} s"
    echo
    echo '```'
    if [ -f "${logs[$i]}" ]; then
      # The tables in full; long test and build logs by their end.
      case "${names[$i]}" in
        devices | odam\ bench* | PyTorch*) cat "${logs[$i]}" ;;
        odam\ profile*) sed -n '/^device:/,/^network:/p; /^per stage:/,$p' "${logs[$i]}" ;;
        *) grep -v '^\[ *OK *\]\|^\[ RUN' "${logs[$i]}" | tail -40 ;;
      esac
    fi
    echo '```'
  done
  echo
  echo "### vulkaninfo --summary"
  echo
  echo '```'
  echo "$vkinfo"
  echo '```'
  echo
  echo "Profile weights: $weights_note."
} > "$out"
note "report: $out (${total}s)"
exit $failed

#!/usr/bin/env bash
# The detector's time per image on the Vulkan device and, in the same run, the PyTorch reference
# on the CPU with 2 threads, at 1071x800 (a 1296x968 image resized as ScanNet frames are):
# PyTorch with OpenBLAS (the baseline: what a user who cares about CPU speed runs), then with ATLAS
# where it is installed, each printing the BLAS it actually loaded (docs/kernels.md, "Baselines").
# Usage: tools/bench_detector.sh [detector.pth]   (default: the test suite's random full model)
# $ODAM_BUILD names the build folder (default build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${ODAM_BUILD:-build}
weights=${1:-$build/tests/host/detector_fixtures/full/detector.pth}
[ -f "$weights" ] || /usr/bin/python3 tools/python/make_detector_fixtures.py "$build/tests/host/detector_fixtures" --configs full
image=$(mktemp --suffix=.png)
trap 'rm -f "$image"' EXIT
/usr/bin/python3 - "$image" <<'PY'
import sys, torch, torchvision
g = torch.Generator().manual_seed(0)
img = (torch.rand(3, 968, 1296, generator=g) * 60).to(torch.uint8)
img[:, 200:600, 300:800] += 150
torchvision.io.write_png(img, sys.argv[1])
PY
"$build/tools/odam" profile --weights "$weights" --image "$image" --repeat 3 | sed -n '/^per stage/,$p'
# Debian's torch links libblas.so.3; a folder of one BLAS first on the library path picks it.
lib=/usr/lib/x86_64-linux-gnu
for blas in openblas-pthread atlas; do
  if [ ! -f "$lib/$blas/libblas.so.3" ]; then
    echo "PyTorch with $blas: not installed ($lib/$blas/libblas.so.3; tools/install-deps.sh installs OpenBLAS)"
    continue
  fi
  LD_LIBRARY_PATH="$lib/$blas${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
    /usr/bin/python3 tools/python/bench_detector.py --height 800 --width 1071 --repeat 3
done

#!/usr/bin/env bash
# The grid behind odam run's defaults (docs/pipeline.md, "Defaults, by measurement"): the detector
# once per tuning room at a low score threshold, then for each score threshold and association a
# run from the filtered detections, and the min-frames sweep of those maps.
#   tools/tune_map_defaults.sh DETECTOR_AT_LOW_THRESHOLD.pth SEQ_ROOT OUT_DIR ["0.3 0.4 0.5 0.6"] ["iou gnn"]
# SEQ_ROOT holds the tuning sequences (never the evaluation scenes), e.g.
#   ./build/tools/odam synth --out tune --frames 150 --seed 2000 --scenes 5
set -euo pipefail
cd "$(dirname "$0")/.."
detector=$1 root=$2 out=$3 thresholds=${4:-0.3 0.4 0.5 0.6} associations=${5:-iou gnn}
odam=./build/tools/odam python=/usr/bin/python3
mkdir -p "$out"
for seq in "$root"/*/; do
  n=$(basename "$seq")
  [ -f "$out/$n.low.json" ] && continue
  "$odam" run "$seq" --detector "$detector" --association iou --overlays 0 --out "$out/low.$n" > /dev/null 2>&1
  cp "$out/low.$n/detections.json" "$out/$n.low.json"
done
for t in $thresholds; do
  for seq in "$root"/*/; do
    n=$(basename "$seq")
    "$python" - "$out/$n.low.json" "$out/$n.t$t.json" "$t" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for f in d["frames"]:
    keep = [i for i, x in enumerate(f["detections"]) if x["score"] >= float(sys.argv[3])]
    f["detections"] = [f["detections"][i] for i in keep]
    if "instances" in f:
        f["instances"] = [f["instances"][i] for i in keep]
json.dump(d, open(sys.argv[2], "w"))
PY
  done
  for a in $associations; do
    runs=()
    for seq in "$root"/*/; do
      n=$(basename "$seq")
      "$odam" run "$seq" --detections "$out/$n.t$t.json" --association "$a" --min-frames 1 --overlays 0 \
        --out "$out/run.$a.$t.$n" > "$out/run.$a.$t.$n.log" 2>&1
      runs+=("$out/run.$a.$t.$n")
    done
    echo "== score >= $t, association $a"
    "$python" tools/python/min_frames_sweep.py "$odam" "$root" "${runs[@]}"
  done
done

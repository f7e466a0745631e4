#!/usr/bin/env bash
# The bundled detector's passes over synthetic sequences, for train_associator.py --detected:
# for each "SEED STYLE" line on stdin, odam synth renders a 150-frame room (STYLE procedural,
# scan or photo), odam run maps it with the detector (its detections.json is what the associator
# will see; no fit, no overlays), and odam oracle --amodal writes the ground-truth boxes that give
# each detection its instance. Resumable: a finished pass leaves OUT/run/<name>/done.
#
#   printf '5000 procedural\n5100 scan\n' | associator_passes.sh ODAM DETECTOR.pth OUT [JOBS]
#
# Writes OUT/gen/<name> (the sequence, its scan mesh removed), OUT/run/<name> and OUT/run/<name>.log.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: associator_passes.sh ODAM DETECTOR.pth OUT [JOBS] < seed-style lines" >&2
  exit 2
fi
export ODAM=$1 DETECTOR=$2 OUT=$3
JOBS=${4:-2}
mkdir -p "$OUT/gen" "$OUT/run"
pass() {
  local name=synth${1}_0000
  local log="$OUT/run/$name.log"
  [ -f "$OUT/run/$name/done" ] && return 0
  "$ODAM" synth --out "$OUT/gen" --frames 150 --seed "$1" --style "$2" > "$log" 2>&1
  rm -f "$OUT/gen/$name/mesh.ply"
  "$ODAM" run "$OUT/gen/$name" --out "$OUT/run/$name" --overlays 0 --no-optimization --detector "$DETECTOR" \
    >> "$log" 2>&1
  "$ODAM" oracle "$OUT/gen/$name" --amodal --out "$OUT/run/$name/oracle.json" >> "$log" 2>&1
  touch "$OUT/run/$name/done"
  echo "$name ($2)"
}
export -f pass
xargs -P "$JOBS" -L 1 bash -c 'pass "$0" "$1"'

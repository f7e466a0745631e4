#!/usr/bin/env bash
# The README's first command: install, build, and run the main job on the bundled sample (a
# held-out synthetic room, assets/sample/) with the bundled models, on this machine's GPU or on
# lavapipe. The map, the pictures and the scores go to out/sample/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
./build/tools/odam devices
./build/tools/odam run assets/sample/synth1000_0000 --out out/sample
echo "map: out/sample/map.json, objects.ply, topdown.png, overlays/"

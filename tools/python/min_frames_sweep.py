"""Pooled F1 of `odam run` maps with the objects seen in fewer than N frames left out, for several N.

  python3 min_frames_sweep.py ODAM_BINARY SEQ_ROOT RUN_DIR...

Each RUN_DIR holds an `odam run` output (map.json); its sequence's ground truth is SEQ_ROOT/<sequence>/gt/objects.json.
Filtering a finished map is what `--min-frames` does (it applies after merging, and each object's fit is its own),
so one run per setting gives the whole column of docs/pipeline.md's table.
"""
import json
import os
import subprocess
import sys
import tempfile

LIMITS = (1, 3, 5, 8, 10, 15, 20, 30)


def main():
    odam, root, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
    for n in LIMITS:
        totals = {"0.25": [0, 0, 0], "0.5": [0, 0, 0]}
        for run in runs:
            with open(os.path.join(run, "map.json")) as f:
                m = json.load(f)
            m["objects"] = [o for o in m["objects"] if len(o["observations"]) >= n]
            gt = os.path.join(root, m["meta"]["sequence"], "gt", "objects.json")
            with tempfile.TemporaryDirectory() as t:
                with open(os.path.join(t, "map.json"), "w") as f:
                    json.dump(m, f)
                subprocess.run([odam, "eval", "--pred", os.path.join(t, "map.json"), "--gt", gt, "--json",
                                os.path.join(t, "eval.json")], check=True, stdout=subprocess.DEVNULL)
                with open(os.path.join(t, "eval.json")) as f:
                    e = json.load(f)
            for thr, tot in totals.items():
                a = e["thresholds"][thr]["average"]
                tot[0] += a["tp"]
                tot[1] += a["n_pred"]
                tot[2] += a["n_gt"]
        cells = []
        for thr, (tp, n_pred, n_gt) in totals.items():
            p, r = tp / max(n_pred, 1), tp / max(n_gt, 1)
            cells.append(f"F1@{thr} {200 * p * r / max(p + r, 1e-9):.1f} (P {100 * p:.1f} R {100 * r:.1f})")
        print(f"min-frames {n:2d}: " + "  ".join(cells), flush=True)


if __name__ == "__main__":
    main()

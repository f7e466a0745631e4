"""Checks swap_detections.py on a rendered scene: noisy oracle detections (box, depth, size and yaw
noise, class flips, spurious boxes) go in, and for each --swap mode exactly the detections that
match a same-class amodal ground-truth box of their own instance at 2D IoU >= 0.5 get exactly that
part of it; everything else is left bit for bit. A ctest (python.swap_detections_checks); exits
non-zero on a failure.

  python3 check_swap_detections.py ODAM_BINARY SCRATCH_DIR
"""
import json
import math
import os
import subprocess
import sys

from box_error_stats import iou
from odam_cli import amodal_truth, by_frame, oracle, synth_scene

HERE = os.path.dirname(os.path.abspath(__file__))
FIELDS = {"box": ("box",), "3d": ("center", "size", "yaw"), "depth": ("center",)}


def load(path):
    with open(path) as f:
        return json.load(f)


def expected_truth(d, truths):
    """The ground-truth box this detection should be swapped with: its own instance's, when that one
    has its class and overlaps it at 2D IoU >= 0.5 (the fixture has one detection per instance)."""
    for e in truths:
        if d["instance"] and e["instance"] == d["instance"] and e["class_id"] == d["class_id"] and iou(d["box"], e["box"]) >= 0.5:
            return e
    return None


def check_mode(mode, noisy, truth, out, failures):
    swapped = 0
    for f_in, f_out in zip(noisy["frames"], out["frames"]):
        for d, o in zip(f_in["detections"], f_out["detections"]):
            e = expected_truth(d, truth.get(f_in["frame"], []))
            changed = {k for k in d if d[k] != o[k]}
            if e is None:
                if changed:
                    failures.append(f"{mode}: frame {f_in['frame']}: an unmatched detection changed {sorted(changed)}")
                continue
            swapped += 1
            if not changed <= set(FIELDS[mode]):
                failures.append(f"{mode}: frame {f_in['frame']}: changed {sorted(changed)}, expected only {FIELDS[mode]}")
            if mode == "depth":
                c, c0 = o["center"], d["center"]
                ray_ok = all(math.isclose(c[i] / c[2], c0[i] / c0[2], rel_tol=1e-12) for i in (0, 1))
                if not (math.isclose(c[2], e["center"][2], rel_tol=1e-12) and ray_ok):
                    failures.append(f"{mode}: frame {f_in['frame']}: centre {c} is not on the ray of {c0} at depth "
                                    f"{e['center'][2]}")
            elif any(o[k] != e[k] for k in FIELDS[mode]):
                failures.append(f"{mode}: frame {f_in['frame']}: {FIELDS[mode]} are not the ground truth's")
    if out["meta"].get("swapped") != mode:
        failures.append(f"{mode}: meta.swapped is {out['meta'].get('swapped')}")
    return swapped


def main():
    odam, scratch = sys.argv[1], sys.argv[2]
    seq = synth_scene(odam, scratch)
    noisy_path = os.path.join(scratch, "noisy.json")
    noisy = oracle(odam, seq, noisy_path, "--amodal", "--min-pixels", "60", "--seed", "3", "--box-px", "4",
                   "--depth-rel", "0.1", "--size-rel", "0.1", "--yaw-deg", "10", "--flip-prob", "0.2",
                   "--spurious-rate", "2")
    truth = by_frame(amodal_truth(odam, seq, os.path.join(scratch, "truth.json")))
    failures, unmatched = [], sum(expected_truth(d, truth.get(f["frame"], [])) is None
                                  for f in noisy["frames"] for d in f["detections"])
    for mode in FIELDS:
        out_path = os.path.join(scratch, f"swapped_{mode}.json")
        subprocess.run([sys.executable, os.path.join(HERE, "swap_detections.py"), odam, seq, noisy_path, out_path,
                        "--swap", mode], check=True, stdout=subprocess.DEVNULL)
        swapped = check_mode(mode, noisy, truth, load(out_path), failures)
        print(f"{mode}: {swapped} detections swapped, {unmatched} left as they were")
        if swapped == 0 or unmatched == 0:
            failures.append(f"{mode}: the fixture must have both matched ({swapped}) and unmatched ({unmatched}) detections")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

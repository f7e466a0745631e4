"""Which part of a detector's error limits the map: a copy of its detections with one part of every
matched detection replaced by the amodal ground truth (docs/backend.md, "What limits the map").

  /usr/bin/python3 swap_detections.py ODAM_BINARY SEQ DETECTIONS.json OUT.json --swap box|3d|depth

Each detection is matched to the same-class amodal ground-truth box of its frame (`odam oracle
--amodal`) as box_error_stats.py does (greedy, 2D IoU >= 0.5). Then, for the matched ones:
  box    the 2D box becomes the true amodal box (the 3D estimate stays the detector's);
  3d     the centre, size and yaw become the true ones (the 2D box stays the detector's);
  depth  the centre moves along its ray to the true depth (all else stays the detector's).
Unmatched detections (false positives, missed classes) are left as they are, so the map made with
`odam run SEQ --detections OUT.json` differs from the detector's only in the swapped part.
"""
import argparse
import json
import os
import tempfile

from box_error_stats import matched_pairs
from odam_cli import amodal_truth, by_frame


def swap(det, truth, part):
    """The number of matched detections; det is changed in place."""
    n = 0
    for f in det["frames"]:
        g = truth.get(f["frame"], [])
        for i, j in matched_pairs(f["detections"], g):
            d, e = f["detections"][i], g[j]
            if part == "box":
                d["box"] = e["box"]
            elif part == "3d":
                d["center"], d["size"], d["yaw"] = e["center"], e["size"], e["yaw"]
            else:
                scale = e["center"][2] / d["center"][2]
                d["center"] = [c * scale for c in d["center"]]
            n += 1
    return n


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("odam")
    p.add_argument("seq")
    p.add_argument("detections")
    p.add_argument("out")
    p.add_argument("--swap", required=True, choices=("box", "3d", "depth"))
    a = p.parse_args()
    with open(a.detections) as f:
        det = json.load(f)
    with tempfile.TemporaryDirectory() as tmp:
        truth = by_frame(amodal_truth(a.odam, a.seq, os.path.join(tmp, "oracle.json")))
    n = swap(det, truth, a.swap)
    det["meta"]["swapped"] = a.swap
    tmp_out = a.out + ".tmp"
    with open(tmp_out, "w") as f:
        json.dump(det, f)
    os.replace(tmp_out, a.out)
    print(f"{a.out}: {a.swap} of {n} matched detections replaced by the ground truth")


if __name__ == "__main__":
    main()

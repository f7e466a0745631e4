"""Checks the training labels' 2D boxes (labels.frame_labels) against odam's C++ on a rendered scene: the modal box
against `odam oracle`, the amodal box against `odam oracle --amodal` (host/oracle/amodal_box.cpp), for every instance
both label. A ctest (python.training_labels_match_odam); exits non-zero on a mismatch.

  python3 check_labels.py ODAM_BINARY SCRATCH_DIR
"""
import os
import sys

import numpy as np

import labels as L

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from odam_cli import oracle, synth_scene  # noqa: E402

TOLERANCE_PX = 1e-6


def oracle_boxes(odam, seq, out, amodal):
    dets = oracle(odam, seq, out, *(["--amodal"] if amodal else []))
    boxes = {(fr["frame"], d["instance"]): d["box"] for fr in dets["frames"] for d in fr["detections"]}
    return boxes, dets["width"], dets["height"]


def main():
    odam, scratch = sys.argv[1], sys.argv[2]
    seq = synth_scene(odam, scratch)
    objects = L.load_objects(seq)
    k = L.read_matrix(os.path.join(seq, "intrinsic", "intrinsic_color.txt"))
    worst, compared = 0.0, 0
    for mode in ("modal", "amodal"):
        cpp, w, h = oracle_boxes(odam, seq, os.path.join(scratch, f"{mode}.json"), mode == "amodal")
        for f in L.frame_ids(seq):
            objs, _ = L.frame_labels(seq, f, objects, k, "camera", mode)
            for o in objs:
                cx, cy, bw, bh = o["box"]
                mine = np.array([(cx - bw / 2) * w, (cy - bh / 2) * h, (cx + bw / 2) * w, (cy + bh / 2) * h])
                theirs = cpp.get((f, o["instance"]))
                if theirs is None:
                    sys.exit(f"{mode}: frame {f} instance {o['instance']} is labelled but odam oracle has no box")
                err = float(np.abs(mine - np.array(theirs)).max())
                worst, compared = max(worst, err), compared + 1
                if err > TOLERANCE_PX:
                    sys.exit(f"{mode}: frame {f} instance {o['instance']}: labels {mine.tolist()} vs odam {theirs}")
    if compared < 20:
        sys.exit(f"only {compared} boxes compared: the scene is too empty to check anything")
    print(f"{compared} boxes agree with odam oracle (modal and amodal), max difference {worst:.2e} px")


if __name__ == "__main__":
    main()

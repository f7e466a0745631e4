"""How a detector's boxes and 3D estimates err against the amodal ground truth, split into each
object's constant bias and its view-to-view scatter (docs/backend.md, "The anchor").

  /usr/bin/python3 box_error_stats.py ODAM_BINARY SEQ DETECTIONS.json [SEQ DETECTIONS.json ...]

SEQ has ground truth (gt/objects.json, gt/instances/); DETECTIONS.json is e.g. an `odam run`
output's detections.json. Each detection is matched to the same-class amodal ground-truth box
(`odam oracle --amodal`) of its frame that it overlaps most, greedily, at 2D IoU >= 0.5. A side
within 20 px of the border (in either box) counts as truncated and is left out, as the back-end
does. Objects matched in fewer than 5 frames are left out of the bias / scatter split.
"""
import json
import math
import os
import sys
import tempfile

import numpy as np

from odam_cli import amodal_truth, by_frame

BORDER = 20
SIDES = ("left", "top", "right", "bottom")


def iou(a, b):
    ix = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - ix * iy
    return ix * iy / union if union > 0 else 0.0


def matched_pairs(dets, truths):
    """(i, j) pairs of a frame's detections and ground-truth boxes of the same class, greedily by 2D IoU >= 0.5."""
    pairs = sorted(((iou(d["box"], e["box"]), i, j) for i, d in enumerate(dets) for j, e in enumerate(truths)
                    if d["class_id"] == e["class_id"]), reverse=True)
    used_d, used_g, out = set(), set(), []
    for v, i, j in pairs:
        if v < 0.5 or i in used_d or j in used_g:
            continue
        used_d.add(i)
        used_g.add(j)
        out.append((i, j))
    return out


def matches(det, gt):
    """(key, side errors with NaN where truncated, relative depth error, size error, yaw error in degrees)."""
    w, h = det["width"], det["height"]
    truth = by_frame(gt)
    for f in det["frames"]:
        g = truth.get(f["frame"], [])
        for i, j in matched_pairs(f["detections"], g):
            d, e = f["detections"][i], g[j]
            kept = [min(d["box"][0], e["box"][0]) > BORDER, min(d["box"][1], e["box"][1]) > BORDER,
                    max(d["box"][2], e["box"][2]) < w - BORDER, max(d["box"][3], e["box"][3]) < h - BORDER]
            sides = [d["box"][k] - e["box"][k] if kept[k] else math.nan for k in range(4)]
            yaw = (math.degrees(d["yaw"] - e["yaw"]) + 90) % 180 - 90
            yield (e["instance"], sides, d["center"][2] / e["center"][2] - 1,
                   [d["size"][k] - e["size"][k] for k in range(3)], yaw)


def split(per_object):
    """RMS of the per-object means (bias) and the within-object RMS scatter, over objects with >= 5 values."""
    bias, scatter, n = [], 0.0, 0
    for v in per_object:
        v = np.asarray(v, dtype=float)
        v = v[~np.isnan(v)]
        if len(v) < 5:
            continue
        bias.append(v.mean())
        scatter += ((v - v.mean()) ** 2).sum()
        n += len(v)
    return math.sqrt(np.mean(np.square(bias))), math.sqrt(scatter / n), len(bias)


def main():
    odam, pairs = sys.argv[1], sys.argv[2:]
    if not pairs or len(pairs) % 2:
        raise SystemExit(__doc__)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(0, len(pairs), 2):
            seq, det_path = pairs[k], pairs[k + 1]
            gt = amodal_truth(odam, seq, os.path.join(tmp, f"{k}.json"))
            with open(det_path) as f:
                det = json.load(f)
            rows += [((k,) + (r[0],), *r[1:]) for r in matches(det, gt)]
    print(f"{len(rows)} matched detections in {len({r[0] for r in rows})} objects")
    objects = {}
    for r in rows:
        objects.setdefault(r[0], []).append(r)
    sides = np.array([r[1] for r in rows])
    for s, name in enumerate(SIDES):
        bias, scatter, n = split([[r[1][s] for r in rs] for rs in objects.values()])
        print(f"{name:6s} side (detected - true, px): mean {np.nanmean(sides[:, s]):+6.2f}  median |.| "
              f"{np.nanmedian(np.abs(sides[:, s])):5.2f}  std {np.nanstd(sides[:, s]):5.2f}  per-object bias rms "
              f"{bias:5.2f}  scatter {scatter:5.2f}  ({n} objects)")
    bias, scatter, _ = split([[r[2] for r in rs] for rs in objects.values()])
    print(f"depth (relative): median |.| {np.median(np.abs([r[2] for r in rows])):.3f}  per-object bias rms {bias:.3f}  "
          f"scatter {scatter:.3f}")
    for a, name in enumerate(("depth-axis", "width", "height")):
        bias, scatter, _ = split([[r[3][a] for r in rs] for rs in objects.values()])
        print(f"size {name:10s} (m): per-object bias rms {bias:.3f}  scatter {scatter:.3f}")
    yaw = np.abs([r[4] for r in rows])
    print(f"yaw: median |error| {np.median(yaw):.1f} deg, within 15 deg {np.mean(yaw < 15):.3f}")


if __name__ == "__main__":
    main()

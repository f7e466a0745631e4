"""convert_yaw_convention.py keeps a detector's world boxes: checked on the bundled detector.

(Run 8 was converted to the released camera azimuth; run 9, bundled now, was trained on from the converted weights in
that convention, so here it stands in as any forward-azimuth checkpoint.)

  /usr/bin/python3 check_yaw_conversion.py ODAM SCRATCH_DIR

Before, odam turned a detection's camera-frame yaw into the world with the heading of the camera's right axis,
yaw_wo = yaw_co + atan2(R[1,0], R[0,0]); now, as released, with the forward axis, yaw_wo = yaw_co + atan2(R[1,2],
R[0,2]). Run 8 was converted by tools/python/convert_yaw_convention.py. This check rebuilds the bundled
checkpoint as it was (the angle head's rows turned back by 15 bins, written out here), converts it again, and runs the
converted one through `odam detect` on frames of the bundled sample. For every detection the world yaw under the new
convention must equal the world yaw that the old checkpoint's bins gave under the old one (the old bin angle, the
allocentric turn bin + atan2(z, x) - pi/2, the right-axis azimuth), up to the one thing the conventions really differ
in: for a rolled camera the two headings are not exactly 90 degrees apart, and the difference of the world yaws is
exactly that departure (at most 0.9 degrees on the sample's slightly rolled cameras).
"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SEQ = os.path.join(ROOT, "assets", "sample", "synth1000_0000")
BINS = 30
FRAMES = (0, 60, 120)


def wrap_pi(a):
    """a modulo pi, in [-pi/2, pi/2]: a box turned by pi is the same box."""
    return math.remainder(a, math.pi)


def main():
    odam, scratch = sys.argv[1], sys.argv[2]
    os.makedirs(scratch, exist_ok=True)
    bundled = torch.load(os.path.join(ROOT, "assets", "detector.pth"), map_location="cpu")
    assert bundled["odam_meta"]["azimuth"] == "forward", bundled["odam_meta"]

    # The checkpoint before the conversion: old bin j was new bin j + 15.
    old = dict(bundled)
    old["model"] = dict(bundled["model"])
    for key in ("angle_embed.layers.2.weight", "angle_embed.layers.2.bias"):
        t = bundled["model"][key]
        old["model"][key] = torch.stack([t[(j + 15) % BINS] for j in range(BINS)])
    old["odam_meta"] = {k: v for k, v in bundled["odam_meta"].items() if k != "azimuth"}
    old_path, new_path = os.path.join(scratch, "old.pth"), os.path.join(scratch, "converted.pth")
    torch.save(old, old_path)
    subprocess.run([sys.executable, os.path.join(HERE, "convert_yaw_convention.py"), old_path, new_path], check=True)
    converted = torch.load(new_path, map_location="cpu")
    assert converted["odam_meta"] == bundled["odam_meta"], converted["odam_meta"]
    assert converted["model"].keys() == bundled["model"].keys()
    for k, v in bundled["model"].items():
        assert torch.equal(converted["model"][k], v), k
    yaw_mode = bundled["odam_meta"]["yaw"]

    checked, largest_roll_effect = 0, 0.0
    for frame in FRAMES:
        raw_path, dets_path = os.path.join(scratch, f"raw{frame}.json"), os.path.join(scratch, f"dets{frame}.json")
        subprocess.run([odam, "detect", "--weights", new_path, "--image", os.path.join(SEQ, "color", f"{frame}.jpg"),
                        "--intrinsics", os.path.join(SEQ, "intrinsic", "intrinsic_color.txt"),
                        "--raw", raw_path, "--json", dets_path], check=True, stdout=subprocess.DEVNULL)
        with open(raw_path) as f:
            angle = np.asarray(json.load(f)["pred_angle"])
        with open(dets_path) as f:
            dets = json.load(f)["detections"]
        r_wc = np.loadtxt(os.path.join(SEQ, "pose", f"{frame}.txt"))[:3, :3]
        right_azimuth = math.atan2(r_wc[1, 0], r_wc[0, 0])
        forward_azimuth = math.atan2(r_wc[1, 2], r_wc[0, 2])
        roll_effect = wrap_pi(forward_azimuth - right_azimuth - math.pi / 2)
        largest_roll_effect = max(largest_roll_effect, abs(roll_effect))
        for d in dets:
            old_logits = [angle[d["query"]][(j + 15) % BINS] for j in range(BINS)]
            old_bin_yaw = int(np.argmax(old_logits)) * math.pi / BINS
            x, _, z = d["center"]
            old_yaw_co = old_bin_yaw + (math.atan2(z, x) - math.pi / 2 if yaw_mode == "allocentric" else 0.0)
            old_world = old_yaw_co + right_azimuth
            new_world = d["yaw"] + forward_azimuth
            err = wrap_pi(new_world - old_world - roll_effect)
            assert abs(err) < 1e-6, (frame, d, err)
            checked += 1
    assert checked >= 5, f"only {checked} detections on frames {FRAMES}"
    print(f"{checked} detections on {len(FRAMES)} frames: the converted checkpoint's world yaws equal the old ones "
          f"(the cameras' roll moves them by at most {math.degrees(largest_roll_effect):.2f} deg, as it must)")


if __name__ == "__main__":
    main()

"""Checks exported models against odam's C++, against PyTorch.

  python3 check_export.py detector DETECTOR.pth FRAME.jpg ODAM_BINARY WORK_DIR
  python3 check_export.py associator ASSOCIATOR.pth CONFIG.yaml SEQ_DIR ODAM_BINARY WORK_DIR

detector: `odam detect --raw` on one frame. The frame is resized (PIL, bilinear) to the checkpoint's odam_meta
input size and saved as PNG, so that odam does not resample it and both sides see the same pixels.
associator: `odam associate --raw` on the middle frame's problem of one simulated pass over SEQ_DIR
(associator_data). Both print the max abs error of each output.
"""
import json
import os
import subprocess
import sys

import numpy as np
import torch
from PIL import Image

import associator_data as D
import detector_train_model as M

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import odam_associator  # noqa: E402
import odam_detr  # noqa: E402


def check_associator(weights, config, seq, odam, work):
    problems = D.sequence_problems(D.scene_labels(seq), np.random.default_rng(0))
    tracks, dets, _ = problems[len(problems) // 2]
    inp = os.path.join(work, "problem.json")
    with open(inp, "w") as f:
        json.dump({"tracks": [[row for row in t.tolist() if row[0] != D.PAD] for t in tracks],
                   "detections": dets.tolist()}, f)
    out = os.path.join(work, "assignment.json")
    subprocess.run([odam, "associate", "--weights", weights, "--config", config, "--input", inp, "--raw", out],
                   check=True)
    with open(out) as f:
        cpp = json.load(f)
    model = odam_associator.Associator(odam_associator.load_config(config))
    model.load_state_dict(torch.load(weights)["model"])
    model.eval()
    with torch.no_grad():
        z = model(tracks, dets)
    err = float(np.abs(np.asarray(cpp["log_assignment"]) - z.double().numpy()).max())
    same = cpp["matches"] == odam_associator.decide(z)
    print(f"{tracks.shape[0]} tracks, {dets.shape[0]} detections: log_assignment max abs error {err:.3g}, "
          f"matches {'identical' if same else 'DIFFERENT'}")


def main():
    if len(sys.argv) == 7 and sys.argv[1] == "associator":
        os.makedirs(sys.argv[6], exist_ok=True)
        return check_associator(*sys.argv[2:])
    if len(sys.argv) != 6 or sys.argv[1] != "detector":
        sys.exit(__doc__)
    weights, frame, odam, work = sys.argv[2:]
    os.makedirs(work, exist_ok=True)
    model, ck = M.load_exported(weights)
    meta = ck["odam_meta"]
    rgb = Image.open(frame).convert("RGB")
    scale = min(meta["short_side"] / min(rgb.size), meta["max_size"] / max(rgb.size))
    rgb = rgb.resize((round(rgb.width * scale), round(rgb.height * scale)), Image.BILINEAR)
    png = os.path.join(work, "frame.png")
    rgb.save(png)
    raw_path = os.path.join(work, "raw.json")
    subprocess.run([odam, "detect", "--weights", weights, "--image", png, "--raw", raw_path], check=True)
    with open(raw_path) as f:
        cpp = json.load(f)
    with torch.no_grad():
        ref = model(odam_detr.preprocess(np.array(rgb)))
    worst = 0.0
    for key in odam_detr.OUTPUT_KEYS:
        err = float(np.abs(np.asarray(cpp[key], dtype=np.float64) - ref[key].double().numpy()).max())
        worst = max(worst, err)
        print(f"{key}: max abs error {err:.3g} (values up to {float(ref[key].abs().max()):.3g})")
    print(f"input {rgb.width}x{rgb.height}; worst max abs error {worst:.3g}")


if __name__ == "__main__":
    main()

"""Checks an exported detector against odam's C++: `odam detect --raw` on one frame, against PyTorch.

  python3 check_export.py DETECTOR.pth FRAME.jpg ODAM_BINARY WORK_DIR

The frame is resized (PIL, bilinear) to the checkpoint's odam_meta input size and saved as PNG, so that odam does
not resample it and both sides see the same pixels. Prints the max abs error of each raw output.
"""
import json
import os
import subprocess
import sys

import numpy as np
import torch
from PIL import Image

import detector_train_model as M

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import odam_detr  # noqa: E402


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    weights, frame, odam, work = sys.argv[1:]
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

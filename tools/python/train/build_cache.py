"""Pre-decodes sequences into one training cache, so that training is not bound by JPEG decoding or labelling.

  python3 build_cache.py OUT.pt SEQ_DIR... [--width 256 --height 192] [--yaw camera|allocentric] [--box modal|amodal]

The cache holds the frames resized to WIDTH x HEIGHT (uint8 NHWC) and padded per-frame label tensors (see
labels.frame_labels; a class of -1 marks padding). Normalised boxes and offsets do not change with the resize.
"""
import argparse
import os

import numpy as np
import torch
from PIL import Image

import labels as L


def build(seqs, width, height, yaw_mode, box_mode):
    images, per_frame, meta, k_norm = [], [], [], []
    for seq in seqs:
        objects = L.load_objects(seq)
        k = L.read_matrix(os.path.join(seq, "intrinsic", "intrinsic_color.txt"))
        for f in L.frame_ids(seq):
            rgb = Image.open(os.path.join(seq, "color", f"{f}.jpg")).convert("RGB")
            k_norm.append(k[:3, :3] / np.array([[rgb.width], [rgb.height], [1.0]]))  # K for normalised pixels
            images.append(np.asarray(rgb.resize((width, height), Image.BILINEAR)))
            objs, _ = L.frame_labels(seq, f, objects, k, yaw_mode, box_mode)
            per_frame.append(objs)
            meta.append((os.path.basename(os.path.normpath(seq)), f))
    n, m = len(per_frame), max(1, max(len(o) for o in per_frame))
    t = {"cls": torch.full((n, m), -1, dtype=torch.int64), "box": torch.zeros(n, m, 4), "offset": torch.zeros(n, m, 2),
         "depth": torch.zeros(n, m), "size": torch.zeros(n, m, 3), "yaw_bin": torch.zeros(n, m, dtype=torch.int64),
         "yaw_co": torch.zeros(n, m),
         "instance": torch.zeros(n, m, dtype=torch.int64)}
    for i, objs in enumerate(per_frame):
        for j, o in enumerate(objs):
            t["cls"][i, j] = o["class_id"]
            t["box"][i, j] = torch.tensor(o["box"])
            t["offset"][i, j] = torch.tensor(o["offset"])
            t["depth"][i, j] = o["depth"]
            t["size"][i, j] = torch.tensor(o["size"])
            t["yaw_bin"][i, j] = o["yaw_bin"]
            t["yaw_co"][i, j] = o["yaw_co"]
            t["instance"][i, j] = o["instance"]
    t["images"] = torch.from_numpy(np.stack(images))
    t["meta"] = meta
    t["k_norm"] = torch.tensor(np.stack(k_norm), dtype=torch.float64)
    t["yaw"] = yaw_mode
    t["azimuth"] = "forward"  # labels.camera_azimuth: the released one
    t["box_mode"] = box_mode
    return t


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out")
    p.add_argument("seqs", nargs="+")
    p.add_argument("--width", type=int, default=256)
    p.add_argument("--height", type=int, default=192)
    p.add_argument("--yaw", choices=("camera", "allocentric"), default="allocentric")
    p.add_argument("--box", choices=("modal", "amodal"), default="amodal",
                   help="2D box labels: the instance mask's extent, or the projected 3D box (the back-end's assumption)")
    a = p.parse_args()
    cache = build(a.seqs, a.width, a.height, a.yaw, a.box)
    torch.save(cache, a.out + ".tmp")
    os.replace(a.out + ".tmp", a.out)
    counts = (cache["cls"] >= 0).sum().item()
    print(f"{a.out}: {len(cache['meta'])} frames, {counts} labelled objects")


if __name__ == "__main__":
    main()

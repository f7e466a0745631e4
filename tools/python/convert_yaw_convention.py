"""Converts an odam-trained detector checkpoint from odam's old camera azimuth to the released one.

  /usr/bin/python3 convert_yaw_convention.py OLD.pth NEW.pth

odam once measured a detection's camera-frame yaw from the camera's right axis; the released code (and odam now)
measures it from the forward axis, 90 degrees further round, so yaw_new = yaw_old - 90 degrees for every object.
The angle head's 30 bins of 6 degrees cover [0, 180), so that quarter turn is a shift of 15 bins: bin k of the
new head is bin k + 15 of the old one. Only the last layer of `angle_embed` changes (its rows are permuted, so the
logits are the old ones permuted and nothing else moves), and odam_meta gains azimuth = "forward", which odam
requires of odam-trained checkpoints. Released checkpoints (no odam_meta) already use the forward axis: refused.
"""
import argparse
import os
import sys

import torch

ANGLE_BINS = 30
QUARTER_TURN_BINS = ANGLE_BINS // 2  # 90 of 180 degrees


def angle_head_keys(model):
    """The weight and bias of angle_embed's last layer (the one with ANGLE_BINS outputs)."""
    layers = sorted({int(k.split(".")[2]) for k in model if k.startswith("angle_embed.layers.")})
    if not layers:
        raise ValueError("no angle_embed.layers.N tensors")
    last = f"angle_embed.layers.{layers[-1]}"
    keys = [f"{last}.weight", f"{last}.bias"]
    for k in keys:
        if k not in model or model[k].shape[0] != ANGLE_BINS:
            raise ValueError(f"{k}: expected {ANGLE_BINS} rows")
    return keys


def convert(ck):
    """The checkpoint dict with its angle head turned by a quarter turn and odam_meta.azimuth = 'forward'."""
    meta = ck.get("odam_meta")
    if not isinstance(meta, dict):
        raise ValueError("no odam_meta: a released checkpoint, whose yaw already uses the forward axis")
    if meta.get("azimuth") == "forward":
        raise ValueError("odam_meta.azimuth is already 'forward'")
    model = dict(ck["model"])
    for k in angle_head_keys(model):
        rows = [(b + QUARTER_TURN_BINS) % ANGLE_BINS for b in range(ANGLE_BINS)]  # new bin b = old bin b + 15
        model[k] = model[k][rows].clone()
    out = dict(ck)
    out["model"] = model
    out["odam_meta"] = dict(meta, azimuth="forward")
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("old")
    p.add_argument("new")
    a = p.parse_args()
    try:
        ck = convert(torch.load(a.old, map_location="cpu"))
    except (ValueError, KeyError, OSError, RuntimeError) as e:
        print(f"{a.old}: {e}", file=sys.stderr)
        sys.exit(2)
    tmp = a.new + ".tmp"
    torch.save(ck, tmp)
    os.replace(tmp, a.new)


if __name__ == "__main__":
    main()

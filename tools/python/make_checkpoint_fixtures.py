#!/usr/bin/env python3
"""Writes the checkpoint fixtures for tests/host/io into OUT_DIR.

  full.pth           torch.save({"model": state_dict, "epoch": 7, "args": Namespace, ...}) with
                     float32 views sharing one storage (transposed, sliced, strided, nonzero
                     offsets), float16, int64, 0-d and empty tensors
  plain.pth          a bare state_dict(keep_vars=True), so its entries are nn.Parameters
  tensors.safetensors  written by hand (struct + json)
  expected.json      per checkpoint, its tensors in file order: name, dtype, shape and where
                     their row-major values lie in expected.bin (little-endian, the tensor's own
                     dtype; float16 tensors also as float32)

Usage: make_checkpoint_fixtures.py OUT_DIR   (Debian's python3-torch)
"""
import argparse
import collections
import json
import os
import struct
import sys

import torch


def full_state_dict():
    torch.manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Conv2d(2, 3, 3), torch.nn.BatchNorm2d(3), torch.nn.Flatten(),
                              torch.nn.Linear(12, 5))
    bn = net[1]
    bn.running_mean.uniform_(-1, 1)
    bn.running_var.uniform_(0.5, 2)
    bn.num_batches_tracked.fill_(42)  # an int64 0-d tensor
    sd = net.state_dict()  # an OrderedDict, with _metadata set by BUILD
    base = torch.arange(30, dtype=torch.float32).reshape(5, 6) * 0.5 - 3
    sd["views.base"] = base
    sd["views.transposed"] = base.t()
    sd["views.slice"] = base[1:4, 2:5]          # storage offset 8, strides (6, 1)
    sd["views.strided"] = base[::2, 1::2]       # storage offset 1, strides (12, 2)
    sd["views.row"] = base[3]                   # contiguous, storage offset 18
    half = torch.tensor([0.0, -0.0, 1.0, -2.5, 65504.0, 2.0**-24, 1e-5, float("inf"), float("-inf"), 0.333],
                        dtype=torch.float16).reshape(2, 5)
    sd["half"] = half
    sd["half.transposed"] = half.t()
    sd["long"] = torch.tensor([[-(2**62), -1, 0], [1, 2**40, 2**63 - 1]], dtype=torch.int64)
    sd["scalar"] = torch.tensor(3.25)
    sd["empty"] = torch.zeros(0, 4)
    return sd


def plain_state_dict():
    torch.manual_seed(1)
    return torch.nn.Linear(4, 3).state_dict(keep_vars=True)


def safetensors_tensors():
    torch.manual_seed(2)
    return collections.OrderedDict([
        ("w", torch.randn(2, 3)),
        ("h", torch.tensor([1.5, -0.25, 1024.0, 2.0**-20], dtype=torch.float16)),
        ("i", torch.tensor([7, -(2**40)], dtype=torch.int64)),
        ("s", torch.tensor(-0.5)),
    ])


def write_safetensors(path, tensors):
    names = {torch.float32: "F32", torch.float16: "F16", torch.int64: "I64"}
    header = {"__metadata__": {"format": "pt"}}
    data = b""
    for name, t in tensors.items():
        raw = t.contiguous().numpy().tobytes()
        header[name] = {"dtype": names[t.dtype], "shape": list(t.shape), "data_offsets": [len(data), len(data) + len(raw)]}
        data += raw
    text = json.dumps(header).encode()
    text += b" " * (-len(text) % 8)  # the data starts 8-byte aligned, as the safetensors library writes it
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(text)) + text + data)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_checkpoint_fixtures.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)

    full = full_state_dict()
    extra = collections.OrderedDict([("a", 1), ("b", [1.5, "s", None, True, False, (1, 2, 3), -300, -(2**40)])])
    torch.save({"model": full, "epoch": 7, "args": argparse.Namespace(lr=1e-4, name="x"), "extra": extra,
                "device": torch.device("cpu")}, os.path.join(out, "full.pth"))
    plain = plain_state_dict()
    torch.save(plain, os.path.join(out, "plain.pth"))
    st = safetensors_tensors()
    write_safetensors(os.path.join(out, "tensors.safetensors"), st)

    blob = bytearray()
    expected = {}
    for file, tensors in (("full.pth", full), ("plain.pth", plain), ("tensors.safetensors", st)):
        entries = []
        for name, t in tensors.items():
            t = t.detach()
            raw = t.contiguous().numpy().tobytes()
            entry = {"name": name, "dtype": str(t.dtype).replace("torch.", ""), "shape": list(t.shape),
                     "offset": len(blob), "bytes": len(raw)}
            blob += raw
            if t.dtype == torch.float16:
                widened = t.float().contiguous().numpy().tobytes()
                entry["float_offset"] = len(blob)
                blob += widened
            entries.append(entry)
        expected[file] = entries
    with open(os.path.join(out, "expected.bin"), "wb") as f:
        f.write(blob)
    with open(os.path.join(out, "expected.json"), "w") as f:
        json.dump(expected, f, indent=1)


if __name__ == "__main__":
    main()

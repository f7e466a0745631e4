"""Writes the bundled default models into assets/ from finished runs.

  python3 export_assets.py DETECTOR_RUN/detector.pth ASSOCIATOR_RUN/associator.pth ASSETS_DIR [--fp32]
                           [--score-threshold T]

- ASSETS_DIR/detector.pth: the detector with float16 storage (half the size; odam's checkpoint reader widens it
  exactly; docs/training.md has its accuracy cost), keeping "args", "epoch" and "odam_meta" (plus
  odam_meta.score_threshold with --score-threshold, chosen on held-out data with detector_eval.py's sweep).
- ASSETS_DIR/associator.pth: {"model": state_dict, "epoch": step}, and ASSETS_DIR/associator.yaml, the
  architecture odam reads with --config (it differs from the released defaults).
"""
import argparse
import os

import torch

import detector_train_model as M
import train_associator


def write_yaml(path, config):
    quoted = lambda names: "[" + ", ".join(f"'{n}'" for n in names) + "]"  # noqa: E731
    lines = ["# odam's default associator (tools/python/train/train_associator.py): narrower than released",
             f"descriptor_dim: {config['descriptor_dim']}",
             f"keypoint_encoder: {list(config['keypoint_encoder'])}",
             f"GNN_layers: {quoted(config['GNN_layers'])}",
             f"self_GNN_layers: {quoted(config['self_GNN_layers'])}",
             f"sinkhorn_iterations: {config['sinkhorn_iterations']}",
             f"match_threshold: {config['match_threshold']}"]
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("detector")
    p.add_argument("associator")
    p.add_argument("assets")
    p.add_argument("--fp32", action="store_true", help="keep float32 storage for the detector")
    p.add_argument("--score-threshold", type=float, help="the detector's score threshold (default: odam's 0.6)")
    a = p.parse_args()
    model, ck = M.load_exported(a.detector)
    meta = dict(ck["odam_meta"])
    if a.score_threshold is not None:
        meta["score_threshold"] = a.score_threshold
    M.export(model, os.path.join(a.assets, "detector.pth"), ck["epoch"], meta, fp16=not a.fp32)
    assoc = torch.load(a.associator)
    out = os.path.join(a.assets, "associator.pth")
    torch.save({"model": assoc["model"], "epoch": assoc["epoch"]}, out + ".tmp")
    os.replace(out + ".tmp", out)
    write_yaml(os.path.join(a.assets, "associator.yaml"), train_associator.CONFIG)
    for name in ("detector.pth", "associator.pth", "associator.yaml"):
        print(f"{name}: {os.path.getsize(os.path.join(a.assets, name)) / 1e6:.2f} MB")


if __name__ == "__main__":
    main()

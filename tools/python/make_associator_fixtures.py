#!/usr/bin/env python3
"""Writes associator parity fixtures: random ODAM associators, association problems and PyTorch's answers.

For each configuration, OUT_DIR/<config>/ gets
  associator.pth     torch.save({"model": state_dict, "epoch": n, "args": argparse.Namespace(...)}), as training does
  config.yaml        the ODAM-style YAML the network was built from (keys nested under `associator:`)
  problems.json      ["m1", ...]: the problem names
  <name>.in.json     {"tracks": [[obs79, ...], ...], "detections": [obs79, ...]}  (`odam associate --input`)
  <name>.out.json    {"log_assignment": (m+1) x (n+1), "matches": [track or -1 per detection]}  (PyTorch, float32)

Configurations: default (the released sizes: 127 tensors), small (d 64, encoder [32, 64], layers
[self, cross, cross], fuser [self], 50 Sinkhorn iterations) and bundled (assets/associator.pth with its
associator.yaml, copied). Problems: m=1, n=1, m>n, n>m, 1x1, 7 detections, 60 tracks x 30 detections, 31 detections
(the released inference sees the first 30) and 300 tracks x 10 detections, with histories of 1 to 250 observations
(so some are windowed to the last 100, some padded).
Detections are noisy re-observations of some tracks plus new objects; the weights are scaled so that the
assignment mixes confident matches, weak ones and dustbins. Seeded and deterministic.

Usage: make_associator_fixtures.py OUT_DIR   (Debian's python3-torch)
"""
import argparse
import json
import math
import os
import shutil
import sys

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import odam_associator as oa  # noqa: E402

ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets")
CONFIGS = {
    "default": {},
    "small": {"descriptor_dim": 64, "keypoint_encoder": [32, 64], "GNN_layers": ["self", "cross", "cross"],
              "self_GNN_layers": ["self"], "sinkhorn_iterations": 50},
    "bundled": None,  # the trained weights of assets/
}
# name: (tracks, detections, history lengths cycled over the tracks)
PROBLEMS = {
    "m1": (1, 5, [150]),
    "n1": (7, 1, [1, 20, 100, 101, 3, 60, 250]),
    "m1n1": (1, 1, [1]),
    "m_gt_n": (12, 5, [1, 37, 100, 150, 250, 8]),
    "n_gt_m": (4, 9, [99, 2, 180, 45]),
    "n7": (5, 7, [1, 100, 250, 30]),
    "t60x30": (60, 30, [100, 1, 250, 64, 130, 12]),
    "n31": (8, 31, [100, 4, 180, 60]),
    # Past 262 tracks: where Sinkhorn once crossed llvmpipe's loop cap (docs/kernels.md).
    "t300x10": (300, 10, [1, 3, 2]),
}
PROBLEMS_OF = {"small": ("m1", "n1", "m_gt_n", "n_gt_m"), "bundled": ("n1", "n7", "t60x30", "n31")}
SEEDS = {"default": 3, "small": 4, "bundled": 5}


def random_object(g):
    """An object's mean observation without frame id: class, box, dims, t_co, sin/cos yaw, score (code all -1)."""
    cls = float(torch.randint(0, 8, (1,), generator=g))
    x1, y1 = (torch.rand(2, generator=g) * 0.8 - 0.1).tolist()
    w, h = (torch.rand(2, generator=g) * 0.5 + 0.05).tolist()
    dims = (torch.rand(3, generator=g) * 1.5 + 0.3).tolist()
    t = (torch.randn(3, generator=g) * torch.tensor([1.0, 0.5, 1.0]) + torch.tensor([0.0, 0.0, 3.0])).tolist()
    yaw = float(torch.rand(1, generator=g)) * 2 * math.pi
    score = 0.6 + 0.4 * float(torch.rand(1, generator=g))
    return [cls, x1, y1, x1 + w, y1 + h] + dims + t + [math.sin(yaw), math.cos(yaw), score]


def observe(obj, frame, noise, g):
    """One 79-value observation of `obj` at `frame`: class and code exact, the rest perturbed."""
    values = [obj[0]] + [v + noise * float(torch.randn(1, generator=g)) for v in obj[1:]]
    return [float(frame)] + values + [oa.PAD] * 64


def make_problem(m, n, lengths, g):
    current = 400
    objects = [random_object(g) for _ in range(m)]
    tracks = []
    for i, obj in enumerate(objects):
        length = lengths[i % len(lengths)]
        frames = sorted(torch.randperm(current - 1, generator=g)[:length].tolist())
        tracks.append([observe(obj, f, 0.05, g) for f in frames])
    # About two thirds of the detections re-observe a track (distinct ones), the rest are new objects.
    seen = torch.randperm(m, generator=g)[:min(m, max(1, (2 * n) // 3))].tolist()
    dets = [observe(objects[t], current, 0.08, g) for t in seen]
    dets += [observe(random_object(g), current, 0.0, g) for _ in range(n - len(dets))]
    order = torch.randperm(n, generator=g).tolist()
    return tracks, [dets[i] for i in order]


def scale_weights(model, g):
    """Random weights with a spread of scores: uniform in +-sqrt(3 / fan_in) (unit gain) for every Conv1d, the
    last MLP layers damped so the residual stream stays of order one, final_proj sharpened."""
    with torch.no_grad():
        for name, p in model.named_parameters():
            if name == "bin_score":
                p.fill_(0.5)
                continue
            fan_in = p.shape[1] if p.dim() == 3 else 1
            bound = math.sqrt(3.0 / fan_in) if p.dim() == 3 else 0.1
            p.copy_((torch.rand(p.shape, generator=g) * 2 - 1) * bound)
            if name.endswith("mlp.2.weight"):
                p.mul_(0.3)
            if name.startswith("final_proj.weight"):
                p.mul_(2.0)


def yaml_list(names):
    return "[" + ", ".join(f"'{n}'" for n in names) + "]"


def write_config_yaml(path, config):
    lines = ["# ODAM associator settings (an ODAM-style training config; unrelated keys are ignored)",
             "seed: 42", "associator:",
             f"  descriptor_dim: {config['descriptor_dim']}",
             f"  keypoint_encoder: {list(config['keypoint_encoder'])}",
             f"  GNN_layers: {yaml_list(config['GNN_layers'])}",
             "  self_GNN_layers:"]
    lines += [f"    - {n}" for n in config["self_GNN_layers"]]
    lines += [f"  sinkhorn_iterations: {config['sinkhorn_iterations']}",
              f"  match_threshold: {config['match_threshold']}",
              "optimizer:", "  lr: 0.0001"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def bundled_model():
    model = oa.Associator(oa.load_config(os.path.join(ASSETS, "associator.yaml"))).eval()
    model.load_state_dict(torch.load(os.path.join(ASSETS, "associator.pth"), map_location="cpu")["model"])
    return model


def write_config(out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    g = torch.Generator().manual_seed(SEEDS[name])
    torch.manual_seed(SEEDS[name])
    if CONFIGS[name] is None:
        model = bundled_model()
        shutil.copyfile(os.path.join(ASSETS, "associator.pth"), os.path.join(out_dir, "associator.pth"))
    else:
        model = oa.Associator({**oa.DEFAULTS, **CONFIGS[name]}).eval()
        scale_weights(model, g)
        torch.save({"model": model.state_dict(), "epoch": 30,
                    "args": argparse.Namespace(config="config.yaml", batch_size=8, lr=1e-4)},
                   os.path.join(out_dir, "associator.pth"))
    config = model.config
    write_config_yaml(os.path.join(out_dir, "config.yaml"), config)
    if oa.load_config(os.path.join(out_dir, "config.yaml")) != config:
        raise SystemExit("config.yaml does not read back as the configuration")

    names = PROBLEMS_OF.get(name, list(PROBLEMS))
    for problem in names:
        m, n, lengths = PROBLEMS[problem]
        tracks, dets = make_problem(m, n, lengths, g)
        with torch.no_grad():
            z = model(oa.window_tracks(tracks), torch.tensor(dets, dtype=torch.float32))
        matches = oa.decide(z, config["match_threshold"])
        with open(os.path.join(out_dir, problem + ".in.json"), "w") as f:
            json.dump({"tracks": tracks, "detections": dets}, f)
        with open(os.path.join(out_dir, problem + ".out.json"), "w") as f:
            json.dump({"log_assignment": z.tolist(), "matches": matches}, f)
        p = z[:-1, :-1].exp()
        print(f"{name}/{problem}: {m}x{n}, {sum(t >= 0 for t in matches)} matched, "
              f"inner p in [{p.min():.3f}, {p.max():.3f}]")
    with open(os.path.join(out_dir, "problems.json"), "w") as f:
        json.dump(names, f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out_dir")
    args = parser.parse_args()
    torch.set_num_threads(2)
    for name in CONFIGS:
        write_config(os.path.join(args.out_dir, name), name)


if __name__ == "__main__":
    main()

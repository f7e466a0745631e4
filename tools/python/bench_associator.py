#!/usr/bin/env python3
"""Milliseconds per association step of ODAM's associator on PyTorch CPU (2 threads).

One step: window 60 tracks of 100 observations, run the network on them and 30 detections (through Sinkhorn),
then the decision rule. Random weights at the released sizes unless --weights (and --config) are given;
--save writes the random weights as a released-format associator.pth (for `odam bench associate`).
--device cuda runs the network on the GPU (windowing and the decision rule stay on the host, as on the CPU),
synchronising before each clock reading. The last line is machine-readable: `pytorch_ms MEDIAN FIRST`.

Usage: bench_associator.py [--tracks 60 --detections 30 --history 100 --repeat 5] [--weights W [--config Y]]
                           [--save PATH] [--device cpu|cuda]   (Debian's python3-torch)
"""
import argparse
import os
import sys
import time

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import odam_associator as oa  # noqa: E402
from blas_backend import loaded_blas  # noqa: E402


def random_observations(count, frame, g):
    obs = torch.rand(count, oa.OBS_DIM, generator=g)
    obs[:, 0] = frame
    obs[:, 15:] = oa.PAD  # the unused code
    return obs


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tracks", type=int, default=60)
    parser.add_argument("--detections", type=int, default=30)
    parser.add_argument("--history", type=int, default=100)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--weights")
    parser.add_argument("--config")
    parser.add_argument("--save")
    parser.add_argument("--device", choices=["cpu", "cuda"], default="cpu")
    args = parser.parse_args()
    if args.device == "cuda" and not torch.cuda.is_available():
        sys.exit("bench_associator.py: --device cuda, but torch.cuda.is_available() is False")
    torch.set_num_threads(2)
    g = torch.Generator().manual_seed(0)

    model = oa.Associator(oa.load_config(args.config)).eval()
    if args.weights:
        model.load_state_dict(torch.load(args.weights, map_location="cpu")["model"])
    if args.save:
        torch.save({"model": model.state_dict()}, args.save)
    tracks = [random_observations(args.history, 0, g).tolist() for _ in range(args.tracks)]
    for track in tracks:
        for f, row in enumerate(track):
            row[0] = float(f)
    dets = random_observations(args.detections, args.history, g)
    model = model.to(args.device)
    dets = dets.to(args.device)
    sync = torch.cuda.synchronize if args.device == "cuda" else (lambda: None)

    def step():
        with torch.no_grad():
            z = model(oa.window_tracks(tracks).to(args.device), dets)
        return oa.decide(z.cpu(), model.config["match_threshold"])

    times = []
    for _ in range(args.repeat + 1):
        sync()
        t0 = time.perf_counter()
        step()
        sync()
        times.append((time.perf_counter() - t0) * 1e3)
    first, rest = times[0], sorted(times[1:])
    where = f"CUDA ({torch.cuda.get_device_name(0)})" if args.device == "cuda" else \
        f"CPU ({torch.get_num_threads()} threads)"
    print(f"PyTorch {where}: {args.tracks} tracks x {args.detections} detections, "
          f"{args.history}-step histories: {rest[len(rest) // 2]:.1f} ms per step (first {first:.1f} ms)")
    print(f"pytorch_blas {loaded_blas() if args.device == 'cpu' else 'none (CUDA)'}")
    print(f"pytorch_ms {rest[len(rest) // 2]:.3f} {first:.3f}")


if __name__ == "__main__":
    main()

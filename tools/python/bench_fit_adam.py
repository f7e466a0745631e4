#!/usr/bin/env python3
"""ODAM's released back-end loss optimised with PyTorch Adam: the baseline of `odam bench fit`.

Reads the bench file `odam bench fit` writes (OBS.json of one object plus a "bench" entry with the
surface angles, the border, the depth cut, the class's inverse covariance, the iteration count and
the number of timed repeats) and fits the object as the released code does:

- parameters: translation t, yaw, scale parameters s (semi-axes a = s^2, s0 = sqrt(size / 2)) and
  two shape logits (e = 0.2 + 1.4 sigmoid(logit), starting at 0, i.e. e = 0.9);
- the fixed surface angles (eta, omega) give x = a1 f(cos eta, e1) f(cos omega, e2),
  y = a2 f(cos eta, e1) f(sin omega, e2), z = a3 f(sin eta, e1), f(c, e) = sign(c) |c|^e;
- per view the points are projected with K T_cw, those at depth <= min_depth are dropped, and the
  min/max box is compared with the detected one by an L1 loss on the kept sides (those farther than
  `border` px from the image border), averaged over the views and summed over the 4 sides;
- plus the prior 20 (s0 - s)^T Sigma^-1 (s0 - s);
- Adam, 200 iterations, learning rate 0.01 for t, yaw and s and 0.1 for the shape logits (the
  released values).

Prints its timing and, last, `adam_result {json}` with the fitted centre, yaw, semi-axes, exponents and
the median milliseconds of one full fit.

It runs on one CPU thread by default, as the Ceres fit does (--threads N for more; on a busy
machine torch's extra threads mostly spin).

Usage: bench_fit_adam.py BENCH.json [--threads N]   (Debian's python3-torch)
"""
import argparse
import json
import os
import statistics
import sys
import time

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blas_backend import loaded_blas  # noqa: E402


def signed_pow(c, e):
    return torch.sign(c) * torch.abs(c).clamp_min(1e-12) ** e


def fit(data):
    bench = data["bench"]
    obj = data["objects"][0]
    k = torch.tensor(data["K"], dtype=torch.float32)
    width, height = data["width"], data["height"]
    border, min_depth = bench["border"], bench["min_depth"]
    eta = torch.tensor(bench["eta"], dtype=torch.float32)
    omega = torch.tensor(bench["omega"], dtype=torch.float32)
    ce, se, co, so = torch.cos(eta), torch.sin(eta), torch.cos(omega), torch.sin(omega)
    inv_cov = torch.tensor(bench["inverse_covariance"], dtype=torch.float32)

    # Projection matrices K [R_cw | t_cw], detected sides and which sides are kept.
    projections, sides, kept = [], [], []
    for o in obj["observations"]:
        t_wc = torch.tensor(o["T_wc"], dtype=torch.float32)
        r_cw = t_wc[:3, :3].T
        projections.append(k @ torch.cat([r_cw, (-r_cw @ t_wc[:3, 3])[:, None]], dim=1))
        x1, y1, x2, y2 = o["box"]
        sides.append([x1, y1, x2, y2])
        kept.append([x1 > border, y1 > border, x2 < width - border, y2 < height - border])
    projections = torch.stack(projections)  # V x 3 x 4
    sides = torch.tensor(sides, dtype=torch.float32)
    kept = torch.tensor(kept, dtype=torch.float32)

    init = obj["init"]
    t = torch.tensor(init["center"], dtype=torch.float32, requires_grad=True)
    yaw = torch.tensor(float(init["yaw"]), dtype=torch.float32, requires_grad=True)
    s0 = torch.sqrt(torch.tensor(init["size"], dtype=torch.float32) / 2)
    s = s0.clone().requires_grad_(True)
    logits = torch.zeros(2, requires_grad=True)
    optimizer = torch.optim.Adam([{"params": [t, yaw, s]}, {"params": [logits], "lr": 0.1}], lr=0.01)

    for _ in range(bench["iterations"]):
        optimizer.zero_grad()
        e = 0.2 + 1.4 * torch.sigmoid(logits)
        a = s * s
        ring = signed_pow(ce, e[0])
        p_o = torch.stack([a[0] * ring * signed_pow(co, e[1]), a[1] * ring * signed_pow(so, e[1]), a[2] * signed_pow(se, e[0])], dim=1)
        c, sn = torch.cos(yaw), torch.sin(yaw)
        zero, one = torch.zeros(()), torch.ones(())
        r = torch.stack([torch.stack([c, -sn, zero]), torch.stack([sn, c, zero]), torch.stack([zero, zero, one])])
        p_w = p_o @ r.T + t
        pix = torch.cat([p_w, torch.ones(len(p_w), 1)], dim=1) @ projections.transpose(1, 2)  # V x N x 3
        valid = pix[:, :, 2] > min_depth
        uv = pix[:, :, :2] / (pix[:, :, 2:].abs() + 1e-6)
        big = torch.full_like(uv[:, :, 0], 1e6)
        box = torch.stack([torch.where(valid, uv[:, :, 0], big).min(dim=1).values,
                           torch.where(valid, uv[:, :, 1], big).min(dim=1).values,
                           torch.where(valid, uv[:, :, 0], -big).max(dim=1).values,
                           torch.where(valid, uv[:, :, 1], -big).max(dim=1).values], dim=1)
        loss = ((box - sides).abs() * kept).mean(dim=0).sum()
        d = (s0 - s)[None, :]
        loss = loss + 20 * (d @ inv_cov @ d.T)[0, 0]
        loss.backward()
        optimizer.step()
    e = 0.2 + 1.4 * torch.sigmoid(logits)
    return {"center": t.tolist(), "yaw": float(yaw), "axes": (s * s).tolist(), "epsilon": e.tolist()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bench")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    with open(args.bench) as f:
        data = json.load(f)
    times, result = [], None
    for _ in range(data["bench"]["repeat"] + 1):  # the first run warms up
        t0 = time.perf_counter()
        with torch.enable_grad():
            result = fit(data)
        times.append((time.perf_counter() - t0) * 1e3)
    result["ms"] = statistics.median(times[1:])
    result["threads"] = (f"(PyTorch {torch.__version__} CPU, {torch.get_num_threads()} thread(s), {loaded_blas()}; "
                         f"first run {times[0]:.0f} ms)")
    print(f"PyTorch Adam: {result['ms']:.1f} ms per fit of {data['bench']['iterations']} iterations")
    print("adam_result " + json.dumps(result))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Checks odam_associator.py against the released inference, written here from its formulas.

The reference below reads only the state dict (released key names) and works in float64, row per observation:
  - frame id -> sin on even channels, cos on odd, div_term = exp(-ln(10000) 2i / d); values 1..78 -> encoder;
  - attention with 4 heads, channel c in head c % 4, scores / sqrt(d / 4); x += mlp([x, merge(message)]);
  - a track: its last 100 observations, then rows of -1; the fuser over all 100 rows, then the mean;
  - the detections as the released _collater gives them: the first 30, then rows of -1 up to 30, all of them through
    the encoder, the frame encoding and every layer, no mask; only the real m x n scores into Sinkhorn;
  - Sinkhorn: Z = [[scores, bin], [bin, bin]], log mu = -log(m+n) m times then log n - log(m+n) (nu alike), u and v
    alternately, 100 (sinkhorn_iterations) times; the result plus log(m+n).

Checked: the collated tensor (30 columns, padding all -1, the 31st detection cut), the output's shape with its
dustbins, the mirror against the reference (random released-size weights and the bundled assets/associator.pth, for
1, 7, 30 and 31 detections), that its columns are distributions, that the padding is attended (without it the same
reference gives another log-assignment) and that the 31st detection is not seen; and the mirror's packed windows
(Associator.packed, the training's) against the same reference.

Usage: check_odam_associator.py   (Debian's python3-torch) exits 1 on the first failed check.
"""
import math
import os
import sys

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_associator_fixtures as fixtures  # noqa: E402
import odam_associator as oa  # noqa: E402

COLUMNS = 30  # the released _collater's detection columns


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        sys.exit(1)


def conv(sd, key, x):
    """A kernel-1 Conv1d on rows: x [L, in] -> [L, out]."""
    return x @ sd[key + ".weight"][:, :, 0].t() + sd[key + ".bias"]


def embed(sd, obs, d):
    """[L, 79] -> [L, d]."""
    h, i = obs[:, 1:], 0
    while f"encoder.{i}.weight" in sd:
        h = conv(sd, f"encoder.{i}", h)
        if f"encoder.{i + 2}.weight" in sd:
            h = torch.relu(h)
        i += 2
    channel = torch.arange(d, dtype=torch.float64)
    angle = obs[:, :1] * torch.exp(-math.log(10000.0) * (channel - channel % 2) / d)
    return h + torch.where(channel % 2 == 0, torch.sin(angle), torch.cos(angle))


def propagate(sd, key, x, src):
    """One attentional propagation: the update of x [L, d] from src [S, d]."""
    q, k, v = (conv(sd, f"{key}.attn.proj.{i}", t) for i, t in enumerate((x, src, src)))
    d = x.shape[1]
    message = torch.zeros_like(x)
    for h in range(4):
        p = torch.softmax(q[:, h::4] @ k[:, h::4].t() / math.sqrt(d / 4), dim=1)
        message[:, h::4] = p @ v[:, h::4]
    hidden = torch.relu(conv(sd, f"{key}.mlp.0", torch.cat([x, conv(sd, f"{key}.attn.merge", message)], dim=1)))
    return conv(sd, f"{key}.mlp.2", hidden)


def reference(sd, config, tracks, detections, pad=True):
    """The released log-assignment [(m+1), (n+1)] in float64; pad=False attends over the real detections only."""
    sd = {k: v.double() for k, v in sd.items()}
    d = config["descriptor_dim"]
    descs = []
    for track in tracks:
        rows = torch.tensor(track[-100:], dtype=torch.float64)
        x = embed(sd, torch.cat([rows, torch.full((100 - len(rows), 79), -1.0, dtype=torch.float64)]), d)
        for i in range(len(config["self_GNN_layers"])):
            x = x + propagate(sd, f"fuser.layers.{i}", x, x)
        descs.append(x.mean(dim=0))
    t = torch.stack(descs)
    real = torch.tensor(detections[:COLUMNS], dtype=torch.float64)
    n = len(real)
    rows = torch.cat([real, torch.full((COLUMNS - n, 79), -1.0, dtype=torch.float64)]) if pad else real
    det = embed(sd, rows, d)
    for i, name in enumerate(config["GNN_layers"]):
        key = f"gnn.layers.{i}"
        t, det = (t + propagate(sd, key, t, det if name == "cross" else t),
                  det + propagate(sd, key, det, t if name == "cross" else det))
    scores = (conv(sd, "final_proj", t) @ conv(sd, "final_proj", det).t() / math.sqrt(d))[:, :n]
    m = len(tracks)
    z = torch.full((m + 1, n + 1), float(sd["bin_score"]), dtype=torch.float64)
    z[:m, :n] = scores
    norm = -math.log(m + n)
    log_mu = torch.tensor([norm] * m + [math.log(n) + norm], dtype=torch.float64)
    log_nu = torch.tensor([norm] * n + [math.log(m) + norm], dtype=torch.float64)
    u, v = torch.zeros(m + 1, dtype=torch.float64), torch.zeros(n + 1, dtype=torch.float64)
    for _ in range(config["sinkhorn_iterations"]):
        u = log_mu - torch.logsumexp(z + v[None, :], dim=1)
        v = log_nu - torch.logsumexp(z + u[:, None], dim=0)
    return z + u[:, None] + v[None, :] - norm


def random_model(seed):
    """Released sizes, weights spread as the parity fixtures spread them."""
    torch.manual_seed(seed)
    model = oa.Associator(oa.DEFAULTS).eval()
    fixtures.scale_weights(model, torch.Generator().manual_seed(seed))
    return model


def check_collate():
    g = torch.Generator().manual_seed(1)
    _, dets = fixtures.make_problem(3, 31, [5], g)
    columns, kept = oa.collate_detections(dets[:7])
    check(tuple(columns.shape) == (79, COLUMNS) and kept == 7, f"7 detections collate to {tuple(columns.shape)}")
    check(torch.equal(columns[:, :7], torch.tensor(dets[:7]).t()), "the real columns are the detections")
    check(bool((columns[:, 7:] == -1).all()), "the 23 padding columns are all -1, frame id included")
    columns, kept = oa.collate_detections(dets)
    check(kept == COLUMNS and torch.equal(columns, torch.tensor(dets[:COLUMNS]).t()),
          "31 detections collate to the first 30, the 31st cut")


def check_model(name, model, problems):
    config = model.config
    sd = model.state_dict()
    for m, n, lengths, seed in problems:
        tracks, dets = fixtures.make_problem(m, n, lengths, torch.Generator().manual_seed(seed))
        # float32 values, as window_tracks holds them
        tracks = [torch.tensor(t, dtype=torch.float32).tolist() for t in tracks]
        with torch.no_grad():
            z = model.double()(oa.window_tracks(tracks).double(), torch.tensor(dets, dtype=torch.float64))
        kept = min(n, COLUMNS)
        check(tuple(z.shape) == (m + 1, kept + 1), f"{name} {m}x{n}: output {tuple(z.shape)}, dustbins included")
        want = reference(sd, config, tracks, dets)
        err = (z - want).abs().max().item()
        check(err < 1e-9, f"{name} {m}x{n}: the mirror (in float64) is {err:.1e} from the released formulas")
        model.packed = True
        with torch.no_grad():
            z_packed = model(oa.window_tracks(tracks).double(), torch.tensor(dets, dtype=torch.float64))
        model.packed = False
        err = (z_packed - want).abs().max().item()
        check(err < 1e-9, f"{name} {m}x{n}: its packed windows (training's) are {err:.1e} from the released formulas")
        cols = want.exp()[:, :kept].sum(dim=0)
        check(bool(((cols - 1).abs() < 1e-6).all()), f"{name} {m}x{n}: each detection's column sums to 1")
        unpadded = reference(sd, config, tracks, dets, pad=False)
        change = (unpadded - want).abs().max().item()
        if kept < COLUMNS:
            check(change > 1e-2, f"{name} {m}x{n}: the padding is attended (it changes the log-assignment by "
                                 f"{change:.2f})")
        if n > COLUMNS:
            other = dets[:COLUMNS] + [[-5.0 - v for v in dets[COLUMNS]]] + dets[COLUMNS + 1:]
            with torch.no_grad():
                z_other = model(oa.window_tracks(tracks).double(), torch.tensor(other, dtype=torch.float64))
            check(torch.equal(z, z_other), f"{name} {m}x{n}: the 31st detection is not seen")


def main():
    torch.set_num_threads(2)
    check_collate()
    # (tracks, detections, history lengths, seed)
    problems = [(3, 1, [150], 11), (5, 7, [1, 100, 250], 12), (6, 30, [40, 120], 13), (4, 31, [2, 80], 14)]
    check_model("random", random_model(5), problems)
    check_model("bundled", fixtures.bundled_model(), problems)


if __name__ == "__main__":
    main()

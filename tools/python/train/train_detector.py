"""Trains the default detector (detector_train_model.DEFAULT) on a pre-built cache (build_cache.py).

  python3 train_detector.py --train TRAIN.pt --val VAL.pt --out RUN_DIR [--minutes 70] [--workers 2] [--seed 0]

--workers processes of one thread each train data-parallel (DistributedDataParallel over gloo); on a busy 2-core
machine that is several times faster than one process with two OpenMP threads, whose threads wait on each other.

Seeded and resumable: RUN_DIR/last.pt holds the model, optimiser, step, elapsed time and RNG states, written
every --ckpt-every steps; running the same command again continues from it. The schedule is by wall time: the
learning rate drops 10x after 75% of --minutes. Every --eval-every steps the held-out metrics (detector_eval) are
printed and the model is exported to RUN_DIR/detector.pth, so a cut-off run still leaves a usable model.
"""
import argparse
import dataclasses
import os
import random
import time

import numpy as np
import torch
import torch.distributed as dist
import torch.multiprocessing as mp

import detector_eval
import detector_losses
import detector_train_model as M
from labels import ANGLE_BINS

TARGET_KEYS = ("cls", "box", "offset", "depth", "size", "yaw_bin")


def batch_targets(cache, idx, flip):
    """Per-image target dicts (padding dropped), mirrored where flip[b]: cx -> 1 - cx, offset x -> -x, yaw -> pi - yaw
    (in the camera frame and relative to the ray alike)."""
    targets = []
    for b, i in enumerate(idx):
        n = int((cache["cls"][i] >= 0).sum())
        t = {k: cache[k][i, :n].clone() for k in TARGET_KEYS}
        if flip[b]:
            t["box"][:, 0] = 1 - t["box"][:, 0]
            t["offset"][:, 0] = -t["offset"][:, 0]
            t["yaw_bin"] = (ANGLE_BINS - t["yaw_bin"]) % ANGLE_BINS
        targets.append(t)
    return targets


def batch_images(cache, idx, flip, gen):
    x = M.normalise(cache["images"][idx])
    f = torch.as_tensor(flip)
    x[f] = x[f].flip(-1)
    # Photometric jitter: per-image gain and offset (in normalised units).
    gain = 1 + 0.2 * (torch.rand(len(idx), 1, 1, 1, generator=gen) - 0.5)
    bias = 0.2 * (torch.rand(len(idx), 3, 1, 1, generator=gen) - 0.5)
    return (x * gain + bias).contiguous(memory_format=torch.channels_last)


def save_state(path, model, opt, step, elapsed, epoch, order_pos, order):
    state = {"model": model.state_dict(), "opt": opt.state_dict(), "step": step, "elapsed": elapsed, "epoch": epoch,
             "order_pos": order_pos, "order": order, "torch_rng": torch.get_rng_state(),
             "py_rng": random.getstate(), "np_rng": np.random.get_state()}
    torch.save(state, path + ".tmp")
    os.replace(path + ".tmp", path)


def run(rank, a):
    torch.set_num_threads(1)
    dist.init_process_group("gloo", init_method=f"tcp://127.0.0.1:{a.port}", rank=rank, world_size=a.workers)
    lead = rank == 0
    torch.manual_seed(a.seed)
    random.seed(a.seed)
    np.random.seed(a.seed)
    train = torch.load(a.train)
    val = torch.load(a.val) if lead else None
    for path, cache in ((a.train, train), (a.val, val)):
        if cache is not None and cache.get("azimuth") != "forward":
            raise SystemExit(f"{path}: a cache from before the released camera azimuth (its yaw bins are a quarter "
                             "turn off): build it again with build_cache.py")
    meta = {"short_side": train["images"].shape[1], "max_size": train["images"].shape[2], "yaw": train["yaw"],
            "boxes": train.get("box_mode", "modal"), "azimuth": "forward"}
    model = M.build(dataclasses.replace(M.DEFAULT, dilation=a.dilation))
    opt = torch.optim.AdamW(model.parameters(), lr=a.lr, weight_decay=1e-4)
    n = len(train["meta"])
    step, elapsed, epoch, order_pos, order = 0, 0.0, 0, 0, torch.randperm(n).tolist()
    last = os.path.join(a.out, "last.pt")
    if not os.path.exists(last) and a.init:
        # Fine-tuning an exported checkpoint: its FrozenBatchNorm2d keys are BatchNorm2d's less num_batches_tracked.
        init = torch.load(a.init, map_location="cpu")["model"]
        missing, unexpected = model.load_state_dict({k: v.float() for k, v in init.items()}, strict=False)
        if unexpected or any(not k.endswith("num_batches_tracked") for k in missing):
            raise SystemExit(f"{a.init}: not a checkpoint of this architecture (missing {missing[:3]}, "
                             f"unexpected {unexpected[:3]})")
        if lead:
            print(f"initialised from {a.init}", flush=True)
    if os.path.exists(last):
        s = torch.load(last)
        model.load_state_dict(s["model"])
        opt.load_state_dict(s["opt"])
        step, elapsed, epoch, order_pos, order = s["step"], s["elapsed"], s["epoch"], s["order_pos"], s["order"]
        torch.set_rng_state(s["torch_rng"])
        random.setstate(s["py_rng"])
        np.random.set_state(s["np_rng"])
        if len(order) != n:  # continuing on another training set (fine-tuning): a fresh pass over it
            order_pos, order = 0, torch.randperm(n).tolist()
        if lead:
            print(f"resumed at step {step}, {elapsed / 60:.1f} min", flush=True)
    ddp = torch.nn.parallel.DistributedDataParallel(M.AllLayers(model))
    gen = torch.Generator().manual_seed(a.seed + step * a.workers + rank)
    if lead:
        val_frames = list(range(0, len(val["meta"]), max(1, len(val["meta"]) // a.eval_frames)))[:a.eval_frames]
        print(f"{n} training frames, {sum(p.numel() for p in model.parameters())} parameters, {a.workers} workers, "
              f"meta {meta}", flush=True)
    model.train()
    t0, run_avg = time.time() - elapsed, {}
    per_step = a.batch * a.workers
    while True:
        # The lead's clock decides the schedule and the end for every worker.
        clock = torch.tensor([time.time() - t0])
        dist.broadcast(clock, 0)
        elapsed = float(clock)
        if elapsed > a.minutes * 60:
            break
        lr = a.lr * (0.1 if elapsed > 0.75 * a.minutes * 60 else 1.0)
        for g in opt.param_groups:
            g["lr"] = lr
        if order_pos + per_step > n:
            epoch, order_pos, order = epoch + 1, 0, torch.randperm(n).tolist()
        idx = order[order_pos + rank * a.batch:order_pos + (rank + 1) * a.batch]
        order_pos += per_step
        flip = (torch.rand(len(idx), generator=gen) < 0.5).tolist()
        outs = ddp(batch_images(train, idx, flip, gen))
        loss, terms = detector_losses.set_loss(outs, batch_targets(train, idx, flip))
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 0.1)
        opt.step()
        step += 1
        if not lead:
            continue
        for k, v in dict(terms, total=float(loss)).items():
            run_avg[k] = 0.95 * run_avg.get(k, v) + 0.05 * v
        if step % 20 == 0:
            print(f"step {step} ep {epoch} {elapsed / 60:.1f} min lr {lr:.0e} " +
                  " ".join(f"{k} {v:.3f}" for k, v in run_avg.items()), flush=True)
        if step % a.ckpt_every == 0:
            save_state(last, model, opt, step, time.time() - t0, epoch, order_pos, order)
        if step % a.eval_every == 0:
            metrics = detector_eval.evaluate(model, val, val_frames)
            print(f"eval step {step}: " + " ".join(f"{k} {v:.3f}" for k, v in metrics.items()), flush=True)
            M.export(model, os.path.join(a.out, "detector.pth"), epoch, meta)
    if lead:
        save_state(last, model, opt, step, time.time() - t0, epoch, order_pos, order)
        M.export(model, os.path.join(a.out, "detector.pth"), epoch, meta)
        metrics = detector_eval.evaluate(model, val)
        print(f"final step {step} epoch {epoch}: " + " ".join(f"{k} {v:.3f}" for k, v in metrics.items()), flush=True)
    dist.destroy_process_group()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--train", required=True)
    p.add_argument("--val", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--minutes", type=float, default=70)
    p.add_argument("--batch", type=int, default=8, help="per worker")
    p.add_argument("--lr", type=float, default=2e-4)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--port", type=int, default=29517)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--dilation", action="store_true",
                   help="DETR's DC5: layer4 at stride 16 (about 2.2x the step time); an undilated --init loads into it")
    p.add_argument("--init", help="an exported detector.pth to start from (ignored when OUT/last.pt resumes a run)")
    p.add_argument("--eval-every", type=int, default=300)
    p.add_argument("--eval-frames", type=int, default=120)
    p.add_argument("--ckpt-every", type=int, default=50)
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    mp.spawn(run, args=(a,), nprocs=a.workers)


if __name__ == "__main__":
    main()

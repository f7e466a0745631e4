"""Trains the default associator (odam_associator.Associator, CONFIG below) with ODAM's negative log-likelihood of
the ground-truth assignment, dustbin row and column included, on problems from associator_data.

  python3 train_associator.py --train SEQ_LIST.txt --val SEQ_LIST.txt --out RUN_DIR [--minutes 30] [--seed 0]
      [--detected PASS_LIST.txt --detected-val PASS_LIST.txt [--detected-share 0.5] [--rollout-share S [--policy W]]]
      [--init CKPT [--uncalibrate T,B]]

SEQ_LIST.txt: one sequence directory per line, for the simulated detector. PASS_LIST.txt: "RUN_DIR SEQ_DIR" per line,
the bundled detector's passes (RUN_DIR/detections.json from odam run, RUN_DIR/oracle.json from odam oracle --amodal;
associator_data.detected_scene); --detected-share of the problems come from them. Both are cached in RUN_DIR/*.pt.
--rollout-share S: a share S of the problems instead come from the tracks the associator W (the bundled one by
default) leaves on the detected passes as odam runs it (rollout.py; cached in RUN_DIR/rollout_*.pt), and the held-out
passes' rollouts are a third held-out set.
--init starts from a checkpoint; --uncalibrate T,B first undoes calibrate_associator.py's temperature T (final_proj
divided by sqrt(T)) and sets the dustbin score to B, the value before calibration. Seeded
and resumable (RUN_DIR/last.pt, every --ckpt-every steps); the model is exported to RUN_DIR/associator.pth at every
evaluation. The held-out metrics are the matching accuracy, the share of detections whose decision (odam_associator.
decide: Hungarian, p > 0.1) is the right track, or no track for a new object, and the same under the released rule
that odam runs (decide_released: p >= 0.8 to attach or to start a track, else dropped); calibrate_associator.py
tunes the model's confidence for the latter.
"""
import argparse
import os
import random
import sys
import time

import numpy as np
import torch

import associator_data as D
import rollout as R

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import odam_associator as A  # noqa: E402

# Narrower than released (descriptor 256) to fit the bundled-asset budget; written to assets/associator.yaml.
CONFIG = {**A.DEFAULTS, "descriptor_dim": 128, "keypoint_encoder": [128]}
PROBLEMS_PER_STEP = 8
ROLLOUT_STATES = 16  # problems drawn from one rollout at a time (its tracks are many: about 75 at the end of a room)
ROLLOUT_VAL_STATES = 20  # held-out problems per validation room


def nll(log_assignment, target):
    """Mean negative log-likelihood of the assignment: matched pairs, new detections (dustbin row) and tracks
    no detection belongs to (dustbin column)."""
    m, n = log_assignment.shape[0] - 1, log_assignment.shape[1] - 1
    rows = torch.where(target >= 0, target, torch.full_like(target, m))
    terms = [log_assignment[rows, torch.arange(n)]]
    unmatched = torch.ones(m, dtype=torch.bool)
    unmatched[target[target >= 0]] = False
    terms.append(log_assignment[:m][unmatched, n])
    return -torch.cat(terms).mean()


def with_calibration(state_dict, temperature, bin_score):
    """A copy of the state dict whose scores are `temperature` times larger (final_proj, which both sides go through,
    scaled by its square root) and whose dustbin score is bin_score: calibrate_associator.py's fold."""
    sd = dict(state_dict)
    sd["final_proj.weight"] = sd["final_proj.weight"] * temperature ** 0.5
    sd["final_proj.bias"] = sd["final_proj.bias"] * temperature ** 0.5
    sd["bin_score"] = torch.tensor(bin_score, dtype=sd["bin_score"].dtype)
    return sd


def cached(out, make):
    """What `out` holds, or make()'s value, saved there first (whole or not at all: a run cut off leaves no cache)."""
    if os.path.exists(out):
        return torch.load(out, weights_only=False)
    value = make()
    torch.save(value, out + ".tmp")
    os.replace(out + ".tmp", out)
    return value


def rollout_cache(scenes, policy, out, jobs):
    """rollout.roll_out_all of the scenes with policy (weights, config), cached in `out`."""
    return cached(out, lambda: R.roll_out_all(scenes, *policy, jobs))


def labels_cache(list_file, out, detected=False):
    def make():
        with open(list_file) as f:
            return [D.list_scene(line.split(), detected) for line in f if line.strip()]
    return cached(out, make)


@torch.no_grad()
def evaluate(model, problems):
    model.eval()
    right = released = total = 0
    for tracks, dets, target in problems:
        la = model(tracks, dets)
        decision = A.decide(la, CONFIG["match_threshold"])
        right += sum(int(d == t) for d, t in zip(decision, target.tolist()))
        released += sum(int(d == t) for d, t in zip(A.decide_released(la), target.tolist()))
        total += len(decision)
    model.train()
    return right / max(total, 1), released / max(total, 1), total


def export(model, path, step):
    tmp = path + ".tmp"
    torch.save({"model": model.state_dict(), "epoch": step, "config": CONFIG}, tmp)
    os.replace(tmp, path)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--train", required=True)
    p.add_argument("--val", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--minutes", type=float, default=30)
    p.add_argument("--lr", type=float, default=1e-4)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--eval-every", type=int, default=200)
    p.add_argument("--ckpt-every", type=int, default=50)
    p.add_argument("--detected")
    p.add_argument("--detected-val")
    p.add_argument("--detected-share", type=float, default=0.5)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--val-max", type=int, default=0, help="evaluate on every k-th held-out problem, at most this many")
    p.add_argument("--init")
    p.add_argument("--uncalibrate")
    p.add_argument("--young", type=float, default=0.0,
                   help="chance that a training problem shows a track as young (associator_data.sequence_problems)")
    p.add_argument("--hide", type=float, default=0.0,
                   help="chance that a training problem leaves a track out (associator_data.sequence_problems)")
    p.add_argument("--split", type=float, default=0.0,
                   help="chance that a training problem adds a young copy of a track "
                   "(associator_data.sequence_problems)")
    p.add_argument("--from-zero", type=float, default=0.0,
                   help="chance that a sequence's frame ids start at 0 (associator_data.sequence_problems)")
    p.add_argument("--rollout-share", type=float, default=0.0,
                   help="share of the problems from --policy's own tracks on the detected passes (rollout.py)")
    p.add_argument("--policy", default=os.path.join(A.BUNDLED, "associator.pth"),
                   help="the associator rolled out for --rollout-share (calibrated, as odam runs it)")
    p.add_argument("--jobs", type=int, default=2, help="processes for the rollouts")
    a = p.parse_args()
    if bool(a.detected) != bool(a.detected_val):
        p.error("--detected and --detected-val go together")
    if a.rollout_share and not a.detected:
        p.error("--rollout-share rolls out the --detected passes")
    torch.set_num_threads(a.threads)
    os.makedirs(a.out, exist_ok=True)
    torch.manual_seed(a.seed)
    random.seed(a.seed)
    rng = np.random.default_rng(a.seed)
    train = labels_cache(a.train, os.path.join(a.out, "train_labels.pt"))
    val = labels_cache(a.val, os.path.join(a.out, "val_labels.pt"))
    val_rng = np.random.default_rng(12345)  # the same held-out problems every time
    val_sets = {"simulated": [pr for scene in val for pr in D.sequence_problems(scene, val_rng)]}
    detected = []
    if a.detected:
        detected = labels_cache(a.detected, os.path.join(a.out, "detected_train.pt"), detected=True)
        dval = labels_cache(a.detected_val, os.path.join(a.out, "detected_val.pt"), detected=True)
        val_sets["detected"] = [pr for scene in dval for pr in D.sequence_problems(scene, val_rng)]
    rollouts = []
    if a.rollout_share:
        policy = (a.policy, os.path.join(A.BUNDLED, "associator.yaml"))
        rollouts = list(zip(detected, rollout_cache(detected, policy, os.path.join(a.out, "rollout_train.pt"), a.jobs)))
        val_rollouts = zip(dval, rollout_cache(dval, policy, os.path.join(a.out, "rollout_val.pt"), a.jobs))
        val_sets["rollout"] = [pr for scene, assigned in val_rollouts
                               for pr in R.rollout_problems(scene, assigned, val_rng, ROLLOUT_VAL_STATES)]
    if a.val_max:
        val_sets = {k: v[::-(-len(v) // a.val_max)] for k, v in val_sets.items()}
    model = A.Associator(CONFIG)
    model.packed = True  # the released model's outputs and gradients without the padding's work (to rounding)
    if a.init:
        sd = torch.load(a.init, weights_only=False)["model"]
        if a.uncalibrate:
            t, b = (float(v) for v in a.uncalibrate.split(","))
            sd = with_calibration(sd, 1 / t, b)
        model.load_state_dict(sd)
    opt = torch.optim.Adam(model.parameters(), lr=a.lr)
    step, elapsed = 0, 0.0
    last = os.path.join(a.out, "last.pt")
    if os.path.exists(last):
        s = torch.load(last)
        model.load_state_dict(s["model"])
        opt.load_state_dict(s["opt"])
        step, elapsed = s["step"], s["elapsed"]
        torch.set_rng_state(s["torch_rng"])
        random.setstate(s["py_rng"])
        rng = s["np_rng"]
        for g in opt.param_groups:  # --lr wins over the saved one, to continue at another rate
            g["lr"] = a.lr
        print(f"resumed at step {step}, {elapsed / 60:.1f} min", flush=True)
    print(f"{len(train)} simulated and {len(detected)} detected training sequences, held-out problems "
          f"{ {k: len(v) for k, v in val_sets.items()} }, "
          f"{sum(p.numel() for p in model.parameters())} parameters", flush=True)
    t0, avg = time.time() - elapsed, None
    pool = []
    while time.time() - t0 < a.minutes * 60:
        while len(pool) < PROBLEMS_PER_STEP:
            if rollouts and rng.random() < a.rollout_share:
                scene, assigned = rollouts[int(rng.integers(len(rollouts)))]
                pool += R.rollout_problems(scene, assigned, rng, ROLLOUT_STATES)
            else:
                source = detected if detected and rng.random() < a.detected_share else train
                pool += D.sequence_problems(source[int(rng.integers(len(source)))], rng, a.young, a.hide, a.split,
                                            a.from_zero)
            random.shuffle(pool)
        batch, pool = pool[:PROBLEMS_PER_STEP], pool[PROBLEMS_PER_STEP:]
        loss = sum(nll(model(t, d), g) for t, d, g in batch) / len(batch)
        opt.zero_grad()
        loss.backward()
        opt.step()
        step += 1
        avg = float(loss) if avg is None else 0.95 * avg + 0.05 * float(loss)
        if step % 20 == 0:
            print(f"step {step} {(time.time() - t0) / 60:.1f} min nll {avg:.4f}", flush=True)
        if step % a.ckpt_every == 0:
            state = {"model": model.state_dict(), "opt": opt.state_dict(), "step": step, "elapsed": time.time() - t0,
                     "torch_rng": torch.get_rng_state(), "py_rng": random.getstate(), "np_rng": rng}
            torch.save(state, last + ".tmp")
            os.replace(last + ".tmp", last)
        if step % a.eval_every == 0:
            report(model, val_sets, f"eval step {step}:")
            export(model, os.path.join(a.out, "associator.pth"), step)
    export(model, os.path.join(a.out, "associator.pth"), step)
    # avg is None when no step ran (a finished run resumed, or --minutes 0 to score the --init checkpoint)
    report(model, val_sets, f"final step {step}:" + ("" if avg is None else f" nll {avg:.4f}"))


def report(model, val_sets, head):
    for name, problems in val_sets.items():
        acc, released, n = evaluate(model, problems)
        print(f"{head} {name}: matching accuracy {acc:.4f}, released rule {released:.4f} over {n} detections",
              flush=True)


if __name__ == "__main__":
    main()

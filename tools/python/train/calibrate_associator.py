"""Calibrates a trained associator for the released decision rule, without changing its architecture.

  python3 calibrate_associator.py IN.pth SEQ_LIST.txt OUT.pth [--problems 400] [--seed 0] [--detected [--rollout R.pt]]

The released rule attaches a detection only when its assignment probability is at least 0.8, and starts a track only
when its dustbin probability is (odam_associator.decide_released); anything else is dropped. An associator trained
with the NLL for a short time ranks well but is not that confident, so most of its detections are dropped. Two
numbers set the confidence: a temperature T on the scores before Sinkhorn (folded into final_proj, which both sides
go through: scaling its weight and bias by sqrt(T) scales every score by T) and the dustbin score bin_score. This
grid-searches both for the best released-rule accuracy on problems from SEQ_LIST (training sequences, never the
evaluation scenes; with --detected, SEQ_LIST is a list of the bundled detector's passes as train_associator.py's
--detected takes) and writes OUT.pth with the two folded in. The networks' outputs change only through them.
With --rollout, the problems are the states of the rollouts in R.pt (train_associator.py --rollout-share caches them
for its --detected list, in the list's order), as odam's tracker leaves them (rollout.rollout_problems).
"""
import argparse
import os
import sys

import numpy as np
import torch

import associator_data as D
import rollout as R
import train_associator as T

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import odam_associator as A  # noqa: E402

TEMPERATURES = (1.0, 2.0, 4.0, 6.0, 8.0, 12.0, 16.0)
BIN_RATIOS = tuple(np.linspace(-0.5, 1.5, 9))  # the dustbin score in units of T: scores and dustbin scale together


def released_accuracy(problems, temperature, bin_score, iters):
    """Share of detections whose released decision is the right track, or a new track for a new object."""
    right = total = 0
    alpha = torch.tensor(float(bin_score))
    for scores, target in problems:
        la = A.log_optimal_transport(scores * temperature, alpha, iters)[0]
        decision = A.decide_released(la)
        right += sum(int(d == t) for d, t in zip(decision, target.tolist()))
        total += len(decision)
    return right / max(total, 1)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("checkpoint")
    p.add_argument("seq_list")
    p.add_argument("out")
    p.add_argument("--problems", type=int, default=400)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--detected", action="store_true")
    p.add_argument("--from-zero", type=float, default=0.0,
                   help="chance that a problem's frame ids start at 0, as odam numbers them (sequence_problems)")
    p.add_argument("--rollout", help="rollouts of SEQ_LIST's passes (train_associator.py's RUN_DIR/rollout_train.pt)")
    p.add_argument("--max-temperature", type=float, default=max(TEMPERATURES),
                   help="search only T up to this: larger scores cost odam's fp32 parity with PyTorch in proportion")
    a = p.parse_args()
    torch.set_num_threads(1)
    ck = torch.load(a.checkpoint, map_location="cpu")
    model = A.Associator(ck.get("config", T.CONFIG))
    model.load_state_dict(ck["model"])
    model.eval()
    model.packed = True  # the same scores to rounding, without the padding's work
    with open(a.seq_list) as f:
        seqs = [line.split() for line in f if line.strip()]
    if a.rollout and not a.detected:
        p.error("--rollout goes with --detected")
    rollouts = torch.load(a.rollout, weights_only=False) if a.rollout else None
    if rollouts is not None and len(rollouts) != len(seqs):
        p.error(f"{a.rollout} holds {len(rollouts)} rollouts for the {len(seqs)} passes of {a.seq_list}")
    rng = np.random.default_rng(a.seed)
    problems = []
    for i in rng.permutation(len(seqs)):
        scene = D.list_scene(seqs[i], a.detected)
        if rollouts is not None:
            source = R.rollout_problems(scene, rollouts[i], rng, T.ROLLOUT_VAL_STATES)
        else:
            source = D.sequence_problems(scene, rng, from_zero=a.from_zero)
        for tracks, dets, target in source:
            with torch.no_grad():
                problems.append((model.scores(tracks, dets), target))
        if len(problems) >= a.problems:
            break
    problems = problems[:a.problems]
    iters = model.config["sinkhorn_iterations"]
    base = released_accuracy(problems, 1.0, float(model.bin_score), iters)
    print(f"{len(problems)} problems; as trained (T 1, bin {float(model.bin_score):.3f}): released-rule accuracy "
          f"{base:.4f}", flush=True)
    best = (base, 1.0, float(model.bin_score))
    for t in (t for t in TEMPERATURES if t <= a.max_temperature):
        for b in (t * r for r in BIN_RATIOS):
            acc = released_accuracy(problems, t, b, iters)
            if acc > best[0]:
                best = (acc, t, float(b))
        print(f"T {t}: best so far {best[0]:.4f} at T {best[1]}, bin {best[2]:.2f}", flush=True)
    acc, t, b = best
    out = dict(ck, model=T.with_calibration(ck["model"], t, b), calibration={"temperature": t, "bin_score": b, "released_accuracy": acc,
                                          "problems": len(problems)})
    torch.save(out, a.out + ".tmp")
    os.replace(a.out + ".tmp", a.out)
    print(f"wrote {a.out}: T {t}, bin_score {b:.3f}, released-rule accuracy {base:.4f} -> {acc:.4f}", flush=True)


if __name__ == "__main__":
    main()

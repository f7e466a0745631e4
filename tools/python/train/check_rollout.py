"""rollout.py against answers worked out by hand.

  /usr/bin/python3 check_rollout.py

- kept_detections: the 30 highest scores, highest first, as host/mapping/decide.cpp top_detections keeps them.
- object_track: of the tracks whose most common instance is the detection's, the one with most of it.
- roll_out with two stand-in associators: one that attaches a detection to the track of its class (every instance
  its own class here), and one that gives every detection to the dustbin. The tracks they leave, the restarts,
  and the problems at their states (tracks in order of creation, frame ids from 0, targets the object's track).
"""
import collections
import math

import numpy as np
import torch

import checks
import rollout as R

LOG_ZERO = math.log(1e-9)


def det(instance, class_id, box, score):
    return {"instance": instance, "class_id": class_id, "box_px": box, "t_co": np.array([0.0, 0.0, 2.0]),
            "dims": np.ones(3), "yaw": 0.0, "score": score}


def scene():
    """Three frames from one fixed camera: instance 3 in every frame, instance 5 from the second, a detection of
    nothing (class 7) in the third. Frame 2's detections by score: the spurious one, instance 3, instance 5."""
    a, b, c = [10, 10, 40, 40], [60, 20, 90, 50], [120, 80, 150, 110]
    frames = [[det(3, 3, a, 0.9)], [det(3, 3, a, 0.9), det(5, 5, b, 0.8)],
              [det(5, 5, b, 0.7), det(-1, 7, c, 0.95), det(3, 3, a, 0.8)]]
    k = np.array([[100, 0, 80], [0, 100, 60], [0, 0, 1.0]])
    return {"k": k, "width": 160, "height": 120, "frames": [(f, np.eye(4), d) for f, d in enumerate(frames)],
            "detected": True}


def by_class(window, rows):
    """Log-assignment that matches a detection to the track whose observations' class is the detection's."""
    m, n = window.shape[0], rows.shape[0]
    la = torch.full((m + 1, n + 1), LOG_ZERO)
    for j in range(n):
        same = [t for t in range(m) if window[t, 0, 1] == rows[j, 1]]
        la[same[0] if same else m, j] = 0.0
    return la


def to_dustbin(window, rows):
    la = torch.full((window.shape[0] + 1, rows.shape[0] + 1), LOG_ZERO)
    la[-1, :] = 0.0
    return la


def check_kept(failures):
    dets = [{"score": s} for s in np.linspace(0.1, 0.9, 35)]
    dets.append({"score": 0.9})  # a tie: the earlier one first
    kept = R.kept_detections(dets)
    expected = [34, 35] + list(range(33, 5, -1))
    if kept != expected:
        failures.append(f"kept_detections: {kept}, expected {expected}")


def check_object_track(failures):
    owners = [collections.Counter({3: 2, 5: 1}), collections.Counter({3: 4}), collections.Counter({-1: 2, 5: 1})]
    got = [R.object_track(owners, i) for i in (3, 5, -1, 9)]
    if got != [1, -1, -1, -1]:
        failures.append(f"object_track of instances 3, 5, -1, 9: {got}, expected [1, -1, -1, -1]")


def check_roll_out(failures):
    s = scene()
    assigned = R.roll_out(s, by_class)
    if assigned != [[0], [0, 1], [1, 2, 0]]:
        failures.append(f"roll_out by class: {assigned}, expected [[0], [0, 1], [1, 2, 0]]")
    if R.restarts(s, assigned) != 0:
        failures.append(f"roll_out by class: {R.restarts(s, assigned)} restarts, expected 0")
    problems = R.rollout_problems(s, assigned, np.random.default_rng(0))
    targets = [p[2].tolist() for p in problems]
    if targets != [[0, -1], [-1, 0, 1]]:
        failures.append(f"rollout problems by class: targets {targets}, expected [[0, -1], [-1, 0, 1]]")
    elif problems[1][0].shape[0] != 2:
        failures.append(f"rollout problems by class: {problems[1][0].shape[0]} tracks at frame 2, expected 2")
    else:
        ids = [[float(v) for v in t[:, 0] if v != R.D.PAD] for t in problems[1][0]]
        det_ids, det_classes = problems[1][1][:, 0].tolist(), problems[1][1][:, 1].tolist()
        if ids != [[0.0, 1.0], [1.0]] or det_ids != [2.0] * 3 or det_classes != [7.0, 3.0, 5.0]:
            failures.append(f"rollout problems by class at frame 2: tracks' frame ids {ids}, detections' ids "
                            f"{det_ids} and classes {det_classes}; expected [[0, 1], [1]], 2 and [7, 3, 5]")
    one = R.rollout_problems(s, assigned, np.random.default_rng(0), count=1)
    if len(one) != 1 or one[0][2].tolist() not in [[0, -1], [-1, 0, 1]]:
        failures.append(f"rollout_problems count=1: {len(one)} problems, expected one of the two")

    # Every detection to the dustbin: a new track each. Frame 1's instance 3 and frame 2's instances 5 and 3 start
    # one while their object has one; frame 2's targets are those tracks: 3's first (tracks 0, 1: one each), 5's 2.
    assigned = R.roll_out(s, to_dustbin)
    if assigned != [[0], [1, 2], [5, 3, 4]] or R.restarts(s, assigned) != 3:
        failures.append(f"roll_out to the dustbin: {assigned}, {R.restarts(s, assigned)} restarts; expected "
                        "[[0], [1, 2], [5, 3, 4]] and 3")
    targets = [p[2].tolist() for p in R.rollout_problems(s, assigned, np.random.default_rng(0))]
    if targets != [[0, -1], [-1, 0, 2]]:
        failures.append(f"rollout problems to the dustbin: targets {targets}, expected [[0, -1], [-1, 0, 2]]")


if __name__ == "__main__":
    checks.run("rollout", check_kept, check_object_track, check_roll_out)

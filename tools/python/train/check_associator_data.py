"""associator_data's mirrors of odam's C++ against answers worked out by hand.

  /usr/bin/python3 check_associator_data.py

- estimate (host/mapping/tracks.cpp): a box seen in both of its quarter-turn forms (sizes swapped, yaw a quarter
  turn apart) is one box, in the form nearest the track's axis; plain yaws average with period pi.
- label_instances (host/pipeline/instance_labels.cpp): detections by descending score take the untaken oracle box
  of most 2D IoU, at least 0.5; the oracle's instance 0 (a spurious box) is never taken.
- detected_scene + sequence_problems: a detection's target is the track of its instance from the earlier frames,
  or -1 for an instance not seen yet.
"""
import json
import math
import os
import tempfile

import numpy as np

import associator_data as D
import checks


def obs(dims, yaw, t=(0.0, 0.0, 0.0)):
    return {"dims": np.array(dims), "yaw_wo": yaw, "t_wo": np.array(t)}


def same_angle(a, b, period=math.pi):
    return abs(math.remainder(a - b, period)) < 1e-9


def same_box(dims, yaw, expected_dims, expected_yaw):
    """The same box in either quarter-turn form."""
    swapped = np.asarray(expected_dims)[[1, 0, 2]]
    return ((np.allclose(dims, expected_dims) and same_angle(yaw, expected_yaw)) or
            (np.allclose(dims, swapped) and same_angle(yaw, expected_yaw + math.pi / 2)))


def check_estimate(failures):
    t, dims, yaw = D.estimate([obs([2, 1, 0.5], 0.3, (1, 0, 0)), obs([1, 2, 0.5], 0.3 + math.pi / 2, (3, 2, 0))])
    if not (same_box(dims, yaw, [2, 1, 0.5], 0.3) and np.allclose(t, [2, 1, 0])):
        failures.append(f"estimate of both forms: dims {dims}, yaw {yaw}, t {t}; expected [2 1 0.5] at 0.3 (or its "
                        "other form), [2 1 0]")
    # Forms of two different boxes: 2 x 1 at 1.0 and 3 x 1 at 1.0 + pi/2 (= 1 x 3 at 1.0) -> 1.5 x 2 at 1.0.
    _, dims, yaw = D.estimate([obs([2, 1, 1], 1.0), obs([3, 1, 1], 1.0 + math.pi / 2)])
    if not same_box(dims, yaw, [1.5, 2, 1], 1.0):
        failures.append(f"estimate of two boxes' forms: dims {dims}, yaw {yaw}; expected [1.5 2 1] at 1.0 (or its "
                        "other form)")
    # Within one form the yaws' circular mean with period pi: 0.1 and 0.3 -> 0.2; pi - 0.1 and 0.14 (across pi) -> 0.02.
    for yaws, expected in (([0.1, 0.3], 0.2), ([math.pi - 0.1, 0.14], 0.02)):
        _, _, yaw = D.estimate([obs([1, 1, 1], y) for y in yaws])
        if not same_angle(yaw, expected):
            failures.append(f"estimate of yaws {yaws}: {yaw}, expected {expected} modulo pi")


def check_labels(failures):
    truth = [{"box": [0, 0, 10, 10], "instance": 3}, {"box": [0, 2, 10, 12], "instance": 5},
             {"box": [100, 100, 120, 120], "instance": 0}]
    dets = [{"box": [0, 1, 10, 11], "score": 0.9},    # IoU 9/11 with 3 and with 5
            {"box": [0, 0, 10, 10], "score": 0.95},   # IoU 1 with 3: first by score, takes 3
            {"box": [100, 100, 120, 120], "score": 0.99},  # only the spurious box: none
            {"box": [0, 0, 10, 4], "score": 0.5}]     # IoU 0.4 with 3 (taken anyway), 2/12 with 5: none
    got = D.label_instances(dets, truth)
    if got != [5, 3, -1, -1]:
        failures.append(f"label_instances: {got}, expected [5, 3, -1, -1]")


def check_problems(failures):
    """Three frames from one fixed camera: instance 3 in every frame, instance 5 from the second, a detection of
    nothing in the third."""
    with tempfile.TemporaryDirectory() as work:
        run, seq = os.path.join(work, "run"), os.path.join(work, "seq")
        for d in (run, os.path.join(seq, "pose"), os.path.join(seq, "intrinsic")):
            os.makedirs(d)
        np.savetxt(os.path.join(seq, "intrinsic", "intrinsic_color.txt"),
                   np.array([[100, 0, 80, 0], [0, 100, 60, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]))
        a, b, c = [10, 10, 40, 40], [60, 20, 90, 50], [120, 80, 150, 110]
        seen = [[(a, 3)], [(a, 3), (b, 5)], [(b, 5), (c, None), (a, 3)]]
        frames, oracle = [], []
        for f, objects in enumerate(seen):
            np.savetxt(os.path.join(seq, "pose", f"{f}.txt"), np.eye(4))
            frames.append({"frame": f, "detections": [
                {"box": box, "class_id": 1, "score": 0.9, "center": [0, 0, 2], "size": [1, 1, 1], "yaw": 0.0}
                for box, _ in objects]})
            oracle.append({"frame": f, "detections": [{"box": box, "instance": i} for box, i in objects if i]})
        for name, fr in (("detections.json", frames), ("oracle.json", oracle)):
            with open(os.path.join(run, name), "w") as f:
                json.dump({"width": 160, "height": 120, "frames": fr}, f)
        problems = D.sequence_problems(D.detected_scene(run, seq), np.random.default_rng(0))
        young = D.sequence_problems(D.detected_scene(run, seq), np.random.default_rng(0), young=1.0)
        scene = D.detected_scene(run, seq)
        zero = [D.sequence_problems(scene, np.random.default_rng(s), from_zero=1.0) for s in range(5)]
        split = D.sequence_problems(scene, np.random.default_rng(0), split=1.0)
        hidden = [D.sequence_problems(scene, np.random.default_rng(s), hide=0.5) for s in range(20)]
    # Frame 1: tracks [3]; frame 2: tracks [3, 5], and the spurious detection of frame 2 has no track.
    targets = [p[2].tolist() for p in problems]
    # Every track young: at frame 2 instance 3's track keeps its latest 1 or 2 of 2 observations, so its frame ids
    # are the full track's last one or both (the frame ids are drawn first, alike in both); targets unchanged.
    full3 = [float(r[0]) for r in problems[1][0][0].numpy() if r[0] != D.PAD]
    young3 = [float(r[0]) for r in young[1][0][0].numpy() if r[0] != D.PAD]
    # Frames 0 and 1 as ids offset + stride * f, stride 1..10.
    if len(full3) != 2 or not 1 <= full3[1] - full3[0] <= 10:
        failures.append(f"problems: instance 3's frame ids at frame 2 {full3}; expected two, 1..10 apart")
    if [p[2].tolist() for p in young] != [[0, -1], [1, -1, 0]] or young3 not in (full3[-1:], full3):
        failures.append(f"young problems: targets {[p[2].tolist() for p in young]}, instance 3's frames at frame 2 "
                        f"{young3}; expected the last one or both of {full3}")
    # Tracks hidden at random: a problem keeps one or both of frame 2's tracks, and a hidden track's detection is new.
    # Which of instance 3 (its rows: frames 0 and 1) and 5 (frame 1 only) stayed shows in the rows' lengths.
    outcomes = set()
    for h in hidden:
        rows = [[float(v) for v in t[:, 0] if v != D.PAD] for t in h[1][0]]
        keep3 = any(len(r) == 2 for r in rows)
        keep5 = any(len(r) == 1 for r in rows)
        want = [rows.index(next(r for r in rows if len(r) == 1)) if keep5 else -1, -1,
                rows.index(next(r for r in rows if len(r) == 2)) if keep3 else -1]
        outcomes.add((keep3, keep5))
        if h[1][2].tolist() != want or not (keep3 or keep5) or h[0][2].tolist() != [0, -1]:
            failures.append(f"hidden tracks: frame 2 targets {h[1][2].tolist()} with rows of {[len(r) for r in rows]} "
                            f"observations, expected {want}; frame 1 {h[0][2].tolist()}, expected [0, -1]")
    if outcomes != {(True, True), (True, False), (False, True)}:
        failures.append(f"hidden tracks: (instance 3 kept, instance 5 kept) over 20 seeds {sorted(outcomes)}; expected "
                        "every outcome but both hidden")
    # Every track of two or more observations split: at frame 2, instance 3's (frames 0, 1) gets a third row holding
    # its frame 1 only; instance 5's (frame 1) has one observation and is not split. Targets unchanged.
    split_rows = [[float(v) for v in t[:, 0] if v != D.PAD] for t in split[1][0]] if len(split) == 2 else []
    if ([p[2].tolist() for p in split] != [[0, -1], [1, -1, 0]] or len(split_rows) != 3
            or split_rows[:2] != [[float(v) for v in t[:, 0] if v != D.PAD] for t in problems[1][0]]
            or split_rows[2] != split_rows[0][-1:]):
        failures.append(f"split problems: targets {[p[2].tolist() for p in split]}, frame 2's rows' frame ids "
                        f"{split_rows}; expected [[0, -1], [1, -1, 0]] and instance 3's last frame as a third row")
    # Frame ids from 0: instance 3's rows at frame 2 are frames 0 and `stride`, the detections' frame 2 * stride.
    for z in zero:
        ids = [float(v) for v in z[1][0][0][:, 0] if v != D.PAD]
        det_id = float(z[1][1][0, 0])
        if len(ids) != 2 or ids[0] != 0 or not 1 <= ids[1] <= 10 or det_id != 2 * ids[1]:
            failures.append(f"frame ids from zero: instance 3's rows {ids} and the detections' {det_id} at frame 2; "
                            "expected 0, s and 2 s with s in 1..10")
    shapes = [(p[0].shape[0], p[1].shape[0]) for p in problems]
    if targets != [[0, -1], [1, -1, 0]] or shapes != [(1, 2), (2, 3)]:
        failures.append(f"problems: targets {targets}, (tracks, detections) {shapes}; expected [[0, -1], [1, -1, 0]]"
                        " and [(1, 2), (2, 3)]")


if __name__ == "__main__":
    checks.run("associator_data", check_estimate, check_labels, check_problems)

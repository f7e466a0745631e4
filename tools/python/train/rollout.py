"""odam's GNN association rolled out in PyTorch over the bundled detector's detections of one sequence, and training
problems from the states it leaves (as DAgger does: the tracks the associator itself makes, labelled by the ground
truth). Tracked by their instances (associator_data.sequence_problems), a problem never shows what odam's tracker
leaves: an object in a long track and a few short ones, tracks that hold detections of two objects, spurious
tracks, frame ids from 0 (docs/training.md, "Rollouts").

roll_out is the association of host/mapping/tracker.cpp under the released rule (odam_associator.decide_released):
the first frame with detections starts a track per detection, later frames attach at p >= 0.8 or start a track at
dustbin p >= 0.8 or drop the detection, at most the 30 highest-scoring detections a frame, each track re-expressed
from its mean (associator_data.reexpress).
"""
import collections
import os
import sys

import numpy as np
import torch

import associator_data as D
import labels as L

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
# MAX_DETECTIONS: the associator's columns, which are also the tracker's per-frame limit
# (host/mapping/decide.h kMaxDetections).
from odam_associator import MAX_DETECTIONS, decide_released, window_tracks  # noqa: E402


def kept_detections(dets):
    """Indices of the detections the tracker reads, highest score first (host/mapping/decide.cpp top_detections)."""
    return sorted(range(len(dets)), key=lambda i: -dets[i]["score"])[:MAX_DETECTIONS]


def roll_out(scene, model, frame_offset=0):
    """For each frame of the scene, each detection's track (an index in order of creation), or None where it was
    dropped (by the rule or the limit). Frame ids are the sequence's own plus frame_offset."""
    k, width, height = scene["k"], scene["width"], scene["height"]
    tracks, out = [], []
    for f, t_wc, dets in scene["frames"]:
        assigned = [None] * len(dets)
        kept = kept_detections(dets)
        if kept:
            frame = f + frame_offset
            decisions = [-1] * len(kept)
            if tracks:
                window = window_tracks([D.reexpress(t, t_wc, k, width, height) for t in tracks])
                rows = torch.from_numpy(np.stack([D.detection_row(dets[i], frame, width, height) for i in kept]))
                with torch.no_grad():
                    decisions = decide_released(model(window, rows))
            azimuth = L.camera_azimuth(t_wc)
            for i, t in zip(kept, decisions):
                if t is None:
                    continue
                if t == -1:
                    tracks.append([])
                    t = len(tracks) - 1
                tracks[t].append(D.world_observation(dets[i], frame, t_wc, azimuth))
                assigned[i] = t
        out.append(assigned)
    return out


def object_track(owners, instance):
    """The track a detection of `instance` belongs to: of the tracks most of whose detections are that instance, the
    one with the most of them; -1 when there is none or the detection is of no object."""
    best, pick = 0, -1
    if instance < 0:
        return -1
    for t, counts in enumerate(owners):
        if counts and counts.most_common(1)[0][0] == instance and counts[instance] > best:
            best, pick = counts[instance], t
    return pick


def states(scene, assigned, frame_offset=0):
    """Yields, for each frame with detections and tracks before it, (frame id, T_wc, the frame's detections, their
    tracks from roll_out, the indices of the kept ones, the tracks' world observations, each track's instance
    counts), the tracks as they stood before the frame; frame_offset as roll_out had it."""
    tracks, owners = [], []
    for (f, t_wc, dets), frame_assigned in zip(scene["frames"], assigned):
        frame, kept = f + frame_offset, kept_detections(dets)
        if tracks and kept:
            yield frame, t_wc, dets, frame_assigned, kept, tracks, owners
        azimuth = L.camera_azimuth(t_wc)
        for i in kept:  # in roll_out's order, so that new tracks come in order of creation
            t = frame_assigned[i]
            if t is None:
                continue
            if t == len(tracks):
                tracks.append([])
                owners.append(collections.Counter())
            tracks[t].append(D.world_observation(dets[i], frame, t_wc, azimuth))
            owners[t][dets[i]["instance"]] += 1


def restarts(scene, assigned, frame_offset=0):
    """Detections that started a track while a track of their object existed (object_track): the switches to a new
    track that tools/python/switch_causes.py counts in odam's own run."""
    count = 0
    for _, _, dets, frame_assigned, kept, tracks, owners in states(scene, assigned, frame_offset):
        count += sum(1 for i in kept if frame_assigned[i] is not None and frame_assigned[i] >= len(tracks)
                     and object_track(owners, dets[i]["instance"]) >= 0)
    return count


def rollout_problems(scene, assigned, rng, count=0):
    """Problems (tracks [m, WINDOW, 79], detections [n, 79], target [n]) at the rollout's states: every state, or
    `count` of them drawn at random. A detection's target is its object's main track (object_track), or -1."""
    k, width, height = scene["k"], scene["width"], scene["height"]
    total = sum(1 for _ in states(scene, assigned))
    chosen = range(total) if not count or count >= total else rng.choice(total, count, replace=False)
    chosen = set(int(c) for c in chosen)
    problems = []
    for s, (frame, t_wc, dets, _, kept, tracks, owners) in enumerate(states(scene, assigned)):
        if s not in chosen:
            continue
        window = window_tracks([D.reexpress(obs, t_wc, k, width, height) for obs in tracks])
        det_rows = np.stack([D.detection_row(dets[i], frame, width, height) for i in kept])
        target = [object_track(owners, dets[i]["instance"]) for i in kept]
        problems.append((window, torch.from_numpy(det_rows), torch.tensor(target)))
    return problems


def _roll_out_one(args):
    scene, weights, config = args
    from odam_associator import load_trained
    torch.set_num_threads(1)
    return roll_out(scene, load_trained(weights, config))


def roll_out_all(scenes, weights, config, jobs=2):
    """roll_out of every scene with the associator of weights/config, in `jobs` processes of one thread."""
    import multiprocessing
    work = [(scene, weights, config) for scene in scenes]
    if jobs <= 1:
        return [_roll_out_one(w) for w in work]
    with multiprocessing.get_context("spawn").Pool(jobs) as pool:
        return pool.map(_roll_out_one, work, chunksize=1)

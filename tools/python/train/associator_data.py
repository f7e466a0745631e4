"""Training problems for the associator, from sequences with ground-truth instance ids.

The detections come from one of two sources. A simulated detector turns every labelled frame's visible objects
(labels.frame_labels) into noisy detections (box pixels, depth, size, yaw in 6-degree bins modulo pi, class flips,
drops, spurious ones). Or the bundled detector's own detections, as `odam run` wrote them, each given its
ground-truth instance from `odam oracle --amodal` (detected_scene): its real errors, misses and duplicates. Tracks are built by ground-truth id from the earlier frames' detections in the world frame; at a frame the
tracks are re-expressed in the current camera (a mirror of host/mapping/tracks.cpp: the last 100 observations,
t_co and yaw_co in the current camera, every row's box replaced by the projected epsilon = 0.9 super-quadric of the
track's estimate) and the ground truth is which track each detection belongs to, or none.
"""
import json
import math
import os
import sys

import numpy as np
import torch

import labels as L

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from odam_associator import OBS_DIM, PAD, WINDOW, window_tracks  # noqa: E402

EPSILON, ETA_STEPS, OMEGA_STEPS, MIN_DEPTH = 0.9, 24, 48, 1e-3


def scene_labels(seq, box_mode="amodal"):
    """{"k": 3x3, "width", "height", "frames": [(frame id, T_wc, [objects])]} for one sequence; box_mode as in
    labels.frame_labels (the detector's: the bundled one learns amodal boxes)."""
    from PIL import Image
    objects = L.load_objects(seq)
    k = L.read_matrix(os.path.join(seq, "intrinsic", "intrinsic_color.txt"))
    ids = L.frame_ids(seq)
    w, h = Image.open(os.path.join(seq, "color", f"{ids[0]}.jpg")).size
    frames = []
    for f in ids:
        objs, t_wc = L.frame_labels(seq, f, objects, k, "camera", box_mode)
        frames.append((f, t_wc, objs))
    return {"k": k[:3, :3], "width": w, "height": h, "frames": frames}


def signed_pow(x, e):
    return np.sign(x) * np.abs(x) ** e


def estimate(obs):
    """Mean t_wo, mean dims, circular mean of yaw with period pi, after each observation is put in the quarter-turn
    form nearest the track's axis (the circular mean of 4 yaw; a quarter turn swaps the horizontal sizes), as
    host/mapping/tracks.cpp estimate does."""
    yaws = np.array([o["yaw_wo"] for o in obs], dtype=np.float64)
    dims = np.array([o["dims"] for o in obs], dtype=np.float64)
    axis = math.atan2(np.sin(4 * yaws).sum(), np.cos(4 * yaws).sum()) / 4
    off = np.remainder(yaws - axis + math.pi / 2, math.pi) - math.pi / 2  # std::remainder's range (ties aside)
    turn = np.abs(off) > math.pi / 4
    dims[turn] = dims[turn][:, [1, 0, 2]]
    yaws = np.where(turn, yaws - np.copysign(math.pi / 2, off), yaws)
    t = np.mean([o["t_wo"] for o in obs], axis=0)
    return t, dims.mean(axis=0), math.atan2(np.sin(2 * yaws).sum(), np.cos(2 * yaws).sum()) / 2


def project_estimate(t_wo, dims, yaw_wo, t_wc, k):
    """Pixel box (x1, y1, x2, y2) of the sampled epsilon = 0.9 super-quadric, or all -1 when nothing is in front."""
    eta = -math.pi / 2 + math.pi * np.arange(ETA_STEPS) / (ETA_STEPS - 1)
    omega = -math.pi + 2 * math.pi * np.arange(OMEGA_STEPS) / OMEGA_STEPS
    ce, se = signed_pow(np.cos(eta), EPSILON)[:, None], signed_pow(np.sin(eta), EPSILON)[:, None]
    half = np.asarray(dims) / 2
    p_o = np.stack([half[0] * ce * signed_pow(np.cos(omega), EPSILON)[None],
                    half[1] * ce * signed_pow(np.sin(omega), EPSILON)[None],
                    np.broadcast_to(half[2] * se, (ETA_STEPS, OMEGA_STEPS))], -1).reshape(-1, 3)
    c, s = math.cos(yaw_wo), math.sin(yaw_wo)
    r_wo = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    r_cw = t_wc[:3, :3].T
    p_c = p_o @ (r_cw @ r_wo).T + r_cw @ (np.asarray(t_wo) - t_wc[:3, 3])
    p_c = p_c[p_c[:, 2] >= MIN_DEPTH]
    if len(p_c) == 0:
        return np.full(4, -1.0)
    uv = (p_c / p_c[:, 2:]) @ k.T
    return np.array([uv[:, 0].min(), uv[:, 1].min(), uv[:, 0].max(), uv[:, 1].max()])


def reexpress(obs, t_wc, k, width, height):
    """A track's last WINDOW observations as 79-value rows in the current camera (host/mapping/tracks.cpp)."""
    box = project_estimate(*estimate(obs), t_wc, k)
    box = np.clip(box / np.array([width, height, width, height]), -1, 2)
    azimuth = L.camera_azimuth(t_wc)
    rows = np.full((min(len(obs), WINDOW), OBS_DIM), PAD, dtype=np.float32)
    for r, o in enumerate(obs[-WINDOW:]):
        t_co = t_wc[:3, :3].T @ (o["t_wo"] - t_wc[:3, 3])
        yaw_co = o["yaw_wo"] - azimuth
        rows[r, :15] = [o["frame"], o["class_id"], *box, *o["dims"], *t_co, math.sin(yaw_co), math.cos(yaw_co),
                        o["score"]]
    return rows


def detection_row(d, frame, width, height):
    box = np.asarray(d["box_px"]) / np.array([width, height, width, height])
    row = np.full(OBS_DIM, PAD, dtype=np.float32)
    row[:15] = [frame, d["class_id"], *box, *d["dims"], *d["t_co"], math.sin(d["yaw"]), math.cos(d["yaw"]),
                d["score"]]
    return row


def simulate_detections(objs, k, width, height, rng):
    """Noisy detections of one frame's labelled objects ("instance" -1 for spurious ones)."""
    out = []
    for o in objs:
        if rng.random() < 0.1:
            continue
        cx, cy, w, h = np.asarray(o["box"]) * np.array([width, height, width, height])
        w, h = w * math.exp(rng.normal(0, 0.08)), h * math.exp(rng.normal(0, 0.08))
        cx, cy = cx + rng.normal(0, 0.04 * w + 1), cy + rng.normal(0, 0.04 * h + 1)
        t_co = np.asarray(o["t_co"]) * math.exp(rng.normal(0, 0.08)) + rng.normal(0, 0.04, 3)
        yaw = o["yaw_co"] + rng.normal(0, math.radians(8)) if rng.random() < 0.7 else rng.uniform(0, math.pi)
        yaw = round((yaw % math.pi) / (math.pi / 30)) % 30 * (math.pi / 30)  # the detector's bins
        cls = o["class_id"] if rng.random() > 0.05 else int(rng.integers(8))
        out.append({"instance": o["instance"], "class_id": cls,
                    "box_px": [cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2],
                    "t_co": t_co, "dims": np.asarray(o["size"]) * np.exp(rng.normal(0, 0.1, 3)), "yaw": yaw,
                    "score": rng.uniform(0.6, 1.0)})
    for _ in range(rng.poisson(0.3)):
        w, h = rng.uniform(15, 0.5 * width), rng.uniform(15, 0.5 * height)
        cx, cy = rng.uniform(0, width), rng.uniform(0, height)
        depth = rng.uniform(1, 5)
        t_co = np.linalg.inv(k) @ np.array([cx, cy, 1.0]) * depth
        out.append({"instance": -1, "class_id": int(rng.integers(8)), "box_px": [cx - w / 2, cy - h / 2, cx + w / 2,
                                                                                 cy + h / 2],
                    "t_co": t_co, "dims": rng.uniform(0.3, 1.5, 3), "yaw": int(rng.integers(30)) * math.pi / 30,
                    "score": rng.uniform(0.6, 0.9)})
    return out


def label_instances(dets, truth, min_iou=0.5):
    """Each detection's ground-truth instance, or -1, as host/pipeline/instance_labels.cpp gives them: by
    descending score, the oracle box not yet taken with the most 2D IoU, when that is at least min_iou."""
    out = [-1] * len(dets)
    taken = [False] * len(truth)
    for d in sorted(range(len(dets)), key=lambda i: -dets[i]["score"]):
        best, pick = min_iou, -1
        for t, o in enumerate(truth):
            if taken[t] or o.get("instance", 0) <= 0:  # the oracle's instance 0: none
                continue
            iou = L.iou_2d(dets[d]["box"], o["box"])
            if iou >= best:
                best, pick = iou, t
        if pick >= 0:
            taken[pick] = True
            out[d] = int(truth[pick]["instance"])
    return out


def detected_scene(run_dir, seq):
    """A sequence as the bundled detector saw it: RUN_DIR/detections.json (odam run) with each detection's instance
    from RUN_DIR/oracle.json (odam oracle --amodal), the poses and intrinsics from SEQ. Frames as scene_labels gives
    them, but their objects are the detections themselves ("detected": sequence_problems uses them as they are)."""
    with open(os.path.join(run_dir, "detections.json")) as f:
        detected = json.load(f)
    with open(os.path.join(run_dir, "oracle.json")) as f:
        truth = {fr["frame"]: fr["detections"] for fr in json.load(f)["frames"]}
    k = L.read_matrix(os.path.join(seq, "intrinsic", "intrinsic_color.txt"))
    frames = []
    for fr in detected["frames"]:
        f = int(fr["frame"])
        t_wc = L.read_matrix(os.path.join(seq, "pose", f"{f}.txt"))
        instances = label_instances(fr["detections"], truth.get(f, []))
        dets = [{"instance": i, "class_id": int(d["class_id"]), "box_px": d["box"], "t_co": np.asarray(d["center"]),
                 "dims": np.asarray(d["size"]), "yaw": float(d["yaw"]), "score": float(d["score"])}
                for d, i in zip(fr["detections"], instances)]
        frames.append((f, t_wc, dets))
    return {"k": k[:3, :3], "width": detected["width"], "height": detected["height"], "frames": frames,
            "detected": True}


def list_scene(fields, detected):
    """One line of a sequence list, split: detected_scene(RUN_DIR, SEQ_DIR) for a list of the detector's passes,
    else scene_labels(SEQ_DIR)."""
    return detected_scene(*fields) if detected else scene_labels(fields[0])


YOUNG_MAX = 5  # a young track keeps 1..YOUNG_MAX of its latest observations


def sequence_problems(scene, rng, young=0.0, hide=0.0, split=0.0, from_zero=0.0):
    """Every frame (after the first with detections) of one pass over the scene, simulated or, for a detected_scene,
    the detector's: (tracks [m, W, 79], detections [n, 79], target [n] = matching track index or -1).

    young: the chance that a track is shown, in one problem, as if it had started only 1..YOUNG_MAX observations ago
    (its latest ones; its estimate and projected box from those alone). Tracked by their instances, a problem has few
    young tracks, but in odam a detection that starts a track by mistake leaves a one-observation track that the next
    frame must match, and an associator that sees young tracks as new starts another one every frame.

    hide: the chance that a track is left out of one problem (one track always stays), so that its object's detections
    are new (target -1) there. Tracked by their instances, a real object is new only in its first frame, so the new
    track is mostly learned from false detections; an associator trained with young tracks then gives a new object of
    a class to any track of that class nearby (run 11, docs/training.md).

    split: the chance that a track of two or more observations also appears a second time, as a track of only its latest
    1 or 2 (fewer than it has), after the others; its detections' target stays the full track. odam's tracker leaves
    such young tracks of an object beside its older one (tools/python/switch_causes.py), which one track per instance
    never shows.

    from_zero: the chance that the frame ids start at 0, as odam run numbers a sequence's frames, instead of at a random
    offset below 2000. The frame id is one of the 79 values, and an associator that never saw ids near 0 starts a new
    track for nearly every detection in the first frames of a sequence (docs/training.md, "Frame ids")."""
    k, width, height = scene["k"], scene["width"], scene["height"]
    frame_offset, stride = int(rng.integers(0, 2000)), int(rng.integers(1, 11))  # frame ids as real sequences have
    if from_zero and rng.random() < from_zero:
        frame_offset = 0
    tracks = {}  # key: instance, or ("spurious", n) for a spurious detection's own track
    problems = []
    for f, t_wc, objs in scene["frames"]:
        frame = frame_offset + stride * f
        dets = objs if scene.get("detected") else simulate_detections(objs, k, width, height, rng)
        if tracks and dets:
            keys = list(tracks)
            if hide:
                shown = [key for key in keys if rng.random() >= hide]
                keys = shown or [keys[int(rng.integers(len(keys)))]]
            rows = [reexpress(tracks[key][-int(rng.integers(1, YOUNG_MAX + 1)):] if young and rng.random() < young
                              else tracks[key], t_wc, k, width, height) for key in keys]
            if split:
                rows += [reexpress(tracks[key][-int(rng.integers(1, min(2, len(tracks[key]) - 1) + 1)):], t_wc, k,
                                   width, height) for key in keys if len(tracks[key]) >= 2 and rng.random() < split]
            det_rows = np.stack([detection_row(d, frame, width, height) for d in dets])
            target = [keys.index(d["instance"]) if d["instance"] in keys else -1 for d in dets]
            problems.append((window_tracks(rows), torch.from_numpy(det_rows), torch.tensor(target)))
        azimuth = L.camera_azimuth(t_wc)
        for j, d in enumerate(dets):
            if d["instance"] >= 0:
                key = d["instance"]
            elif rng.random() < 0.5:  # half the spurious detections start a track of their own
                key = ("spurious", f, j)
            else:
                continue
            tracks.setdefault(key, []).append(world_observation(d, frame, t_wc, azimuth))
    return problems


def world_observation(d, frame, t_wc, azimuth):
    """A detection as a track keeps it: in the world frame (host/mapping/tracks.cpp, to_world); azimuth is
    labels.camera_azimuth(t_wc)."""
    return {"frame": frame, "class_id": d["class_id"], "score": d["score"], "dims": np.asarray(d["dims"]),
            "t_wo": t_wc[:3, :3] @ np.asarray(d["t_co"]) + t_wc[:3, 3], "yaw_wo": d["yaw"] + azimuth}

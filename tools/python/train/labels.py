"""Per-frame detector labels from a sequence in odam's layout (docs/files.md): gt/objects.json (amodal world
boxes), gt/instances/<i>.png (16-bit instance ids) and pose/<i>.txt (camera-to-world).

The conventions are host/mapping/tracks.h's: t_co = R_wc^T (t_wo - t_wc), depth = t_co.z, yaw_co = yaw_wo -
camera_azimuth(T_wc), the 30 angle bins cover yaw modulo pi (bin k means k * 6 degrees). The 2D box is the modal
box of the instance mask; the offset is the projected 3D centre minus the box centre, both normalised by W, H.
"""
import json
import math
import os

import numpy as np
from PIL import Image

ANGLE_BINS = 30
MIN_PIXELS = 60     # smaller visible parts are not labelled (and not scored)
MIN_DEPTH = 0.2


def camera_azimuth(t_wc):
    """World yaw of the camera's right axis (host/mapping/tracks.cpp camera_azimuth)."""
    right = t_wc[:3, 0]
    if math.hypot(right[0], right[1]) > 1e-9:
        return math.atan2(right[1], right[0])
    fwd = t_wc[:3, 2]
    return math.atan2(fwd[1], fwd[0]) - math.pi / 2


def ray_angle(t_co):
    """Angle of the viewing ray to a camera-frame point, measured like yaw_co (from the right axis towards forward).

    Shared with the C++ post-processing (host/detector/postprocess.cpp), which takes it from the detection's centre."""
    return math.atan2(t_co[2], t_co[0])


def allocentric(yaw_co, t_co):
    """Yaw relative to the viewing ray: equal to yaw_co for an object straight ahead."""
    return yaw_co - ray_angle(t_co) + math.pi / 2


def yaw_bin(yaw):
    """The bin whose angle k * pi / 30 is nearest to yaw modulo pi."""
    return int(round((yaw % math.pi) / (math.pi / ANGLE_BINS))) % ANGLE_BINS


def read_matrix(path):
    m = np.loadtxt(path, dtype=np.float64)
    if m.shape != (4, 4) or not np.all(np.isfinite(m)):
        raise ValueError(f"{path}: expected a finite 4x4 matrix")
    return m


def frame_ids(seq):
    return sorted(int(os.path.splitext(f)[0]) for f in os.listdir(os.path.join(seq, "color")))


def load_objects(seq):
    with open(os.path.join(seq, "gt", "objects.json")) as f:
        objects = json.load(f)["objects"]
    return {int(o["instance"]): o for o in objects if "instance" in o}


def frame_labels(seq, frame, objects, k, yaw_mode):
    """The labelled objects visible in one frame: a list of dicts (instance, class_id, box_cxcywh, offset, depth,
    size, yaw_co, yaw_bin, t_co), plus the frame's T_wc."""
    t_wc = read_matrix(os.path.join(seq, "pose", f"{frame}.txt"))
    inst = np.array(Image.open(os.path.join(seq, "gt", "instances", f"{frame}.png")))
    h, w = inst.shape
    azimuth = camera_azimuth(t_wc)
    out = []
    for i in np.unique(inst):
        o = objects.get(int(i))
        if i == 0 or o is None or "class_id" not in o or int(o["class_id"]) >= 8:
            continue
        ys, xs = np.nonzero(inst == i)
        if len(xs) < MIN_PIXELS:
            continue
        t_co = t_wc[:3, :3].T @ (np.asarray(o["center"], dtype=np.float64) - t_wc[:3, 3])
        if t_co[2] < MIN_DEPTH:
            continue
        x1, x2, y1, y2 = xs.min(), xs.max() + 1.0, ys.min(), ys.max() + 1.0
        box = [(x1 + x2) / 2 / w, (y1 + y2) / 2 / h, (x2 - x1) / w, (y2 - y1) / h]
        uvw = k[:3, :3] @ t_co
        offset = [uvw[0] / uvw[2] / w - box[0], uvw[1] / uvw[2] / h - box[1]]
        yaw_co = float(o["yaw"]) - azimuth
        yaw_target = allocentric(yaw_co, t_co) if yaw_mode == "allocentric" else yaw_co
        out.append({"instance": int(i), "class_id": int(o["class_id"]), "box": box, "offset": offset,
                    "depth": float(t_co[2]), "size": [float(v) for v in o["size"]], "yaw_co": yaw_co,
                    "yaw_bin": yaw_bin(yaw_target), "t_co": t_co.tolist()})
    return out, t_wc

"""Per-frame detector labels from a sequence in odam's layout (docs/files.md): gt/objects.json (amodal world
boxes), gt/instances/<i>.png (16-bit instance ids) and pose/<i>.txt (camera-to-world).

The conventions are the released code's (host/mapping/tracks.h): t_co = R_wc^T (t_wo - t_wc), depth = t_co.z,
yaw_co = yaw_wo - camera_azimuth(T_wc) with the azimuth of the camera's forward axis, the 30 angle bins cover yaw modulo pi (bin k means k * 6 degrees). The 2D box is the modal
box of the instance mask or, with box_mode "amodal", the projection of the ground-truth 3D box clipped to the image
(a mirror of host/oracle/amodal_box.cpp); the offset is the projected 3D centre minus the box centre, both normalised by
W, H.
"""
import json
import math
import os

import numpy as np
from PIL import Image

ANGLE_BINS = 30
MIN_PIXELS = 60     # smaller visible parts are not labelled (and not scored)
MIN_DEPTH = 0.2
NEAR_PLANE = 0.05   # host/oracle/amodal_box.h kAmodalNearPlane


def camera_azimuth(t_wc):
    """World heading of the camera's forward (optical) axis, the released get_cam_azi (host/mapping/tracks.h)."""
    return math.atan2(t_wc[1, 2], t_wc[0, 2])


def ray_angle(t_co):
    """Angle of the viewing ray to a camera-frame point, measured like yaw_co (from forward towards left, -x).

    The C++ post-processing (host/detector/postprocess.cpp) turns it back from the detection's centre."""
    return math.atan2(-t_co[0], t_co[2])


def allocentric(yaw_co, t_co):
    """Yaw relative to the viewing ray: equal to yaw_co for an object straight ahead."""
    return yaw_co - ray_angle(t_co)


def yaw_bin(yaw):
    """The bin whose angle k * pi / 30 is nearest to yaw modulo pi."""
    return int(round((yaw % math.pi) / (math.pi / ANGLE_BINS))) % ANGLE_BINS


def box_corners(o):
    """The 8 world corners of an upright box (gt/objects.json centre, size, yaw), in host/core/box_corners.h's order."""
    c, s = math.cos(float(o["yaw"])), math.sin(float(o["yaw"]))
    sx, sy, sz = (float(v) for v in o["size"])
    out = []
    for i in range(8):
        x, y, z = (0.5 if i & 1 else -0.5) * sx, (0.5 if i & 2 else -0.5) * sy, (0.5 if i & 4 else -0.5) * sz
        out.append(np.asarray(o["center"], dtype=np.float64) + [c * x - s * y, s * x + c * y, z])
    return out


def amodal_box(o, t_wc, k, w, h):
    """[x1, y1, x2, y2] pixels of the projected box, cut at the near plane and clipped to the image, or None."""
    cam = [t_wc[:3, :3].T @ (p - t_wc[:3, 3]) for p in box_corners(o)]
    pts = [p for p in cam if p[2] >= NEAR_PLANE]
    for i in range(8):
        for axis in (1, 2, 4):
            j = i | axis
            if j == i:
                continue
            zi, zj = cam[i][2] - NEAR_PLANE, cam[j][2] - NEAR_PLANE
            if (zi < 0) != (zj < 0):
                pts.append(cam[i] + (cam[j] - cam[i]) * (zi / (zi - zj)))
    if not pts:
        return None
    uv = np.array([(k[:3, :3] @ p)[:2] / (k[:3, :3] @ p)[2] for p in pts])
    x1, y1 = np.clip(uv.min(axis=0), 0, [w, h])
    x2, y2 = np.clip(uv.max(axis=0), 0, [w, h])
    return (x1, x2, y1, y2) if x2 > x1 and y2 > y1 else None


def iou_2d(a, b):
    """2D IoU of two (x1, y1, x2, y2) boxes."""
    w = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    h = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - w * h
    return w * h / union if union > 0 else 0.0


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


def frame_labels(seq, frame, objects, k, yaw_mode, box_mode="modal"):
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
        if box_mode == "amodal":
            amodal = amodal_box(o, t_wc, k, w, h)
            if amodal is None:
                continue
            x1, x2, y1, y2 = amodal
        box = [(x1 + x2) / 2 / w, (y1 + y2) / 2 / h, (x2 - x1) / w, (y2 - y1) / h]
        uvw = k[:3, :3] @ t_co
        offset = [uvw[0] / uvw[2] / w - box[0], uvw[1] / uvw[2] / h - box[1]]
        yaw_co = float(o["yaw"]) - azimuth
        yaw_target = allocentric(yaw_co, t_co) if yaw_mode == "allocentric" else yaw_co
        out.append({"instance": int(i), "class_id": int(o["class_id"]), "box": box, "offset": offset,
                    "depth": float(t_co[2]), "size": [float(v) for v in o["size"]], "yaw_co": yaw_co,
                    "yaw_bin": yaw_bin(yaw_target), "t_co": t_co.tolist()})
    return out, t_wc

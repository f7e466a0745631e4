"""Simple synthetic rooms in odam's sequence layout (docs/files.md), for training the default models.

A stand-in for `odam synth` while that verb is not available: a box room with floor, walls and
ceiling, 4..9 objects of the 8 evaluation classes built from a few cuboid parts each (so that yaw
is visible), and a camera moving on a loop at eye height looking into the room. Rendering is
ray casting in torch (one ray per pixel, slab tests against every part), with Lambertian shading,
a little texture and noise.

  python3 render_rooms.py OUT_DIR --seeds 0:300 [--frames 40] [--width 320 --height 240]

Each seed writes OUT_DIR/scene_<seed>/ with color/, pose/, intrinsic/, gt/objects.json and
gt/instances/. Seeds 1000..1009 are the lead's held-out evaluation scenes: never train on them.
"""
import argparse
import json
import math
import os

import numpy as np
import torch
from PIL import Image

CLASSES = ("display", "table", "bathtub", "trashbin", "sofa", "chair", "cabinet", "bookshelf")
# Full box size ranges [sx (depth, facing axis), sy (width), sz (height)] in metres.
SIZE_RANGES = {
    "display": ((0.15, 0.25), (0.45, 0.75), (0.35, 0.55)),
    "table": ((0.7, 1.1), (1.0, 1.8), (0.7, 0.8)),
    "bathtub": ((0.7, 0.85), (1.4, 1.8), (0.45, 0.6)),
    "trashbin": ((0.25, 0.4), (0.25, 0.4), (0.3, 0.55)),
    "sofa": ((0.8, 1.0), (1.5, 2.2), (0.75, 0.9)),
    "chair": ((0.45, 0.6), (0.45, 0.55), (0.8, 1.0)),
    "cabinet": ((0.4, 0.6), (0.6, 1.2), (0.7, 1.2)),
    "bookshelf": ((0.3, 0.4), (0.7, 1.2), (1.4, 2.0)),
}
# Base colour (RGB 0..1) per class, jittered per object.
BASE_COLOURS = {
    "display": (0.12, 0.12, 0.14), "table": (0.55, 0.38, 0.22), "bathtub": (0.9, 0.9, 0.88),
    "trashbin": (0.3, 0.45, 0.35), "sofa": (0.45, 0.25, 0.3), "chair": (0.35, 0.3, 0.5),
    "cabinet": (0.7, 0.6, 0.45), "bookshelf": (0.45, 0.3, 0.18),
}
AGAINST_WALL = {"sofa", "cabinet", "bookshelf", "bathtub", "display"}


def parts(cls, s, rng):
    """The object's parts as (centre[3], half extents[3], colour scale) in its own frame (x facing, z up,
    origin at the box centre), spanning exactly the box of size s."""
    sx, sy, sz = s
    hx, hy, hz = sx / 2, sy / 2, sz / 2
    out = []

    def box(x0, x1, y0, y1, z0, z1, shade=1.0):
        out.append(((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2, (x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2, shade))

    if cls == "display":  # screen at the back, stem, wide base
        box(-hx, -hx + 0.05, -hy, hy, -hz + 0.4 * sz, hz, 1.0)
        box(-hx + 0.05, -hx + 0.06, -hy + 0.02, hy - 0.02, -hz + 0.42 * sz, hz - 0.02, 0.4)
        box(-hx + 0.01, -hx + 0.05, -0.03, 0.03, -hz + 0.03, -hz + 0.4 * sz, 1.2)
        box(-hx, hx, -0.6 * hy, 0.6 * hy, -hz, -hz + 0.03, 1.2)
    elif cls == "table":
        t = 0.04
        box(-hx, hx, -hy, hy, hz - t, hz, 1.0)
        for a in (-1, 1):
            for b in (-1, 1):
                box(a * hx - (a > 0) * 0.06, a * hx + (a < 0) * 0.06, b * hy - (b > 0) * 0.06, b * hy + (b < 0) * 0.06,
                    -hz, hz - t, 0.7)
    elif cls == "bathtub":
        w = 0.07
        box(-hx, hx, -hy, hy, -hz, -hz + 0.08, 0.9)
        box(-hx, -hx + w, -hy, hy, -hz, hz, 1.0)
        box(hx - w, hx, -hy, hy, -hz, hz, 1.0)
        box(-hx, hx, -hy, -hy + w, -hz, hz, 0.95)
        box(-hx, hx, hy - w, hy, -hz, hz, 0.95)
    elif cls == "trashbin":  # rotationally symmetric enough: no yaw loss for it
        box(-hx, hx, -hy, hy, -hz, hz - 0.03, 1.0)
        box(-hx + 0.02, hx - 0.02, -hy + 0.02, hy - 0.02, hz - 0.03, hz, 0.5)
    elif cls == "sofa":
        arm, back, seat = 0.15, 0.2, 0.45 * sz
        box(-hx, hx, -hy + arm, hy - arm, -hz, -hz + seat, 1.0)
        box(-hx, -hx + back, -hy + arm, hy - arm, -hz + seat, hz, 0.85)
        box(-hx, hx, -hy, -hy + arm, -hz, -hz + 0.7 * sz, 0.75)
        box(-hx, hx, hy - arm, hy, -hz, -hz + 0.7 * sz, 0.75)
    elif cls == "chair":
        seat_z, t, leg = -hz + 0.5 * sz, 0.05, 0.04
        box(-hx, hx, -hy, hy, seat_z - t, seat_z, 1.0)
        box(-hx, -hx + 0.06, -hy, hy, seat_z, hz, 0.85)
        for a in (-1, 1):
            for b in (-1, 1):
                box(a * hx - (a > 0) * leg, a * hx + (a < 0) * leg, b * hy - (b > 0) * leg, b * hy + (b < 0) * leg,
                    -hz, seat_z - t, 0.6)
    elif cls == "cabinet":
        box(-hx, hx - 0.03, -hy, hy, -hz, hz, 1.0)
        box(hx - 0.03, hx, -hy + 0.02, -0.01, -hz + 0.05, hz - 0.03, 1.25)
        box(hx - 0.03, hx, 0.01, hy - 0.02, -hz + 0.05, hz - 0.03, 1.25)
        box(hx - 0.04, hx, -0.06, -0.03, 0.1 * sz, 0.2 * sz, 0.3)
    elif cls == "bookshelf":
        t = 0.03
        box(-hx, -hx + t, -hy, hy, -hz, hz, 0.8)
        box(-hx, hx, -hy, -hy + t, -hz, hz, 1.0)
        box(-hx, hx, hy - t, hy, -hz, hz, 1.0)
        shelves = int(rng.integers(3, 6))
        for k in range(shelves + 1):
            z = -hz + k * (sz - t) / shelves
            box(-hx, hx, -hy + t, hy - t, z, z + t, 1.0)
            if k < shelves:  # a row of books
                box(-hx + t, hx - 0.08, -hy + t + 0.05, hy - t - 0.1 * rng.random() - 0.05, z + t,
                    z + t + 0.6 * (sz - t) / shelves, 0.5 + 0.6 * rng.random())
    return out


def make_scene(rng):
    room = np.array([rng.uniform(4.0, 7.0), rng.uniform(4.0, 7.0), rng.uniform(2.6, 3.0)])
    objects, placed = [], []
    for _ in range(int(rng.integers(5, 11))):
        cls = CLASSES[int(rng.integers(len(CLASSES)))]
        size = np.array([rng.uniform(*r) for r in SIZE_RANGES[cls]])
        radius = 0.5 * math.hypot(size[0], size[1])
        for _attempt in range(30):
            if cls in AGAINST_WALL and rng.random() < 0.8:
                wall = int(rng.integers(4))
                face = (0.0, math.pi / 2, math.pi, -math.pi / 2)[wall]  # facing +x, +y, -x, -y (into the room)
                along = rng.uniform(radius, (room[1] if wall in (0, 2) else room[0]) - radius)
                gap = size[0] / 2 + 0.02
                x, y = {0: (gap, along), 1: (along, gap), 2: (room[0] - gap, along), 3: (along, room[1] - gap)}[wall]
                yaw = face + rng.normal(0, 0.05)
            else:
                x, y = rng.uniform(radius, room[0] - radius), rng.uniform(radius, room[1] - radius)
                yaw = rng.uniform(-math.pi, math.pi)
            r_here = 0.5 * math.hypot(size[0], size[1]) if cls not in AGAINST_WALL else 0.5 * size[1]
            if all(math.hypot(x - px, y - py) > r_here + pr for px, py, pr in placed):
                placed.append((x, y, r_here))
                break
        else:
            continue
        colour = np.clip(np.array(BASE_COLOURS[cls]) * rng.uniform(0.7, 1.3) + rng.normal(0, 0.05, 3), 0.03, 1)
        objects.append({"class": cls, "class_id": CLASSES.index(cls), "instance": len(objects) + 1,
                        "center": [x, y, size[2] / 2], "size": size.tolist(),
                        "yaw": float(math.remainder(yaw, 2 * math.pi)),
                        "parts": parts(cls, size, rng), "colour": colour})
    walls = np.clip(rng.uniform(0.55, 0.95) * np.ones(3) + rng.normal(0, 0.06, 3), 0, 1)
    floor = np.clip(np.array([0.5, 0.42, 0.35]) * rng.uniform(0.6, 1.4) + rng.normal(0, 0.05, 3), 0, 1)
    return {"room": room, "objects": objects, "walls": walls, "floor": floor, "placed": placed}


def look_at(eye, target):
    """Camera-to-world 4x4 (OpenCV axes: x right, y down, z forward), no roll."""
    fwd = target - eye
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    down = np.cross(fwd, right)
    t = np.eye(4)
    t[:3, 0], t[:3, 1], t[:3, 2], t[:3, 3] = right, down, fwd, eye
    return t


def trajectory(scene, frames, rng):
    room = scene["room"]
    c = room[:2] / 2
    ax, ay = rng.uniform(0.15, 0.35) * room[0], rng.uniform(0.15, 0.35) * room[1]
    start, span = rng.uniform(0, 2 * math.pi), rng.uniform(0.6, 1.2) * math.pi * rng.choice([-1, 1])
    height = rng.uniform(1.2, 1.7)
    # The gaze moves between a few objects (or room points) so that most frames see something.
    keys = [np.array(o["center"]) for o in scene["objects"]] or [np.array([c[0], c[1], 0.5])]
    keys = [keys[int(j)] for j in rng.integers(len(keys), size=4)]
    poses = []
    for i in range(frames):
        f = i / max(frames - 1, 1)
        a = start + span * f
        eye = np.array([c[0] + ax * math.cos(a), c[1] + ay * math.sin(a), height + 0.05 * math.sin(3 * a)])
        seg = min(f * (len(keys) - 1), len(keys) - 1 - 1e-9)
        w = seg - int(seg)
        target = (1 - w) * keys[int(seg)] + w * keys[int(seg) + 1] + rng.normal(0, 0.03, 3)
        if np.linalg.norm(target[:2] - eye[:2]) < 0.8:  # too close to look at: look past it
            target[:2] = eye[:2] + 0.8 * (target[:2] - eye[:2] + 1e-6) / (np.linalg.norm(target[:2] - eye[:2]) + 1e-6)
        poses.append(look_at(eye, target))
    return poses


def intrinsics(width, height):
    """ScanNet's colour camera scaled to the image (as odam's default intrinsics)."""
    k = np.eye(4)
    k[0, 0], k[1, 1] = 1170.19 * width / 1296, 1170.19 * height / 968
    k[0, 2], k[1, 2] = 647.75 * width / 1296, 483.75 * height / 968
    return k


def scene_parts(scene):
    """Every part in world coordinates: centre [P,3], half extents [P,3], yaw [P], colour [P,3], instance [P]."""
    c, h, yaw, col, inst = [], [], [], [], []
    for o in scene["objects"]:
        cy, sy = math.cos(o["yaw"]), math.sin(o["yaw"])
        for px, py, pz, hx, hy, hz, shade in o["parts"]:
            c.append([o["center"][0] + cy * px - sy * py, o["center"][1] + sy * px + cy * py, o["center"][2] + pz])
            h.append([hx, hy, hz])
            yaw.append(o["yaw"])
            col.append(np.clip(o["colour"] * shade, 0, 1))
            inst.append(o["instance"])
    t = lambda a, dt=torch.float32: torch.tensor(np.array(a), dtype=dt)  # noqa: E731
    return t(c), t(h), t(yaw), t(col), t(inst, torch.int64)


def render(scene, parts_t, t_wc, k, width, height, rng):
    """RGB uint8 HxWx3 and instance uint16 HxW."""
    pc, ph, pyaw, pcol, pinst = parts_t
    v, u = torch.meshgrid(torch.arange(height, dtype=torch.float32) + 0.5,
                          torch.arange(width, dtype=torch.float32) + 0.5, indexing="ij")
    d_c = torch.stack([(u - k[0, 2]) / k[0, 0], (v - k[1, 2]) / k[1, 1], torch.ones_like(u)], -1).reshape(-1, 3)
    r = torch.tensor(t_wc[:3, :3], dtype=torch.float32)
    o = torch.tensor(t_wc[:3, 3], dtype=torch.float32)
    d = d_c @ r.T  # [N,3], not normalised: t is then the camera-frame depth
    # Room (inside a box): the exit distance, and which wall.
    room = torch.tensor(scene["room"], dtype=torch.float32)
    with np.errstate(divide="ignore"):
        t_hi = torch.where(d > 0, (room - o) / d, -o / d)
    t_hi = torch.where(d.abs() < 1e-9, torch.full_like(t_hi, 1e9), t_hi)
    t_room, axis = t_hi.min(1)
    normal = torch.zeros_like(d)
    normal.scatter_(1, axis[:, None], -torch.sign(d.gather(1, axis[:, None])))
    hit = o + t_room[:, None] * d
    floor = (axis == 2) & (d[:, 2] < 0)
    ceiling = (axis == 2) & (d[:, 2] > 0)
    colour = torch.tensor(scene["walls"], dtype=torch.float32).expand(d.shape[0], 3).clone()
    colour[floor] = torch.tensor(scene["floor"], dtype=torch.float32)
    colour[ceiling] = 0.95
    plank = 0.9 + 0.1 * torch.sin(hit[:, 0] * 12.0 + 3 * torch.sin(hit[:, 1] * 2.0))
    colour[floor] *= plank[floor, None]
    depth = t_room
    inst = torch.zeros(d.shape[0], dtype=torch.int64)
    corners = torch.tensor([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=torch.float32)
    pix = torch.arange(width * height)
    for j in range(len(pc)):
        c, s_ = math.cos(float(pyaw[j])), math.sin(float(pyaw[j]))
        rot = torch.tensor([[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]])  # part -> world
        # Screen-space bounds of the part's corners: only those pixels' rays are tested.
        cam = (pc[j] + (corners * ph[j]) @ rot.T - o) @ r  # camera frame
        if (cam[:, 2] < 0.05).all():
            continue
        if (cam[:, 2] > 0.05).all():
            uv = cam[:, :2] / cam[:, 2:] * torch.tensor([k[0, 0], k[1, 1]]) + torch.tensor([k[0, 2], k[1, 2]])
            x0, y0 = (uv.min(0).values.floor().int() - 1).tolist()
            x1, y1 = (uv.max(0).values.ceil().int() + 1).tolist()
            x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, width), min(y1, height)
            if x0 >= x1 or y0 >= y1:
                continue
            idx = (pix.view(height, width)[y0:y1, x0:x1]).reshape(-1)
        else:
            idx = pix
        o_l = (o - pc[j]) @ rot  # world -> part: rot^T
        d_l = d[idx] @ rot
        safe = torch.where(d_l.abs() < 1e-9, torch.full_like(d_l, 1e-9), d_l)
        t1, t2 = (-ph[j] - o_l) / safe, (ph[j] - o_l) / safe
        t_near, axis_j = torch.minimum(t1, t2).max(1)
        t_far = torch.maximum(t1, t2).min(1).values
        front = (t_far >= t_near) & (t_near > 0.05) & (t_near < depth[idx])
        if not front.any():
            continue
        sel = idx[front]
        depth[sel] = t_near[front]
        inst[sel] = int(pinst[j])
        n_local = torch.zeros(int(front.sum()), 3)
        n_local.scatter_(1, axis_j[front, None], -torch.sign(d_l[front].gather(1, axis_j[front, None])))
        normal[sel] = n_local @ rot.T
        colour[sel] = pcol[j]
    hit = o + depth[:, None] * d
    light = torch.tensor([scene["room"][0] * 0.5, scene["room"][1] * 0.5, scene["room"][2] - 0.1], dtype=torch.float32)
    to_light = light - hit
    dist = to_light.norm(dim=1, keepdim=True)
    lambert = (normal * to_light / dist).sum(1).clamp(min=0)
    sun = (normal * torch.tensor([0.4, 0.3, 0.87])).sum(1).clamp(min=0)
    shade = 0.35 + 0.45 * lambert * (2.5 / (1 + 0.15 * dist[:, 0] ** 2)) + 0.2 * sun
    rgb = (colour * shade[:, None]).reshape(height, width, 3)
    rgb = rgb + torch.tensor(rng.normal(0, 0.015, (height, width, 3)), dtype=torch.float32)
    rgb8 = (rgb.clamp(0, 1) * 255 + 0.5).to(torch.uint8).numpy()
    return rgb8, inst.reshape(height, width).numpy().astype(np.uint16)


def write_scene(out_dir, seed, frames, width, height):
    rng = np.random.default_rng(seed)
    scene = make_scene(rng)
    poses = trajectory(scene, frames, rng)
    k = intrinsics(width, height)
    parts_t = scene_parts(scene)
    for sub in ("color", "pose", "intrinsic", "gt/instances"):
        os.makedirs(os.path.join(out_dir, sub), exist_ok=True)
    np.savetxt(os.path.join(out_dir, "intrinsic", "intrinsic_color.txt"), k, fmt="%.6f")
    for i, t_wc in enumerate(poses):
        rgb, inst = render(scene, parts_t, t_wc, k, width, height, rng)
        Image.fromarray(rgb).save(os.path.join(out_dir, "color", f"{i}.jpg"), quality=90)
        Image.fromarray(inst).save(os.path.join(out_dir, "gt", "instances", f"{i}.png"))
        np.savetxt(os.path.join(out_dir, "pose", f"{i}.txt"), t_wc, fmt="%.9f")
    gt = {"scene": f"rooms_{seed}", "objects": [{k2: o[k2] for k2 in ("class", "class_id", "instance", "center", "size",
                                                                      "yaw")} for o in scene["objects"]]}
    with open(os.path.join(out_dir, "gt", "objects.json"), "w") as f:
        json.dump(gt, f, indent=1)


def seed_range(text):
    lo, hi = (int(v) for v in text.split(":"))
    seeds = list(range(lo, hi))
    if any(1000 <= s <= 1009 for s in seeds):
        raise argparse.ArgumentTypeError("seeds 1000..1009 are held out for evaluation")
    return seeds


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out")
    p.add_argument("--seeds", type=seed_range, required=True, help="LO:HI, HI excluded")
    p.add_argument("--frames", type=int, default=40)
    p.add_argument("--width", type=int, default=320)
    p.add_argument("--height", type=int, default=240)
    a = p.parse_args()
    torch.set_num_threads(1)
    for s in a.seeds:
        write_scene(os.path.join(a.out, f"scene_{s}"), s, a.frames, a.width, a.height)
        print(f"scene {s} done", flush=True)


if __name__ == "__main__":
    main()

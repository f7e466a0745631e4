"""How an associator's match probability depends on how many observations a track has.

  python3 young_track_probe.py SEQ FRAMES [--weights W.pth] [--config YAML] [--histories 1,2,5,20] [--fold-yaw]
                               [--without-own] [--with-copy]

SEQ is an odam synth sequence (exact labels from its instance images). For each frame F in FRAMES (comma separated),
every object seen before F is a track of its latest H observations (H from --histories; the exact boxes, score 1),
and F's objects are the detections. Prints, per object, the probability of matching its own track and of a new track
(the dustbin). --fold-yaw puts the detections' camera yaw in [0, pi), as the bundled detector's bins give it.
--without-own: then, for each object, the same problem with its own track left out (full histories), where the right
answer is a new track: its dustbin probability and its largest probability for another object's track.
--with-copy: then, for each object, the same problem with a second track of the object's latest observation beside its
full one, as odam's tracker leaves them: the probabilities of the full track, the copy and a new track.
"""
import argparse
import math
import os
import sys

import numpy as np
import torch

import associator_data as D
import labels as L

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import odam_associator as A  # noqa: E402


def detection(obj, width, height, fold):
    cx, cy, w, h = np.asarray(obj["box"]) * np.array([width, height, width, height])
    return {"instance": obj["instance"], "class_id": obj["class_id"], "box_px": [cx - w / 2, cy - h / 2, cx + w / 2,
            cy + h / 2], "t_co": np.asarray(obj["t_co"]), "dims": np.asarray(obj["size"]),
            "yaw": obj["yaw_co"] % math.pi if fold else obj["yaw_co"], "score": 1.0}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("seq")
    p.add_argument("frames")
    A.add_trained_args(p)
    p.add_argument("--histories", default="1,2,5,20")
    p.add_argument("--fold-yaw", action="store_true")
    p.add_argument("--without-own", action="store_true")
    p.add_argument("--with-copy", action="store_true")
    a = p.parse_args()
    torch.set_num_threads(2)
    model = A.load_trained(a.weights, a.config)
    scene = D.scene_labels(a.seq)
    k, width, height = scene["k"], scene["width"], scene["height"]
    for f in (int(x) for x in a.frames.split(",")):
        seen, now = {}, None
        for g, t_wc, objs in scene["frames"]:
            dets = [detection(o, width, height, a.fold_yaw) for o in objs]
            if g == f:
                now = (t_wc, dets)
                break
            for d in dets:
                seen.setdefault(d["instance"], []).append(D.world_observation(d, g, t_wc, L.camera_azimuth(t_wc)))
        if now is None or not seen or not now[1]:
            print(f"frame {f}: no tracks or no detections")
            continue
        t_wc, dets = now
        keys = list(seen)
        rows = torch.from_numpy(np.stack([D.detection_row(d, f, width, height) for d in dets]))

        def probabilities(tracks):
            with torch.no_grad():
                return model(A.window_tracks(tracks), rows).exp().numpy()

        for h in (int(x) for x in a.histories.split(",")):
            prob = probabilities([D.reexpress(seen[key][-h:], t_wc, k, width, height) for key in keys])
            cells = []
            for j, d in enumerate(dets[:prob.shape[1] - 1]):
                own = f"{prob[keys.index(d['instance']), j]:.2f}" if d["instance"] in keys else "-"
                cells.append(f"{d['instance']}: own {own} new {prob[-1, j]:.2f}")
            print(f"frame {f} history {h}: " + "; ".join(cells))
        full = {key: D.reexpress(seen[key], t_wc, k, width, height) for key in keys}
        if a.with_copy:
            cells = []
            for j, d in enumerate(dets):
                if d["instance"] not in keys:
                    continue
                copy = D.reexpress(seen[d["instance"]][-1:], t_wc, k, width, height)
                prob = probabilities([full[key] for key in keys] + [copy])
                cells.append(f"{d['instance']}: full {prob[keys.index(d['instance']), j]:.2f} copy "
                             f"{prob[len(keys), j]:.2f} new {prob[-1, j]:.2f}")
            print(f"frame {f} with a copy of its own track: " + "; ".join(cells))
        if a.without_own:
            cells = []
            for j, d in enumerate(dets):
                others = [key for key in keys if key != d["instance"]]
                if d["instance"] not in keys or not others:
                    continue
                prob = probabilities([full[key] for key in others])
                cells.append(f"{d['instance']}: new {prob[-1, j]:.2f} other {prob[:-1, j].max():.2f}")
            print(f"frame {f} without its own track: " + "; ".join(cells))


if __name__ == "__main__":
    main()

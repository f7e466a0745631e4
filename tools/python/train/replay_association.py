"""odam's GNN association replayed in PyTorch on the bundled detector's detections of one sequence: tracks as the
released decision rule leaves them (a track per first-frame detection; attach at p >= 0.8, a new track at dustbin
p >= 0.8, else dropped), each re-expressed from its mean as associator_data.reexpress does. Counts the detections
that start a new track although a track that is mostly their own object's exists, the switches to a new track that
tools/python/switch_causes.py counts in odam's own run.

  python3 replay_association.py RUN_DIR SEQ [--weights W.pth] [--config YAML] [--frame-offset N]

RUN_DIR holds detections.json (odam run or odam ablate) and oracle.json (odam oracle SEQ --amodal), as
associator_data.detected_scene reads them. --frame-offset adds N to every frame id (docs/training.md, "Frame ids").
"""
import argparse
import collections
import os
import sys

import numpy as np
import torch

import associator_data as D
import labels as L

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import odam_associator as A  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run_dir")
    p.add_argument("seq")
    A.add_trained_args(p)
    p.add_argument("--frame-offset", type=int, default=0)
    a = p.parse_args()
    torch.set_num_threads(2)
    model = A.load_trained(a.weights, a.config)
    scene = D.detected_scene(a.run_dir, a.seq)
    k, width, height = scene["k"], scene["width"], scene["height"]
    tracks, owners = [], []  # each track's world observations, and its detections' instances
    restarts = 0
    for f, t_wc, dets in scene["frames"]:
        if not dets:
            continue
        frame, azimuth = f + a.frame_offset, L.camera_azimuth(t_wc)
        decisions = [-1] * len(dets)
        if tracks:
            window = A.window_tracks([D.reexpress(t, t_wc, k, width, height) for t in tracks])
            rows = torch.from_numpy(np.stack([D.detection_row(d, frame, width, height) for d in dets]))
            with torch.no_grad():
                decisions = A.decide_released(model(window, rows))
            for d, t in zip(dets, decisions):
                own = d["instance"] >= 0 and any(o.most_common(1)[0][0] == d["instance"] for o in owners)
                restarts += t == -1 and own
        for d, t in zip(dets, decisions):
            if t is None:
                continue
            if t == -1:
                tracks.append([])
                owners.append(collections.Counter())
                t = len(tracks) - 1
            tracks[t].append(D.world_observation(d, frame, t_wc, azimuth))
            owners[t][d["instance"]] += 1
    print(f"{len(tracks)} tracks; {restarts} detections started a new track while their object had one")


if __name__ == "__main__":
    main()

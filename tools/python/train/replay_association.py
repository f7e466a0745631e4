"""odam's GNN association replayed in PyTorch on the bundled detector's detections of one sequence (rollout.roll_out:
the released decision rule, tracks re-expressed from their means). Counts the detections
that start a new track although a track that is mostly their own object's exists, the switches to a new track that
tools/python/switch_causes.py counts in odam's own run.

  python3 replay_association.py RUN_DIR SEQ [--weights W.pth] [--config YAML] [--frame-offset N]

RUN_DIR holds detections.json (odam run or odam ablate) and oracle.json (odam oracle SEQ --amodal), as
associator_data.detected_scene reads them. --frame-offset adds N to every frame id (docs/training.md, "Frame ids").
"""
import argparse
import os
import sys

import torch

import associator_data as D
import rollout as R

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
    assigned = R.roll_out(scene, model, a.frame_offset)
    tracks = 1 + max((t for frame in assigned for t in frame if t is not None), default=-1)
    print(f"{tracks} tracks; {R.restarts(scene, assigned, a.frame_offset)} detections started a new track while their "
          "object had one")


if __name__ == "__main__":
    main()

"""Where a run's ID switches go: for every switch (an object on another track than the one it was last on, counted
as odam eval counts them, docs/evaluation.md), whether the new track started in that frame, is an older track whose
detections are mostly the object's own (a split), or is mostly another object's; and, for switches to a new track,
how many observations the track it left had by then.

  python3 switch_causes.py ASSIGNMENTS.json...   (each a run's assignments.json, e.g. odam ablate's per row)

Totals equal odam eval's ID switches over the same files.
"""
import collections
import json
import sys


def causes(frames):
    """frames: assignments.json's "frames" (tracks -1 for dropped, instances 0 for none). Returns two Counters."""
    first, owner = {}, collections.defaultdict(collections.Counter)
    for f in frames:
        for t, i in zip(f["tracks"], f["instances"]):
            if t >= 0:
                first.setdefault(t, f["frame"])
                if i > 0:
                    owner[t][i] += 1
    mostly = {t: c.most_common(1)[0][0] for t, c in owner.items()}
    kinds, left = collections.Counter(), collections.Counter()
    last, size = {}, collections.Counter()  # size: the track's detections before this frame
    for f in sorted(frames, key=lambda f: f["frame"]):
        joined = collections.defaultdict(list)
        for t, i in zip(f["tracks"], f["instances"]):
            if t >= 0 and i > 0:
                joined[i].append(t)
        for i, tracks in joined.items():
            match = last[i] if last.get(i) in tracks else tracks[0]
            if i in last and match != last[i]:
                kind = ("a new track" if first[match] == f["frame"] else
                        "an older track of its own" if mostly[match] == i else "another object's track")
                kinds[kind] += 1
                if kind == "a new track":
                    n = size[last[i]]
                    left["1-2" if n <= 2 else "3-9" if n < 10 else "10+"] += 1
            last[i] = match
        for t in f["tracks"]:
            if t >= 0:
                size[t] += 1
    return kinds, left


def main():
    kinds, left = collections.Counter(), collections.Counter()
    for path in sys.argv[1:]:
        with open(path) as fh:
            k, lt = causes(json.load(fh)["frames"])
        kinds += k
        left += lt
    print(f"{sum(kinds.values())} ID switches in {len(sys.argv) - 1} runs: " +
          ", ".join(f"{n} to {k}" for k, n in kinds.most_common()))
    print("to a new track, leaving a track of " + ", ".join(f"{k} observations: {left[k]}" for k in ("1-2", "3-9", "10+")))


if __name__ == "__main__":
    main()

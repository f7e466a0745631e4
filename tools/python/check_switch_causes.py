"""switch_causes.py against a sequence worked out by hand: object 7 moves from track 0 to a new track 1 (its track
of 2 observations left), back to track 0 (an older track of its own), then to track 2, which is mostly object 8's;
object 8 is dropped once (not a switch) and stays on track 2; a detection of no instance (0) counts for nothing."""
import sys

import switch_causes as S

FRAMES = [
    {"frame": 0, "tracks": [0, 2], "instances": [7, 8]},
    {"frame": 1, "tracks": [0, 2, 3], "instances": [7, 8, 0]},
    {"frame": 2, "tracks": [1, -1], "instances": [7, 8]},
    {"frame": 3, "tracks": [0, 2], "instances": [7, 8]},
    {"frame": 4, "tracks": [2, 2], "instances": [7, 8]},
    {"frame": 5, "tracks": [2, 2], "instances": [8, 8]},
]


def main():
    kinds, left = S.causes(FRAMES)
    want = {"a new track": 1, "an older track of its own": 1, "another object's track": 1}
    ok = dict(kinds) == want and dict(left) == {"1-2": 1}
    print("switch_causes checks: " + ("all passed" if ok else f"FAIL {dict(kinds)} {dict(left)}; expected {want}, "
                                      "{'1-2': 1}"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The bad-input campaign (docs/reliability.md): hundreds of broken, hostile or absurd inputs
against every odam verb, each run in its own folder with a time limit, and sorted by outcome.

  /usr/bin/python3 tools/bad_input_campaign.py ODAM OUT_DIR [--only PATTERN] [--timeout S]

ODAM is the executable to test (the sanitizer build's: build-asan/tools/odam). Every case expects
either a clean refusal (exit 2, one stderr line starting "odam <verb>: ") or acceptance (exit 0);
a crash, a hang, a sanitizer report, exit 1, a refusal of another shape, or a file left behind by
a failed run is a finding. OUT_DIR gets campaign.md (the table) and campaign.json (every case).
Exit status: 0 without findings, 1 with. Only the standard library; inputs are made from
assets/ and by the odam under test (oracle detections, a run's map).
"""
import argparse
import copy
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import time
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ASSETS = os.path.join(ROOT, "assets")
SAMPLE = os.path.join(ASSETS, "sample", "synth1000_0000")
IMAGE = os.path.join(SAMPLE, "color", "0.jpg")
SANITIZER = re.compile(r"ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: UndefinedBehaviorSanitizer")


class Case:
    def __init__(self, name, verb, args, files=None, accept_ok=True, setup=None):
        self.name, self.verb, self.args = name, verb, args
        self.files = files or {}  # relative path -> bytes, written into the case's folder
        self.accept_ok = accept_ok  # whether exit 0 is an acceptable outcome
        self.setup = setup  # setup(folder), after the files are written


def dumps(obj):
    return json.dumps(obj).encode()


# ---- JSON mutations: every leaf and container of a valid file, replaced by wrong values. ----
WRONG = [None, "x", -1, 1.5, 4294967296, 1e308, -1e308, [], {}, True]
RAW_WRONG = [b"1e999", b"NaN", b"-Infinity", b"[" * 2000 + b"]" * 2000]


def paths(obj, prefix=()):
    yield prefix
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from paths(v, prefix + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj[:2]):  # the first two items stand for the rest
            yield from paths(v, prefix + (i,))


def replaced(obj, path, value):
    if not path:
        return value
    out = copy.deepcopy(obj)
    node = out
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    return out


def removed(obj, path):
    out = copy.deepcopy(obj)
    node = out
    for p in path[:-1]:
        node = node[p]
    del node[path[-1]]
    return out


def json_cases(label, verb, make_args, valid, rng, per_file=40):
    """Mutations of `valid` (a parsed JSON) given to `make_args(path)` as the file input.json."""
    text = json.dumps(valid).encode()
    cases = []
    all_paths = [p for p in paths(valid)]
    for p in rng.sample(all_paths, min(len(all_paths), per_file // 4)):
        for value in rng.sample(WRONG, 3):
            cases.append((f"{label}: {'/'.join(map(str, p)) or 'root'} = {json.dumps(value)}",
                          dumps(replaced(valid, p, value))))
        if p:
            cases.append((f"{label}: {'/'.join(map(str, p))} removed", dumps(removed(valid, p))))
    # Raw text no JSON library writes: overflow, NaN, deep nesting, at a number's place.
    numbers = [m.start() for m in re.finditer(rb"(?<![\w.])-?\d+\.\d+", text)]
    for raw in RAW_WRONG:
        if numbers:
            at = rng.choice(numbers)
            end = re.match(rb"-?\d+\.\d+(e-?\d+)?", text[at:]).end() + at
            cases.append((f"{label}: a number as {raw[:12].decode()}", text[:at] + raw + text[end:]))
    for cut in sorted(rng.sample(range(1, len(text)), min(4, len(text) - 1))):
        cases.append((f"{label}: truncated at {cut} of {len(text)} bytes", text[:cut]))
    cases += [(f"{label}: empty file", b""), (f"{label}: not JSON", b"\x00\xff garbage"),
              (f"{label}: a bare number", b"42"), (f"{label}: nested 100000 deep", b"[" * 100000 + b"]" * 100000),
              (f"{label}: object nested 100000 deep", b'{"a":' * 100000 + b"1" + b"}" * 100000)]
    return [Case(name, verb, make_args("input.json"), {"input.json": body}) for name, body in cases]


# ---- Checkpoints: truncations, bit flips, hostile pickles and safetensors headers. ----
def rezip(src, edit):
    """The archive `src` with each entry's bytes passed through edit(name, bytes) (None drops it)."""
    import io
    buf = io.BytesIO()
    with zipfile.ZipFile(src) as z, zipfile.ZipFile(buf, "w", zipfile.ZIP_STORED) as out:
        for info in z.infolist():
            data = edit(info.filename, z.read(info))
            if data is not None:
                out.writestr(info.filename, data)
    return buf.getvalue()


def pickle_body(ops):
    return b"\x80\x02" + ops + b"."


HOSTILE_PICKLES = {
    "GLOBAL os.system": b"cos\nsystem\n(S'touch PWNED'\ntR",
    "STACK_GLOBAL builtins.eval": b"\x8c\x08builtins\x8c\x04eval\x93\x8c\x04'x'\x85R",
    "deep MARK nesting": b"(" * 100000,
    "deep list nesting": b"]" * 100000,
    "LONG_BINGET of a huge memo index": b"j\xff\xff\xff\x7f",
    "LONG_BINPUT of a huge memo index": b"N r\xff\xff\xff\x7f",
    "BINUNICODE longer than the file": b"X\xff\xff\xff\x7fabc",
    "FRAME of 2^63 bytes": b"\x95" + struct.pack("<Q", 1 << 63),
    "SETITEMS on an empty stack": b"u",
    "REDUCE of nothing": b"R",
    "BUILD on a non-object": b"K\x01K\x02b",
    "APPEND to an int": b"K\x01K\x02a",
    "LONG1 of 255 bytes": b"\x8a\xff" + b"\xff" * 255,
    "unknown opcode": b"\xfe",
    "a self-referencing list": b"]q\x00h\x00a",
}


def checkpoint_cases(rng, problem):
    det = os.path.join(ASSETS, "detector.pth")
    assoc = os.path.join(ASSETS, "associator.pth")
    with open(det, "rb") as f:
        det_bytes = f.read()
    with open(assoc, "rb") as f:
        assoc_bytes = f.read()
    detect = lambda w: ["--weights", w, "--image", IMAGE, "--json", "out.json"]
    associate = lambda w: ["--weights", w, "--input", problem, "--raw", "out.json"]
    cases = []
    for who, data, verb, args in (("detector", det_bytes, "detect", detect), ("associator", assoc_bytes, "associate",
                                                                              associate)):
        for cut in sorted(rng.sample(range(1, len(data)), 12)) + [len(data) - 22, 30, 4]:
            cases.append(Case(f"{who}.pth truncated at {cut}", verb, args("w.pth"), {"w.pth": data[:cut]}))
        for k in range(12):
            at = rng.randrange(len(data))
            flipped = bytearray(data)
            flipped[at] ^= 1 << rng.randrange(8)
            cases.append(Case(f"{who}.pth bit {at} flipped", verb, args("w.pth"), {"w.pth": bytes(flipped)}))
        for name, ops in HOSTILE_PICKLES.items():
            body = rezip(det if who == "detector" else assoc,
                         lambda n, b, ops=ops: pickle_body(ops) if n.endswith("data.pkl") else b)
            cases.append(Case(f"{who}.pth data.pkl: {name}", verb, args("w.pth"), {"w.pth": body}, accept_ok=False))
        dropped = rezip(det if who == "detector" else assoc, lambda n, b: None if n.endswith("/data/0") else b)
        cases.append(Case(f"{who}.pth without its first tensor's storage", verb, args("w.pth"), {"w.pth": dropped},
                          accept_ok=False))
        cases += [Case(f"{who}: empty file", verb, args("w.pth"), {"w.pth": b""}, accept_ok=False),
                  Case(f"{who}: random bytes", verb, args("w.pth"), {"w.pth": os.urandom(4096)}, accept_ok=False),
                  Case(f"{who}: missing file", verb, args("nope.pth"), accept_ok=False),
                  Case(f"{who}: a folder", verb, args("."), accept_ok=False),
                  Case(f"{who}: the other network's checkpoint", verb, args(assoc if who == "detector" else det),
                       accept_ok=False)]
    # safetensors headers (the format is an 8-byte length, a JSON header, then the data).
    def st(header, data=b"\x00" * 64, length=None):
        h = header if isinstance(header, bytes) else json.dumps(header).encode()
        return struct.pack("<Q", len(h) if length is None else length) + h + data

    good = {"w": {"dtype": "F32", "shape": [4, 4], "data_offsets": [0, 64]}}
    headers = {
        "header length 2^63": st(good, length=1 << 63),
        "header longer than the file": st(good, length=10000),
        "header length 0": st(b"", length=0),
        "header not JSON": st(b"{not json"),
        "header a list": st([1, 2]),
        "shape nested 100000 deep": st(b'{"w":{"dtype":"F32","shape":' + b"[" * 100000 + b"]" * 100000 +
                                       b',"data_offsets":[0,64]}}'),
        "offsets nested deep": st(b'{"w":{"dtype":"F32","shape":[4,4],"data_offsets":' + b"[" * 5000 +
                                  b"]" * 5000 + b"}}"),
        "offsets beyond the file": st({"w": {"dtype": "F32", "shape": [4, 4], "data_offsets": [0, 1 << 40]}}),
        "offsets reversed": st({"w": {"dtype": "F32", "shape": [4, 4], "data_offsets": [64, 0]}}),
        "shape disagreeing with the offsets": st({"w": {"dtype": "F32", "shape": [8, 8], "data_offsets": [0, 64]}}),
        "shape overflowing int64": st({"w": {"dtype": "F32", "shape": [1 << 62, 1 << 62], "data_offsets": [0, 64]}}),
        "negative shape": st({"w": {"dtype": "F32", "shape": [-4, -4], "data_offsets": [0, 64]}}),
        "unknown dtype": st({"w": {"dtype": "Q7", "shape": [4, 4], "data_offsets": [0, 64]}}),
        "offsets of 1e999": st(b'{"w":{"dtype":"F32","shape":[4,4],"data_offsets":[0,1e999]}}'),
        "a tensor without offsets": st({"w": {"dtype": "F32", "shape": [4, 4]}}),
    }
    for name, body in headers.items():
        cases.append(Case(f"safetensors: {name}", "detect", detect("w.safetensors"), {"w.safetensors": body},
                          accept_ok=False))
    return cases


def observation_row(rng):
    return [rng.uniform(0, 300), rng.uniform(0, 8)] + [rng.uniform(-1, 1) for _ in range(13)] + [-1.0] * 64


# ---- Sequences: poses, intrinsics, frames and ground truth broken one at a time. ----
def sequence_edits():
    """name -> edit(seq): each changes a fresh copy of the sample's first 6 frames."""
    def write(rel, data):
        def edit(seq):
            path = os.path.join(seq, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
        return edit

    def remove(rel):
        return lambda seq: os.remove(os.path.join(seq, rel))

    pose = lambda t: f"1 0 0 {t}\n0 1 0 0\n0 0 1 0\n0 0 0 1\n".encode()
    k = lambda fx, cx: f"{fx} 0 {cx} 0\n0 {fx} 120 0\n0 0 1 0\n0 0 0 1\n".encode()
    with open(os.path.join(SAMPLE, "color", "1.jpg"), "rb") as f:
        jpg = f.read()
    png_huge = (b"\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR" + struct.pack(">II", 100000, 100000) +
                b"\x08\x02\x00\x00\x00\x00\x00\x00\x00")
    edits = {
        "a pose file missing": remove("pose/2.txt"),
        "a pose of text": write("pose/2.txt", b"one two three\n"),
        "a pose of 3 rows": write("pose/2.txt", b"1 0 0 0\n0 1 0 0\n0 0 1 0\n"),
        "a pose of NaN": write("pose/2.txt", pose("nan")),
        "a pose 1e12 m away": write("pose/2.txt", pose("1e12")),
        "a pose of 1e999": write("pose/2.txt", pose("1e999")),
        "a scaled pose": write("pose/2.txt", b"2 0 0 0\n0 2 0 0\n0 0 2 0\n0 0 0 1\n"),
        "every pose NaN": lambda seq: [write(f"pose/{i}.txt", pose("nan"))(seq) for i in range(6)],
        "intrinsics missing": remove("intrinsic/intrinsic_color.txt"),
        "intrinsics of zero": write("intrinsic/intrinsic_color.txt", k(0, 160)),
        "intrinsics of NaN": write("intrinsic/intrinsic_color.txt", k("nan", 160)),
        "intrinsics of 1e-300": write("intrinsic/intrinsic_color.txt", k("1e-300", 160)),
        "intrinsics of 1e300": write("intrinsic/intrinsic_color.txt", k("1e300", 160)),
        "intrinsics empty": write("intrinsic/intrinsic_color.txt", b""),
        "a frame truncated": write("color/2.jpg", jpg[:len(jpg) // 3]),
        "a frame of text": write("color/2.jpg", b"not a picture"),
        "a frame empty": write("color/2.jpg", b""),
        "a frame claiming 100000x100000": lambda seq: (remove("color/2.jpg")(seq), write("color/2.png", png_huge)(seq)),
        "no colour frames": lambda seq: [os.remove(os.path.join(seq, "color", f))
                                         for f in os.listdir(os.path.join(seq, "color"))],
        "gt/objects.json truncated": write("gt/objects.json", b'{"objects": [{"cla'),
        "gt/objects.json nested deep": write("gt/objects.json", b"[" * 100000 + b"]" * 100000),
        "an instance image of text": write("gt/instances/2.png", b"not a png"),
        "the folder is a file": lambda seq: (shutil.rmtree(seq), open(seq, "w").write("a file, not a folder")),
    }
    return edits


def build_sequence(dst, frames=6):
    for sub in ("color", "pose", "gt/instances"):
        os.makedirs(os.path.join(dst, sub), exist_ok=True)
    shutil.copytree(os.path.join(SAMPLE, "intrinsic"), os.path.join(dst, "intrinsic"))
    shutil.copy(os.path.join(SAMPLE, "gt", "objects.json"), os.path.join(dst, "gt", "objects.json"))
    for i in range(frames):
        shutil.copy(os.path.join(SAMPLE, "color", f"{i}.jpg"), os.path.join(dst, "color"))
        shutil.copy(os.path.join(SAMPLE, "pose", f"{i}.txt"), os.path.join(dst, "pose"))
        shutil.copy(os.path.join(SAMPLE, "gt", "instances", f"{i}.png"), os.path.join(dst, "gt", "instances"))


# ---- Command-line numbers. ----
ABSURD = ["0", "-1", "2147483648", "1e9", "abc", "", "nan", "inf", "1e999", "99999999999999999999"]


def number_cases(base):
    """Each numeric option of each verb with absurd values; base holds the files they need."""
    det, img, seq = os.path.join(ASSETS, "detector.pth"), IMAGE, base["seq"]
    options = [
        ("detect", ["--weights", det, "--image", img, "--json", "o.json"], ["--short-side", "--max-size"]),
        ("profile", ["--weights", det, "--image", img], ["--repeat", "--short-side", "--max-size"]),
        ("bench", ["kernels"], ["--repeat"]),
        ("demo", [], ["--repeat"]),
        ("fit", ["--input", base["obs"]], ["--iterations", "--points", "--box-sigma", "--anchor-size-rel"]),
        ("synth", ["--out", "s"], ["--frames", "--scenes", "--threads", "--supersample", "--jpeg-quality",
                                   "--resolution", "--seed"]),
        ("oracle", [seq, "--out", "d.json"], ["--min-pixels", "--seed", "--box-px", "--depth-rel", "--size-rel",
                                              "--yaw-deg", "--flip-prob", "--drop-prob", "--spurious-rate", "--stride",
                                              "--max-frames"]),
        ("run", [seq, "--detections", base["dets"], "--out", "o"], ["--stride", "--max-frames", "--overlays",
                                                                      "--min-frames", "--short-side"]),
    ]
    cases = []
    for verb, args, opts in options:
        for opt in opts:
            for value in ABSURD:
                # Values a verb may take (0 overlays, seed 0, a zero sigma) are accepted; the rest refused.
                cases.append(Case(f"{verb} {opt} {value!r}", verb, args + [opt, value]))
    return cases


def out_cases(base):
    det, seq, dets = os.path.join(ASSETS, "detector.pth"), base["seq"], base["dets"]
    writers = [
        ("oracle", [seq, "--out"]),
        ("detect", ["--weights", det, "--image", IMAGE, "--json"]),
        ("detect", ["--weights", det, "--image", IMAGE, "--raw"]),
        ("eval", ["--pred", base["map"], "--gt", os.path.join(seq, "gt", "objects.json"), "--json"]),
        ("fit", ["--input", base["obs"], "--ply"]),
        ("view", [base["map"], "--out"]),
        ("synth", ["--frames", "2", "--out"]),
        ("run", [seq, "--detections", dets, "--max-frames", "3", "--out"]),
        ("ablate", [seq, "--max-frames", "2", "--rows", "no-opt", "--out"]),
        ("profile", ["--weights", det, "--image", IMAGE, "--repeat", "1", "--trace"]),
        ("gt-from-scan2cad", ["--annotations", base["scan2cad"], "--scene", "scene0000_00", "--out"]),
    ]
    targets = {"a file's child": "afile/x", "empty": "", "unwritable": "/proc/odam-campaign/x", "a folder": "adir"}
    cases = []
    for verb, args in writers:
        for label, target in targets.items():
            files = {"afile": b"x", "adir/keep": b"x"}
            cases.append(Case(f"{verb} {args[-1]} {label}", verb, args + [target], files, accept_ok=label == "a folder"))
    return cases


# ---- Running. ----
def run_case(odam, case, root, timeout):
    d = os.path.join(root, "case")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for rel, data in case.files.items():
        path = os.path.join(d, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data)
    if case.setup:
        case.setup(d)
    before = set(walk(d))
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0",
               UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1", ODAM_VALIDATION="1")
    t0 = time.monotonic()
    try:
        p = subprocess.run([odam, case.verb] + case.args, cwd=d, env=env, capture_output=True, timeout=timeout)
        rc, err = p.returncode, p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        rc, err = None, (e.stderr or b"").decode(errors="replace")
    seconds = time.monotonic() - t0
    left = sorted(set(walk(d)) - before)
    if SANITIZER.search(err):
        outcome = "sanitizer report"
    elif rc is None:
        outcome = "no answer in time"
    elif rc < 0:
        outcome = "crash (signal %d)" % -rc
    elif rc == 2:
        lines = err.splitlines()
        clean = len(lines) == 1 and lines[0].startswith(f"odam {case.verb}: ")
        outcome = "refused" if clean else "refused, not in one line"
        if left:
            outcome = "refused, output left behind"
    elif rc == 0:
        outcome = "accepted" if case.accept_ok else "accepted (should be refused)"
    elif rc == 1 and "internal error" not in err and "validation" in err.lower():
        outcome = "validation message"
    else:
        outcome = f"exit {rc}"
    if "PWNED" in os.listdir(d):
        outcome = "ran a pickled command"
    return {"case": case.name, "verb": case.verb, "args": case.args, "rc": rc, "outcome": outcome,
            "seconds": round(seconds, 2), "stderr": err[-600:], "left": left if rc not in (0, None) else []}


def walk(d):
    for base, dirs, files in os.walk(d):
        for name in files + dirs:
            yield os.path.relpath(os.path.join(base, name), d)


GOOD = {"refused", "accepted"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("odam")
    ap.add_argument("out")
    ap.add_argument("--only", default="", help="run only the cases whose name matches this regular expression")
    ap.add_argument("--timeout", type=float, default=120)
    a = ap.parse_args()
    odam = os.path.abspath(a.odam)
    os.makedirs(a.out, exist_ok=True)
    work = os.path.abspath(os.path.join(a.out, "work"))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rng = random.Random(22)

    # Valid inputs, made by the odam under test: a sequence, its oracle detections, a map, a fit input,
    # an association problem, a Scan2CAD file.
    seq = os.path.join(work, "seq")
    build_sequence(seq)
    dets = os.path.join(work, "dets.json")
    subprocess.run([odam, "oracle", seq, "--out", dets], check=True, capture_output=True)
    subprocess.run([odam, "run", seq, "--detections", dets, "--out", os.path.join(work, "run"), "--overlays", "0"],
                   check=True, capture_output=True)
    with open(os.path.join(work, "run", "map.json")) as f:
        map_json = json.load(f)
    with open(dets) as f:
        dets_json = json.load(f)
    with open(os.path.join(seq, "gt", "objects.json")) as f:
        gt_json = json.load(f)
    obs_json = {"K": [[300, 0, 160], [0, 300, 120], [0, 0, 1]], "width": 320, "height": 240,
                "objects": [{"class": "chair", "init": {"center": [0, 0, 0.4], "yaw": 0.1, "size": [0.5, 0.5, 0.8]},
                             "observations": [{"T_wc": [[1, 0, 0, 0], [0, 0, 1, -3], [0, -1, 0, 0.4], [0, 0, 0, 1]],
                                               "box": [130, 80, 190, 160], "frame": i} for i in range(3)]}]}
    problem = {"tracks": [[observation_row(rng) for _ in range(3)] for _ in range(2)],
               "detections": [observation_row(rng) for _ in range(3)]}
    scan2cad = [{"id_scan": "scene0000_00", "trs": {"translation": [1, 2, 0], "rotation": [1, 0, 0, 0],
                                                    "scale": [1, 1, 1]},
                 "aligned_models": [{"catid_cad": "03001627", "id_cad": "c1", "bbox": [0.3, 0.4, 0.5],
                                     "center": [0, 0, 0], "trs": {"translation": [0.5, 0.5, 0.4],
                                                                   "rotation": [1, 0, 0, 0], "scale": [1, 1, 1]}}]}]
    problem_file = os.path.join(work, "problem.json")
    json.dump(problem, open(problem_file, "w"))
    paths_ = {"seq": seq, "dets": dets, "map": os.path.join(work, "run", "map.json"),
              "obs": os.path.join(work, "obs.json"), "scan2cad": os.path.join(work, "scan2cad.json")}
    json.dump(obs_json, open(paths_["obs"], "w"))
    json.dump(scan2cad, open(paths_["scan2cad"], "w"))
    assoc = os.path.join(ASSETS, "associator.pth")
    gt_path = os.path.join(seq, "gt", "objects.json")

    cases = []
    cases += json_cases("detections", "run", lambda p: [seq, "--detections", p, "--out", "o"], dets_json, rng)
    cases += json_cases("ground truth", "eval", lambda p: ["--pred", paths_["map"], "--gt", p], gt_json, rng)
    cases += json_cases("map", "eval", lambda p: ["--pred", p, "--gt", gt_path], map_json, rng)
    cases += json_cases("map", "view", lambda p: [p, "--out", "m.html"], map_json, rng, per_file=16)
    cases += json_cases("fit input", "fit", lambda p: ["--input", p], obs_json, rng)
    cases += json_cases("problem", "associate", lambda p: ["--weights", assoc, "--input", p, "--raw", "r.json"],
                        problem, rng, per_file=20)
    cases += json_cases("config", "associate",
                        lambda p: ["--weights", assoc, "--config", p, "--input", problem_file, "--raw", "r.json"],
                        {"descriptor_dim": 256, "GNN_layers": ["self", "cross"], "sinkhorn_iterations": 100,
                         "match_threshold": 0.1}, rng, per_file=24)
    cases += json_cases("scale prior", "fit", lambda p: ["--input", paths_["obs"], "--prior-file", p],
                        json.load(open(os.path.join(ASSETS, "scale_prior.json"))), rng, per_file=16)
    cases += json_cases("scan2cad", "gt-from-scan2cad",
                        lambda p: ["--annotations", p, "--scene", "scene0000_00", "--out", "gt.json"], scan2cad, rng)
    cases += [Case("config: sinkhorn_iterations 1000000", "associate",
                   ["--weights", assoc, "--config", "c.yaml", "--input", problem_file, "--raw", "r.json"],
                   {"c.yaml": b"sinkhorn_iterations: 1000000\n"}, accept_ok=False)]
    cases += checkpoint_cases(rng, problem_file)
    for name, edit in sequence_edits().items():
        def setup(d, edit=edit):
            build_sequence(os.path.join(d, "seq"))
            edit(os.path.join(d, "seq"))
        for verb, args in (("run", ["--detections", dets, "--out", "o", "--overlays", "0"]), ("oracle", ["--out", "d.json"])):
            cases.append(Case(f"sequence: {name}", verb, ["seq"] + args, setup=setup))
    cases += number_cases(paths_)
    cases += out_cases(paths_)
    ply_ok = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" \
             b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    plys = {"empty": b"", "truncated header": ply_ok[:40], "a vertex count of 2^40":
            ply_ok.replace(b"vertex 3", b"vertex 1099511627776"), "a face index out of range":
            ply_ok.replace(b"3 0 1 2", b"3 0 1 99"), "text in a vertex": ply_ok.replace(b"1 0 0\n", b"a b c\n"),
            "big-endian binary": ply_ok.replace(b"ascii", b"binary_big_endian"), "a face of 255 vertices":
            ply_ok.replace(b"3 0 1 2", b"255 0 1 2")}
    for name, body in plys.items():
        cases.append(Case(f"mesh: {name}", "synth", ["--mesh", "m.ply", "--frames", "2", "--out", "s"], {"m.ply": body}))
    cases += [Case("fit: 50 MB input", "fit", ["--input", "big.json"],
                   {"big.json": dumps(dict(obs_json, objects=obs_json["objects"] * 1500))})]

    if a.only:
        cases = [c for c in cases if re.search(a.only, c.name)]
    results = []
    t0 = time.monotonic()
    for i, case in enumerate(cases):
        r = run_case(odam, case, work, a.timeout)
        results.append(r)
        mark = "" if r["outcome"] in GOOD else "   <-- " + r["stderr"].strip().splitlines()[-1][:150] \
            if r["stderr"].strip() else "   <--"
        print(f"[{i + 1}/{len(cases)}] {r['outcome']:<28} {r['seconds']:6.1f} s  {case.verb}: {case.name}{mark}",
              flush=True)
    findings = [r for r in results if r["outcome"] not in GOOD]
    counts = {}
    for r in results:
        counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    table = "| outcome | cases |\n| --- | --- |\n" + "".join(f"| {k} | {v} |\n" for k, v in sorted(counts.items()))
    by_verb = {}
    for r in results:
        by_verb.setdefault(r["verb"], []).append(r)
    table += "\n| verb | cases | refused | accepted | findings |\n| --- | --- | --- | --- | --- |\n"
    for verb, rs in sorted(by_verb.items()):
        n = lambda o: sum(r["outcome"] == o for r in rs)
        table += f"| {verb} | {len(rs)} | {n('refused')} | {n('accepted')} | {len(rs) - n('refused') - n('accepted')} |\n"
    summary = f"{len(results)} inputs in {time.monotonic() - t0:.0f} s, {len(findings)} findings\n\n" + table
    with open(os.path.join(a.out, "campaign.md"), "w") as f:
        f.write(summary)
    with open(os.path.join(a.out, "campaign.json"), "w") as f:
        json.dump(results, f, indent=1)
    print("\n" + summary)
    shutil.rmtree(work, ignore_errors=True)
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())

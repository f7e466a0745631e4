"""The odam verbs the Python tools and checks call: rendering a test scene and the oracle's detections."""
import json
import os
import subprocess


def synth_scene(odam, out_dir, seed=41, frames=6):
    """Renders one small `odam synth` scene into out_dir (no supersampling) and returns its sequence folder."""
    os.makedirs(out_dir, exist_ok=True)
    subprocess.run([odam, "synth", "--out", out_dir, "--scenes", "1", "--frames", str(frames), "--seed", str(seed),
                    "--supersample", "1"], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(out_dir, f"synth{seed}_0000")


def oracle(odam, seq, out_path, *options):
    """`odam oracle SEQ --out OUT_PATH OPTIONS...`, and the detections file it wrote."""
    subprocess.run([odam, "oracle", seq, "--out", out_path, *options], check=True, stdout=subprocess.DEVNULL)
    with open(out_path) as f:
        return json.load(f)


def amodal_truth(odam, seq, out_path):
    """The amodal ground-truth boxes of SEQ (instances of at least 60 pixels), as box_error_stats.py matches them."""
    return oracle(odam, seq, out_path, "--amodal", "--min-pixels", "60")


def by_frame(detections):
    """{frame id: that frame's detections} of a detections file."""
    return {f["frame"]: f["detections"] for f in detections["frames"]}

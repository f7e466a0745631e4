"""Held-out detector metrics, on the post-processing odam's C++ applies (host/detector/postprocess.cpp, mirrored
here): 2D AP50; P/R at IoU 0.5 at the score threshold (odam_meta's, else 0.6) and at a sweep of thresholds; and on
the detections matched to ground truth (class-agnostic, IoU >= 0.5): class accuracy, depth median relative error,
size mean absolute error and yaw accuracy within 15 degrees (modulo pi, camera frame, symmetric classes left out).

  python3 detector_eval.py CHECKPOINT.pth VAL_CACHE.pt
"""
import argparse
import math

import numpy as np
import torch

import detector_losses
import detector_train_model as M
from labels import ANGLE_BINS, iou_2d

SCORE_THRESHOLD = 0.6  # the released one; a checkpoint's odam_meta may give another


def iou_3d_axis_aligned(ca, sa, cb, sb):
    inter, va, vb = 1.0, 1.0, 1.0
    for i in range(3):
        ea, eb = max(0.0, sa[i]) / 2, max(0.0, sb[i]) / 2
        inter *= max(0.0, min(ca[i] + ea, cb[i] + eb) - max(ca[i] - ea, cb[i] - eb))
        va, vb = va * 2 * ea, vb * 2 * eb
    union = va + vb - inter
    return inter / union if union > 0 else 0.0


def camera_yaw(bin_yaw, center, yaw_mode):
    """The camera-frame yaw of a detection from its bin angle: host/detector/postprocess.cpp's conversion."""
    if yaw_mode == "allocentric":
        return bin_yaw + math.atan2(center[2], center[0]) - math.pi / 2
    return bin_yaw


def postprocess(out, k_norm, yaw_mode, threshold=SCORE_THRESHOLD, max_det=30):
    """One image's raw outputs (dict of Q x n tensors) -> detections in normalised image coordinates."""
    prob = out["pred_logits"].softmax(-1)[:, :-1]
    score, cls = prob.max(-1)
    k_inv = np.linalg.inv(k_norm)
    dets = []
    for q in torch.nonzero(score > threshold)[:, 0].tolist():
        cx, cy, w, h = out["pred_boxes"][q].tolist()
        depth = float(out["pred_depth"][q, 0])
        ox, oy = out["pred_offset"][q].tolist()
        center = (k_inv @ np.array([cx + ox, cy + oy, 1.0])) * depth
        bin_yaw = int(out["pred_angle"][q].argmax()) * math.pi / ANGLE_BINS
        dets.append({"score": float(score[q]), "class_id": int(cls[q]), "box": [cx - w / 2, cy - h / 2, cx + w / 2,
                                                                                 cy + h / 2],
                     "center": center.tolist(), "size": out["pred_size"][q].tolist(), "depth": depth,
                     "yaw": camera_yaw(bin_yaw, center, yaw_mode)})
    dets.sort(key=lambda d: -d["score"])
    kept = []
    for d in dets:
        if len(kept) >= max_det:
            break
        if not any((k["class_id"] == d["class_id"] and iou_3d_axis_aligned(k["center"], k["size"], d["center"],
                                                                           d["size"]) > 0.25)
                   or iou_2d(k["box"], d["box"]) > 0.5 for k in kept):
            kept.append(d)
    return kept


def average_precision(scored_hits, n_gt):
    """All-point interpolated AP from (score, is_true_positive) pairs."""
    if n_gt == 0:
        return None
    if not scored_hits:
        return 0.0
    scored_hits.sort(key=lambda s: -s[0])
    tp = np.cumsum([h for _, h in scored_hits])
    fp = np.cumsum([1 - h for _, h in scored_hits])
    recall, precision = tp / n_gt, tp / np.maximum(tp + fp, 1e-9)
    mrec = np.concatenate([[0], recall, [1]])
    mpre = np.concatenate([[0], precision, [0]])
    for i in range(len(mpre) - 2, -1, -1):
        mpre[i] = max(mpre[i], mpre[i + 1])
    idx = np.nonzero(mrec[1:] != mrec[:-1])[0]
    return float(((mrec[idx + 1] - mrec[idx]) * mpre[idx + 1]).sum())


def greedy_match(dets, gts, same_class):
    """Detections (score order) to ground truth at IoU >= 0.5: list of (det index, gt index)."""
    used, pairs = set(), []
    for i, d in enumerate(dets):
        best, best_iou = -1, 0.5
        for j, g in enumerate(gts):
            if j in used or (same_class and g["class_id"] != d["class_id"]):
                continue
            iou = iou_2d(d["box"], g["box"])
            if iou >= best_iou:
                best, best_iou = j, iou
        if best >= 0:
            used.add(best)
            pairs.append((i, best))
    return pairs


def gt_of(cache, i):
    out = []
    for j in range(cache["cls"].shape[1]):
        c = int(cache["cls"][i, j])
        if c < 0:
            break
        cx, cy, w, h = cache["box"][i, j].tolist()
        out.append({"class_id": c, "box": [cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2],
                    "depth": float(cache["depth"][i, j]), "size": cache["size"][i, j].tolist(),
                    "yaw_co": float(cache["yaw_co"][i, j])})
    return out


@torch.no_grad()
def evaluate(model, cache, frames=None, batch=8, threshold=SCORE_THRESHOLD, sweep=()):
    """Metrics at `threshold`, plus P/R/F1 at IoU 0.5 for each score threshold in `sweep` (keys P@t, R@t, F1@t)."""
    yaw_mode = cache["yaw"]
    idx = list(range(len(cache["meta"]))) if frames is None else frames
    was_training = model.training
    model.eval()
    n_classes = model.cfg.num_classes
    ap_hits = {c: [] for c in range(n_classes)}
    n_gt = {c: 0 for c in range(n_classes)}
    tp = fp = fn = 0
    counts = {t: [0, 0, 0] for t in sweep}  # tp, fp, fn
    cls_ok, depth_rel, size_err, yaw_ok = [], [], [], []
    for s in range(0, len(idx), batch):
        chunk = idx[s:s + batch]
        outs = M.forward_all_layers(model, M.normalise(cache["images"][chunk]))[-1]
        for b, i in enumerate(chunk):
            out = {k: v[b] for k, v in outs.items()}
            gts = gt_of(cache, i)
            k_norm = cache["k_norm"][i].numpy()
            low = postprocess(out, k_norm, yaw_mode, threshold=0.05)
            for c in range(n_classes):
                dc = [d for d in low if d["class_id"] == c]
                gc = [g for g in gts if g["class_id"] == c]
                n_gt[c] += len(gc)
                hit = {di for di, _ in greedy_match(dc, gc, True)}
                ap_hits[c] += [(d["score"], int(k in hit)) for k, d in enumerate(dc)]
            for t in sweep:
                at_t = postprocess(out, k_norm, yaw_mode, threshold=t)
                n_t = len(greedy_match(at_t, gts, True))
                c = counts[t]
                c[0], c[1], c[2] = c[0] + n_t, c[1] + len(at_t) - n_t, c[2] + len(gts) - n_t
            dets = postprocess(out, k_norm, yaw_mode, threshold=threshold)
            n_tp = len(greedy_match(dets, gts, True))
            tp, fp, fn = tp + n_tp, fp + len(dets) - n_tp, fn + len(gts) - n_tp
            for di, gi in greedy_match(dets, gts, False):
                d, g = dets[di], gts[gi]
                cls_ok.append(d["class_id"] == g["class_id"])
                depth_rel.append(abs(d["depth"] - g["depth"]) / g["depth"])
                size_err.append(float(np.abs(np.array(d["size"]) - np.array(g["size"])).mean()))
                if g["class_id"] not in detector_losses.SYMMETRIC_CLASSES:
                    diff = (d["yaw"] - g["yaw_co"]) % math.pi
                    yaw_ok.append(min(diff, math.pi - diff) < math.radians(15))
    aps = [a for a in (average_precision(ap_hits[c], n_gt[c]) for c in range(n_classes)) if a is not None]
    model.train(was_training)
    mean = lambda v: float(np.mean(v)) if v else float("nan")  # noqa: E731
    result = {"AP50": mean(aps), "P": tp / max(tp + fp, 1), "R": tp / max(tp + fn, 1), "class_acc": mean(cls_ok),
              "depth_rel_median": float(np.median(depth_rel)) if depth_rel else float("nan"),
              "size_abs_mean": mean(size_err), "yaw_15deg": mean(yaw_ok), "matched": len(cls_ok)}
    for t, (t_tp, t_fp, t_fn) in counts.items():
        p, r = t_tp / max(t_tp + t_fp, 1), t_tp / max(t_tp + t_fn, 1)
        result.update({f"P@{t}": p, f"R@{t}": r, f"F1@{t}": 2 * p * r / max(p + r, 1e-9)})
    return result


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("checkpoint")
    p.add_argument("cache")
    a = p.parse_args()
    torch.set_num_threads(2)
    model, ck = M.load_exported(a.checkpoint)
    cache = torch.load(a.cache)
    if cache["yaw"] != ck["odam_meta"]["yaw"]:
        raise SystemExit(f"{a.cache}: yaw '{cache['yaw']}' but {a.checkpoint} predicts '{ck['odam_meta']['yaw']}'")
    threshold = ck["odam_meta"].get("score_threshold", SCORE_THRESHOLD)
    print(f"score threshold {threshold}")
    for k, v in evaluate(model, cache, threshold=threshold, sweep=(0.2, 0.3, 0.4, 0.5, 0.6)).items():
        print(f"{k}: {v:.4f}" if isinstance(v, float) else f"{k}: {v}")


if __name__ == "__main__":
    main()

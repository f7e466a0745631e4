"""DETR's Hungarian set loss with ODAM's 3D terms (depth, size, offset, angle bins), per decoder layer."""
import os
import sys

import torch
import torch.nn.functional as F

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from odam_associator import assign  # noqa: E402  (the one Hungarian of tools/python)

SYMMETRIC_CLASSES = (3,)  # trashbin: no yaw to learn
WEIGHTS = {"class": 1.0, "l1": 5.0, "giou": 2.0, "offset": 5.0, "depth": 1.0, "size": 2.0, "angle": 1.5}
NO_OBJECT_WEIGHT = 0.1
ANGLE_SIGMA_BINS = 1.0  # soft (circular Gaussian) angle targets: neighbouring bins are nearly right too


def cxcywh_to_xyxy(b):
    cx, cy, w, h = b.unbind(-1)
    return torch.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], -1)


def generalized_iou(a, b):
    """Pairwise GIoU of xyxy boxes a [n,4] and b [m,4] -> [n,m]."""
    area_a = (a[:, 2] - a[:, 0]).clamp(min=0) * (a[:, 3] - a[:, 1]).clamp(min=0)
    area_b = (b[:, 2] - b[:, 0]).clamp(min=0) * (b[:, 3] - b[:, 1]).clamp(min=0)
    lt, rb = torch.max(a[:, None, :2], b[None, :, :2]), torch.min(a[:, None, 2:], b[None, :, 2:])
    inter = (rb - lt).clamp(min=0).prod(-1)
    union = area_a[:, None] + area_b[None] - inter
    iou = inter / union.clamp(min=1e-9)
    lt_c, rb_c = torch.min(a[:, None, :2], b[None, :, :2]), torch.max(a[:, None, 2:], b[None, :, 2:])
    hull = (rb_c - lt_c).clamp(min=0).prod(-1)
    return iou - (hull - union) / hull.clamp(min=1e-9)


@torch.no_grad()
def match(out, targets):
    """Per image: (query indices, target indices) of DETR's matching (cost: -p(class) + 5 L1 - 2 GIoU)."""
    result = []
    prob = out["pred_logits"].softmax(-1)
    for i, t in enumerate(targets):
        if len(t["cls"]) == 0:
            result.append((torch.zeros(0, dtype=torch.int64), torch.zeros(0, dtype=torch.int64)))
            continue
        boxes = out["pred_boxes"][i]
        cost = (-prob[i][:, t["cls"]] + WEIGHTS["l1"] * torch.cdist(boxes, t["box"], p=1)
                - WEIGHTS["giou"] * generalized_iou(cxcywh_to_xyxy(boxes), cxcywh_to_xyxy(t["box"])))
        pairs = assign(cost.tolist())
        result.append((torch.tensor([q for q, _ in pairs], dtype=torch.int64),
                       torch.tensor([g for _, g in pairs], dtype=torch.int64)))
    return result


def soft_angle_targets(bins, n_bins):
    d = (torch.arange(n_bins)[None, :] - bins[:, None]).abs()
    d = torch.minimum(d, n_bins - d).float()
    w = torch.exp(-0.5 * (d / ANGLE_SIGMA_BINS) ** 2)
    return w / w.sum(1, keepdim=True)


def layer_loss(out, targets):
    """Losses of one decoder layer's outputs against the targets (list of per-image dicts of tensors)."""
    indices = match(out, targets)
    logits = out["pred_logits"]
    n_img, n_q, n_cls1 = logits.shape
    target_cls = torch.full((n_img, n_q), n_cls1 - 1, dtype=torch.int64)
    for i, (q, g) in enumerate(indices):
        target_cls[i, q] = targets[i]["cls"][g]
    class_weight = torch.ones(n_cls1)
    class_weight[-1] = NO_OBJECT_WEIGHT
    losses = {"class": F.cross_entropy(logits.reshape(-1, n_cls1), target_cls.reshape(-1), class_weight)}
    img_idx = torch.cat([torch.full_like(q, i) for i, (q, _) in enumerate(indices)])
    q_idx = torch.cat([q for q, _ in indices])
    cat = lambda key: torch.cat([targets[i][key][g] for i, (_, g) in enumerate(indices)])  # noqa: E731
    n_match = max(1, len(q_idx))
    box = out["pred_boxes"][img_idx, q_idx]
    t_box = cat("box")
    losses["l1"] = F.l1_loss(box, t_box, reduction="sum") / n_match
    losses["giou"] = (1 - torch.diag(generalized_iou(cxcywh_to_xyxy(box), cxcywh_to_xyxy(t_box)))).sum() / n_match
    losses["offset"] = F.l1_loss(out["pred_offset"][img_idx, q_idx], cat("offset"), reduction="sum") / n_match
    losses["depth"] = F.l1_loss(out["pred_depth"][img_idx, q_idx, 0], cat("depth"), reduction="sum") / n_match
    losses["size"] = F.l1_loss(out["pred_size"][img_idx, q_idx], cat("size"), reduction="sum") / n_match
    cls = cat("cls")
    keep = ~torch.isin(cls, torch.tensor(SYMMETRIC_CLASSES))
    angle = out["pred_angle"][img_idx, q_idx][keep]
    if len(angle):
        soft = soft_angle_targets(cat("yaw_bin")[keep], angle.shape[1])
        losses["angle"] = -(soft * angle.log_softmax(-1)).sum(1).mean()
    else:
        losses["angle"] = angle.sum()
    return losses


def set_loss(outs, targets):
    """Weighted sum over all decoder layers (the last one and DETR's auxiliary ones); also the last layer's terms."""
    total, last = 0.0, None
    for out in outs:
        terms = layer_loss(out, targets)
        total = total + sum(WEIGHTS[k] * v for k, v in terms.items())
        last = terms
    return total, {k: float(v) for k, v in last.items()}

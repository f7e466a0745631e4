#!/usr/bin/env python3
"""Writes detector parity fixtures: a random ODAM detector, an image and PyTorch's outputs on it.

For each configuration, OUT_DIR/<config>/ gets
  detector.pth  torch.save({"model": state_dict, "epoch": n, "args": argparse.Namespace(...)}), as training does
  image.png     a synthetic RGB picture at exactly the network input size (the C++ side must not resample)
  raw.json      {"pred_logits": Q x (C+1), "pred_boxes": Q x 4, "pred_angle": Q x 30, "pred_offset": Q x 2,
                 "pred_size": Q x 3, "pred_depth": Q x 1, "height": H, "width": W,
                 "config": {"backbone_depth", "enc_layers", "dec_layers", "d_model", "nheads", "ffn",
                            "num_queries", "num_classes" (without no-object), "backbone_width", "dilation"}}
                the last decoder layer's outputs (boxes after the sigmoid, nothing else post-processed),
                computed in float32 from the PNG's pixels; each float is the exact float32 value, printed in full
  raw_fp16_weights.json  the same outputs with every conv and linear weight rounded to fp16

Configurations: full (ResNet-50, 6+6 layers, d 256, 8 heads, FFN 2048, 100 queries, 18+1 classes, 256x341) and
tiny (ResNet-18, 2+2 layers, d 64, 4 heads, FFN 128, 10 queries, 5+1 classes, 96x128), and tiny_dc5 (tiny with DETR's
dilation: layer4 at stride 16). Seeded and deterministic.

Usage: make_detector_fixtures.py OUT_DIR [--configs full,tiny,tiny_dc5]   (Debian's python3-torch)
"""
import argparse
import dataclasses
import json
import os
import sys

import torch
import torchvision

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import odam_detr  # noqa: E402

IMAGE_SIZES = {"full": (256, 341), "tiny": (96, 128), "tiny_dc5": (96, 128)}  # (height, width)
SEEDS = {"full": 1, "tiny": 2, "tiny_dc5": 3}


def synthetic_image(height, width, generator):
    """uint8 H x W x 3: a colour gradient, overlapping flat and shaded rectangles, ellipses and pixel noise."""
    ys = torch.linspace(0, 1, height)[:, None, None]
    xs = torch.linspace(0, 1, width)[None, :, None]
    c0, c1, c2 = (torch.rand(3, generator=generator) for _ in range(3))
    img = c0 * (1 - ys) + c1 * xs + c2 * ys * (1 - xs)
    for _ in range(12):
        h = int(torch.randint(height // 10, height // 2, (1,), generator=generator))
        w = int(torch.randint(width // 10, width // 2, (1,), generator=generator))
        y = int(torch.randint(0, height - h, (1,), generator=generator))
        x = int(torch.randint(0, width - w, (1,), generator=generator))
        colour = torch.rand(3, generator=generator)
        shade = torch.linspace(0.6, 1.0, w)[None, :, None] if torch.rand(1, generator=generator) < 0.5 else 1.0
        img[y:y + h, x:x + w] = colour * shade
    yy, xx = torch.meshgrid(torch.arange(height, dtype=torch.float32), torch.arange(width, dtype=torch.float32),
                            indexing="ij")
    for _ in range(5):
        cy, cx, ry, rx = torch.rand(4, generator=generator).tolist()
        cy, cx, ry, rx = cy * height, cx * width, (0.05 + 0.2 * ry) * height, (0.05 + 0.2 * rx) * width
        inside = ((yy - cy) / ry) ** 2 + ((xx - cx) / rx) ** 2 < 1
        img[inside] = torch.rand(3, generator=generator)
    img = img + 0.06 * torch.randn(img.shape, generator=generator)
    return (img.clamp(0, 1) * 255).round().to(torch.uint8)


def training_args(cfg):
    """The argparse Namespace DETR's training script stores beside the weights (the C++ reader must skip it)."""
    return argparse.Namespace(
        lr=1e-4, lr_backbone=1e-5, batch_size=2, weight_decay=1e-4, epochs=300, lr_drop=200, clip_max_norm=0.1,
        frozen_weights=None, backbone=f"resnet{cfg.backbone_depth}", dilation=cfg.dilation,
        position_embedding="sine",
        enc_layers=cfg.enc_layers, dec_layers=cfg.dec_layers, dim_feedforward=cfg.ffn, hidden_dim=cfg.d_model,
        dropout=0.1, nheads=cfg.nheads, num_queries=cfg.num_queries, num_classes=cfg.num_classes, pre_norm=False,
        masks=False, aux_loss=True, set_cost_class=1, set_cost_bbox=5, set_cost_giou=2, eos_coef=0.1,
        dataset_file="scan2cad", output_dir="", device="cuda", seed=42, resume="", start_epoch=0, eval=False,
        num_workers=2, world_size=1, dist_url="env://", distributed=False)


def write_config(out_dir, name):
    cfg = odam_detr.CONFIGS[name]
    height, width = IMAGE_SIZES[name]
    os.makedirs(out_dir, exist_ok=True)
    generator = torch.Generator().manual_seed(SEEDS[name])

    png = os.path.join(out_dir, "image.png")
    torchvision.io.write_png(synthetic_image(height, width, generator).permute(2, 0, 1).contiguous(), png)
    rgb = torchvision.io.read_image(png).permute(1, 2, 0)  # the pixels the C++ side will decode
    img = odam_detr.preprocess(rgb)

    torch.manual_seed(SEEDS[name])
    model = odam_detr.build(cfg).eval()
    odam_detr.randomize(model, img, generator)
    with torch.no_grad():
        out = model(img)

    # Saved under its final name: torch.save names the archive's top folder after the file ("detector/").
    torch.save({"model": model.state_dict(), "epoch": 49, "args": training_args(cfg)},
               os.path.join(out_dir, "detector.pth"))

    raw = {k: v.tolist() for k, v in out.items()}  # Python floats hold the float32 values exactly
    raw.update(height=height, width=width, config=dataclasses.asdict(cfg))
    with open(os.path.join(out_dir, "raw.json"), "w") as f:
        json.dump(raw, f)

    # The same network with every conv and linear weight rounded to fp16: how far rounding alone
    # moves PyTorch's outputs, the yardstick for odam's fp16-weight option.
    with torch.no_grad():
        for module in model.modules():
            if isinstance(module, (torch.nn.Conv2d, torch.nn.Linear)):
                module.weight.copy_(module.weight.half().float())
            elif isinstance(module, torch.nn.MultiheadAttention):
                module.in_proj_weight.copy_(module.in_proj_weight.half().float())
        rounded = {k: v.tolist() for k, v in model(img).items()}
    with open(os.path.join(out_dir, "raw_fp16_weights.json"), "w") as f:
        json.dump(rounded, f)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out_dir")
    parser.add_argument("--configs", default=",".join(odam_detr.CONFIGS),
                        help="comma-separated subset of: " + ", ".join(odam_detr.CONFIGS))
    args = parser.parse_args()
    names = args.configs.split(",")
    unknown = [n for n in names if n not in odam_detr.CONFIGS]
    if unknown:
        expected = ", ".join(odam_detr.CONFIGS)
        parser.error(f"--configs: unknown configuration {unknown[0]!r} (expected one of {expected})")
    torch.set_num_threads(2)
    for name in names:
        write_config(os.path.join(args.out_dir, name), name)


if __name__ == "__main__":
    main()

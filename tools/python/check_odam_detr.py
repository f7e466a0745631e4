#!/usr/bin/env python3
"""Checks odam_detr.py against independent implementations and the fixtures against the module.

  - state-dict names and shapes of the full model (482 tensors) and the tiny one
  - the sine position encoding against a literal per-element loop, with and without padding
  - one encoder / decoder layer against torch.nn.TransformerEncoderLayer / DecoderLayer (norm_first=False)
  - the backbone against torchvision's ResNet with ordinary BatchNorm2d in eval mode, and the dilated (DC5)
    ResNet-50 against torchvision's
  - the whole forward against a functional re-implementation that reads only the state dict (explicit
    convolutions, batch norm, split in_proj attention with 1/sqrt(d_head), LayerNorm), in float32 and float64;
    the float64 gap is the float32 noise a port should expect
  - the spread of every output over the queries
  - make_detector_fixtures.py: the checkpoint reloads strictly, raw.json is float32-exact and reproduced
    bit for bit from image.png

Usage: check_odam_detr.py [--configs full,tiny,tiny_dc5]   exits 1 on the first failed check.
"""
import argparse
import json
import math
import os
import struct
import sys
import tempfile

import torch
import torch.nn.functional as F
import torchvision

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_detector_fixtures  # noqa: E402
import odam_detr  # noqa: E402


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        sys.exit(1)


def max_diff(a, b):
    return (a.double() - b.double()).abs().max().item()


def check_state_dict():
    sd = odam_detr.build(odam_detr.FULL).state_dict()
    print(f"full state dict: {len(sd)} tensors; the first 20:")
    for name, t in list(sd.items())[:20]:
        print(f"  {name} {tuple(t.shape)}")
    check(len(sd) == 482, "full detector has 482 state-dict tensors")
    check(not any("num_batches_tracked" in k for k in sd), "no num_batches_tracked")
    check(all(t.dtype == torch.float32 for t in sd.values()), "all float32")
    expected = {
        "backbone.0.body.conv1.weight": (64, 3, 7, 7), "backbone.0.body.bn1.running_var": (64,),
        "backbone.0.body.layer1.0.downsample.0.weight": (256, 64, 1, 1),
        "backbone.0.body.layer4.2.conv3.weight": (2048, 512, 1, 1), "backbone.0.body.layer4.2.bn3.bias": (2048,),
        "input_proj.weight": (256, 2048, 1, 1), "input_proj.bias": (256,),
        "transformer.encoder.layers.5.self_attn.in_proj_weight": (768, 256),
        "transformer.encoder.layers.0.self_attn.out_proj.weight": (256, 256),
        "transformer.encoder.layers.0.linear1.weight": (2048, 256),
        "transformer.encoder.layers.0.linear2.weight": (256, 2048),
        "transformer.decoder.layers.5.multihead_attn.in_proj_bias": (768,),
        "transformer.decoder.layers.0.norm3.weight": (256,), "transformer.decoder.norm.bias": (256,),
        "query_embed.weight": (100, 256), "class_embed.weight": (19, 256),
        "bbox_embed.layers.2.weight": (4, 256), "offset_embed.layers.2.weight": (2, 256),
        "angle_embed.layers.2.weight": (30, 256), "size_embed.layers.2.weight": (3, 256),
        "depth_embed.layers.2.weight": (1, 256), "depth_embed.layers.0.weight": (256, 256)}
    bad = [k for k, shape in expected.items() if k not in sd or tuple(sd[k].shape) != shape]
    check(not bad, f"reference key names and shapes ({len(expected)} spot checks) {bad}")
    prefixes = sorted({k.split(".")[0] for k in sd})
    check(prefixes == sorted(["backbone", "input_proj", "transformer", "query_embed", "class_embed", "bbox_embed",
                              "offset_embed", "angle_embed", "size_embed", "depth_embed"]), f"top-level {prefixes}")
    tiny = odam_detr.build(odam_detr.TINY).state_dict()
    print(f"tiny state dict: {len(tiny)} tensors")
    basic = "backbone.0.body.layer1.0.conv3.weight" not in tiny
    check(basic and "backbone.0.body.layer2.0.downsample.0.weight" in tiny, "tiny backbone is BasicBlock ResNet-18")


def literal_position(mask, d):
    """The encoding of one padding mask (h x w, True = pad), element by element in float64."""
    npf = d // 2
    h, w = mask.shape
    valid = [[not bool(mask[i, j]) for j in range(w)] for i in range(h)]
    out = torch.zeros(d, h, w, dtype=torch.float64)
    for i in range(h):
        for j in range(w):
            y = sum(valid[r][j] for r in range(i + 1)) / (sum(valid[r][j] for r in range(h)) + 1e-6) * 2 * math.pi
            x = sum(valid[i][c] for c in range(j + 1)) / (sum(valid[i][c] for c in range(w)) + 1e-6) * 2 * math.pi
            for c in range(npf):
                f = math.sin if c % 2 == 0 else math.cos
                dim_t = 10000 ** (2 * (c // 2) / npf)
                out[c, i, j] = f(y / dim_t)
                out[npf + c, i, j] = f(x / dim_t)
    return out


def check_position():
    pe = odam_detr.PositionEmbeddingSine(128)
    mask = torch.zeros(1, 8, 11, dtype=torch.bool)
    check(max_diff(pe(mask)[0], literal_position(mask[0], 256)) < 2e-6, "position encoding, no padding")
    mask[0, 6:, :] = True
    mask[0, :, 9:] = True
    check(max_diff(pe(mask)[0], literal_position(mask[0], 256)) < 2e-6, "position encoding, padded bottom and right")


def randomize_layer(layer, generator):
    with torch.no_grad():
        for p in layer.parameters():
            p.copy_(torch.randn(p.shape, generator=generator) * (0.5 if p.dim() == 1 else 1 / math.sqrt(p.shape[-1])))


def check_layers():
    g = torch.Generator().manual_seed(3)
    d, h, ffn, s, q = 64, 4, 96, 15, 7
    ours = odam_detr.EncoderLayer(d, h, ffn).eval()
    randomize_layer(ours, g)
    theirs = torch.nn.TransformerEncoderLayer(d, h, ffn, dropout=0.0, norm_first=False).eval()
    theirs.load_state_dict(ours.state_dict())
    src = torch.randn(s, 1, d, generator=g)
    mask = torch.zeros(1, s, dtype=torch.bool)
    mask[0, -3:] = True
    with torch.no_grad():
        diff = max_diff(ours(src, torch.zeros_like(src), mask), theirs(src, src_key_padding_mask=mask))
    check(diff < 1e-5, f"encoder layer == nn.TransformerEncoderLayer with pos = 0 (max diff {diff:.1e})")

    ours = odam_detr.DecoderLayer(d, h, ffn).eval()
    randomize_layer(ours, g)
    theirs = torch.nn.TransformerDecoderLayer(d, h, ffn, dropout=0.0, norm_first=False).eval()
    theirs.load_state_dict(ours.state_dict())
    tgt = torch.randn(q, 1, d, generator=g)
    with torch.no_grad():
        diff = max_diff(ours(tgt, src, torch.zeros_like(src), torch.zeros_like(tgt), mask),
                        theirs(tgt, src, memory_key_padding_mask=mask))
    check(diff < 1e-5, f"decoder layer == nn.TransformerDecoderLayer with pos = query_pos = 0 (max diff {diff:.1e})")


def check_dilation():
    """dilate_last_stage on a built ResNet-50 == torchvision's replace_stride_with_dilation=[False, False, True]."""
    torch.manual_seed(5)
    theirs = torchvision.models.resnet50(weights=None, replace_stride_with_dilation=[False, False, True]).eval()
    ours = odam_detr.Backbone(50, norm_layer=torch.nn.BatchNorm2d, dilation=True).eval()
    ours.body.load_state_dict({k: v for k, v in theirs.state_dict().items() if not k.startswith("fc.")})
    img = torch.randn(1, 3, 64, 96)
    trunk = torch.nn.Sequential(*list(theirs.children())[:-2])
    with torch.no_grad():
        got, want = ours(img), trunk(img)
    check(got.shape == want.shape == (1, 2048, 4, 6) and max_diff(got, want) == 0,
          "dilated ResNet-50 backbone == torchvision's DC5 (stride 16), exactly")


def check_backbone(model, img):
    depth = model.cfg.backbone_depth
    if model.cfg.dilation:  # torchvision cannot dilate BasicBlocks; check_dilation covers Bottleneck
        return
    plain = getattr(torchvision.models, f"resnet{depth}")(weights=None).eval()
    sd = {k[len("backbone.0.body."):]: v for k, v in model.state_dict().items() if k.startswith("backbone.0.body.")}
    missing, unexpected = plain.load_state_dict(sd, strict=False)
    check(not unexpected and all(k.endswith("num_batches_tracked") or k.startswith("fc.") for k in missing),
          f"backbone keys are torchvision ResNet-{depth}'s")
    trunk = torch.nn.Sequential(*list(plain.children())[:-2])
    with torch.no_grad():
        ours = model.backbone[0](img)
        diff = max_diff(ours, trunk(img))
    scale = ours.abs().max().item()
    check(diff < 1e-4 * scale, f"backbone == torchvision resnet{depth} with BatchNorm2d in eval "
          f"(max diff {diff:.1e}, max |feature| {scale:.1f})")


def functional_forward(sd, cfg, img, mask):
    """The detector from its state dict alone, in the dtype of `img`; mask: 1 x H x W, True on padding."""
    sd = {k: v.to(img.dtype) for k, v in sd.items()}
    body = "backbone.0.body."

    def bn(x, p):
        scale = sd[p + ".weight"] / torch.sqrt(sd[p + ".running_var"] + 1e-5)
        return (x - sd[p + ".running_mean"][:, None, None]) * scale[:, None, None] + sd[p + ".bias"][:, None, None]

    def conv(x, p, stride=1, dilation=1):
        w = sd[p + ".weight"]
        return F.conv2d(x, w, sd.get(p + ".bias"), stride, dilation * (w.shape[-1] // 2), dilation)

    x = F.relu(bn(conv(img, body + "conv1", 2), body + "bn1"))
    x = F.max_pool2d(x, 3, 2, 1)
    for stage in range(1, 5):
        n = 0
        while f"{body}layer{stage}.{n}.conv1.weight" in sd:
            p = f"{body}layer{stage}.{n}."
            stride = 2 if stage > 1 and n == 0 else 1  # torchvision puts the stride on conv2 of a bottleneck
            dil = 1
            if cfg.dilation and stage == 4:  # DC5: no stride; 3x3 taps 2 apart after the first block
                stride, dil = 1, 1 if n == 0 else 2
            if p + "conv3.weight" in sd:
                y = F.relu(bn(conv(x, p + "conv1"), p + "bn1"))
                y = F.relu(bn(conv(y, p + "conv2", stride, dil), p + "bn2"))
                y = bn(conv(y, p + "conv3"), p + "bn3")
            else:
                y = F.relu(bn(conv(x, p + "conv1", stride, dil), p + "bn1"))
                y = bn(conv(y, p + "conv2", 1, dil), p + "bn2")
            if p + "downsample.0.weight" in sd:
                x = bn(conv(x, p + "downsample.0", stride), p + "downsample.1")
            x = F.relu(y + x)
            n += 1
    x = conv(x, "input_proj")
    d, h, w = x.shape[1:]
    m = mask[:, None].float()
    m = F.interpolate(m, size=(h, w), mode="nearest")[0, 0] > 0.5
    valid = (~m).to(img.dtype)
    y_embed = valid.cumsum(0) / (valid.cumsum(0)[-1:] + 1e-6) * 2 * math.pi
    x_embed = valid.cumsum(1) / (valid.cumsum(1)[:, -1:] + 1e-6) * 2 * math.pi
    c = torch.arange(d // 2, dtype=img.dtype)
    dim_t = 10000 ** (2 * torch.div(c, 2, rounding_mode="floor") / (d // 2))
    even = (c % 2 == 0)
    py, px = y_embed[..., None] / dim_t, x_embed[..., None] / dim_t
    py = torch.where(even, py.sin(), py.cos())
    px = torch.where(even, px.sin(), px.cos())
    pos = torch.cat([py, px], dim=-1).reshape(h * w, d)
    src = x[0].reshape(d, h * w).t()
    key_pad = m.reshape(h * w)

    def linear(x, p):
        return x @ sd[p + ".weight"].t() + sd[p + ".bias"]

    def norm(x, p):
        mu = x.mean(-1, keepdim=True)
        var = ((x - mu) ** 2).mean(-1, keepdim=True)
        return (x - mu) / torch.sqrt(var + 1e-5) * sd[p + ".weight"] + sd[p + ".bias"]

    def attention(qx, kx, vx, p, pad=None):
        wt, b = sd[p + ".in_proj_weight"], sd[p + ".in_proj_bias"]
        dh = d // cfg.nheads
        q = (qx @ wt[:d].t() + b[:d]).reshape(-1, cfg.nheads, dh).transpose(0, 1) / math.sqrt(dh)
        k = (kx @ wt[d:2 * d].t() + b[d:2 * d]).reshape(-1, cfg.nheads, dh).transpose(0, 1)
        v = (vx @ wt[2 * d:].t() + b[2 * d:]).reshape(-1, cfg.nheads, dh).transpose(0, 1)
        scores = q @ k.transpose(1, 2)
        if pad is not None:
            scores = scores.masked_fill(pad, float("-inf"))
        out = (scores.softmax(-1) @ v).transpose(0, 1).reshape(-1, d)
        return linear(out, p + ".out_proj")

    def ffn(x, p):
        return linear(F.relu(linear(x, p + ".linear1")), p + ".linear2")

    for i in range(cfg.enc_layers):
        p = f"transformer.encoder.layers.{i}"
        src = norm(src + attention(src + pos, src + pos, src, p + ".self_attn", key_pad), p + ".norm1")
        src = norm(src + ffn(src, p), p + ".norm2")
    query_pos = sd["query_embed.weight"]
    tgt = torch.zeros_like(query_pos)
    for i in range(cfg.dec_layers):
        p = f"transformer.decoder.layers.{i}"
        tgt = norm(tgt + attention(tgt + query_pos, tgt + query_pos, tgt, p + ".self_attn"), p + ".norm1")
        tgt = norm(tgt + attention(tgt + query_pos, src + pos, src, p + ".multihead_attn", key_pad), p + ".norm2")
        tgt = norm(tgt + ffn(tgt, p), p + ".norm3")
    hs = norm(tgt, "transformer.decoder.norm")

    def mlp(x, name):
        for i in range(3):
            x = linear(x, f"{name}.layers.{i}")
            x = F.relu(x) if i < 2 else x
        return x

    return {"pred_logits": linear(hs, "class_embed"), "pred_boxes": mlp(hs, "bbox_embed").sigmoid(),
            "pred_angle": mlp(hs, "angle_embed"), "pred_offset": mlp(hs, "offset_embed"),
            "pred_size": mlp(hs, "size_embed"), "pred_depth": mlp(hs, "depth_embed")}


def check_spread(what, out):
    spread = {k: v.std(0).mean().item() for k, v in out.items()}
    # The sigmoid squeezes the boxes (slope <= 1/4), so they get a lower bar.
    ok = all(v > (0.02 if k == "pred_boxes" else 0.1) for k, v in spread.items())
    check(ok, f"{what}: outputs vary over the queries; std over queries, mean over columns: "
          + ", ".join(f"{k[5:]} {v:.3f}" for k, v in spread.items()))


def check_forward(name):
    cfg = odam_detr.CONFIGS[name]
    height, width = make_detector_fixtures.IMAGE_SIZES[name]
    g = torch.Generator().manual_seed(11)
    img = odam_detr.preprocess(make_detector_fixtures.synthetic_image(height, width, g))
    torch.manual_seed(11)
    model = odam_detr.build(cfg).eval()
    odam_detr.randomize(model, img, g)
    sd = model.state_dict()
    check_backbone(model, img)
    no_pad = torch.zeros(1, height, width, dtype=torch.bool)
    with torch.no_grad():
        out = model(img)
        same = model(img, no_pad)
        check(all(torch.equal(out[k], same[k]) for k in out), f"{name}: an all-valid mask changes nothing")
        check(list(out) == list(odam_detr.OUTPUT_KEYS), f"{name}: output keys {list(out)}")
        shapes = {k: tuple(v.shape) for k, v in out.items()}
        q, c = cfg.num_queries, cfg.num_classes + 1
        check(shapes == {"pred_logits": (q, c), "pred_boxes": (q, 4), "pred_angle": (q, 30), "pred_offset": (q, 2),
                         "pred_size": (q, 3), "pred_depth": (q, 1)}, f"{name}: output shapes {shapes}")
        for dtype, tol in ((torch.float32, 1e-4), (torch.float64, 1e-3)):
            ref = functional_forward(sd, cfg, img.to(dtype), no_pad)
            diffs = {k: max_diff(out[k], ref[k]) for k in out}
            check(max(diffs.values()) < tol, f"{name}: forward == functional {str(dtype)[6:]} from the state dict, "
                  "max diff " + ", ".join(f"{k[5:]} {v:.1e}" for k, v in diffs.items()))
        padded = img.clone()
        pad = no_pad.clone()
        pad[:, -40:, :] = True
        pad[:, :, -70:] = True
        padded[:, :, -40:, :] = 0
        padded[:, :, :, -70:] = 0
        diffs = {k: max_diff(v, functional_forward(sd, cfg, padded, pad)[k]) for k, v in model(padded, pad).items()}
        check(max(diffs.values()) < 1e-4, f"{name}: padded forward == functional float32 (max diff "
              f"{max(diffs.values()):.1e})")
        check_spread(f"{name} (seed 11)", out)


def float32_exact(rows):
    return all(struct.unpack("<f", struct.pack("<f", v))[0] == v for row in rows for v in row)


def check_fixtures(names):
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            cfg = odam_detr.CONFIGS[name]
            out_dir = os.path.join(tmp, name)
            make_detector_fixtures.write_config(out_dir, name)
            ckpt = torch.load(os.path.join(out_dir, "detector.pth"))
            check(sorted(ckpt) == ["args", "epoch", "model"] and isinstance(ckpt["args"], argparse.Namespace)
                  and ckpt["args"].nheads == cfg.nheads, f"{name}: detector.pth has model, epoch and args")
            model = odam_detr.build(cfg).eval()
            model.load_state_dict(ckpt["model"], strict=True)
            with open(os.path.join(out_dir, "raw.json")) as f:
                raw = json.load(f)
            height, width = make_detector_fixtures.IMAGE_SIZES[name]
            rgb = torchvision.io.read_image(os.path.join(out_dir, "image.png"))
            check(tuple(rgb.shape) == (3, height, width) and raw["height"] == height and raw["width"] == width,
                  f"{name}: image.png is {width}x{height}")
            check(raw["config"] == {"backbone_depth": cfg.backbone_depth, "enc_layers": cfg.enc_layers,
                                    "dec_layers": cfg.dec_layers, "d_model": cfg.d_model, "nheads": cfg.nheads,
                                    "ffn": cfg.ffn, "num_queries": cfg.num_queries, "num_classes": cfg.num_classes,
                                    "backbone_width": cfg.backbone_width, "dilation": cfg.dilation},
                  f"{name}: raw.json config")
            with torch.no_grad():
                out = model(odam_detr.preprocess(rgb.permute(1, 2, 0)))
            check(all(float32_exact(raw[k]) for k in out), f"{name}: raw.json floats are float32 values")
            check(all(torch.equal(out[k], torch.tensor(raw[k], dtype=torch.float32)) for k in out),
                  f"{name}: reloaded checkpoint on image.png reproduces raw.json bit for bit")
            check_spread(f"{name} fixture", out)
            ref = functional_forward(ckpt["model"], cfg, odam_detr.preprocess(rgb.permute(1, 2, 0)).double(),
                                     torch.zeros(1, height, width, dtype=torch.bool))
            diffs = {k: max_diff(out[k], ref[k]) for k in out}
            check(max(diffs.values()) < 1e-3, f"{name} fixture: raw.json against float64, max diff "
                  + ", ".join(f"{k[5:]} {v:.1e}" for k, v in diffs.items()))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--configs", default=",".join(odam_detr.CONFIGS))
    names = parser.parse_args().configs.split(",")
    torch.set_num_threads(2)
    check_state_dict()
    check_position()
    check_layers()
    check_dilation()
    for name in names:
        check_forward(name)
    check_fixtures(names)


if __name__ == "__main__":
    main()

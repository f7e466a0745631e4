"""The detector for training: odam_detr.Detector with trainable batch norm, a batched forward that returns every
decoder layer's outputs (for DETR's auxiliary losses), and the export to a checkpoint the C++ loader reads."""
import argparse
import os
import sys

import torch
from torch import nn
from torchvision.ops.misc import FrozenBatchNorm2d

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import odam_detr  # noqa: E402

# The bundled default: a narrow ResNet-18 (stem 32), d 128, 3+3 layers, FFN 512, 4 heads, 30 queries, 8 classes.
DEFAULT = odam_detr.Config(backbone_depth=18, backbone_width=32, enc_layers=3, dec_layers=3, d_model=128, nheads=4,
                           ffn=512, num_queries=30, num_classes=8)
MEAN = torch.tensor(odam_detr.IMAGENET_MEAN).view(1, 3, 1, 1)
STD = torch.tensor(odam_detr.IMAGENET_STD).view(1, 3, 1, 1)


def build(cfg=DEFAULT):
    model = odam_detr.Detector(cfg, norm_layer=nn.BatchNorm2d)
    with torch.no_grad():  # start the 3D heads near typical values so early steps go to shape, not offset
        model.depth_embed.layers[2].bias.fill_(2.5)
        model.size_embed.layers[2].bias.fill_(0.7)
    model.backbone.to(memory_format=torch.channels_last)
    return model


def normalise(images_nhwc_uint8):
    """uint8 NHWC -> normalised float NCHW in channels_last memory order (oneDNN's fast convolution path on CPU)."""
    x = images_nhwc_uint8.permute(0, 3, 1, 2).float().div(255)
    return ((x - MEAN) / STD).contiguous(memory_format=torch.channels_last)


def forward_all_layers(model, img):
    """img: normalised N x 3 x H x W. Returns a list (one per decoder layer, last last) of dicts of N x Q x n."""
    feat = model.backbone[0](img)
    n, _, h, w = feat.shape
    mask = torch.zeros(n, h, w, dtype=torch.bool)
    src = model.input_proj(feat).flatten(2).permute(2, 0, 1)
    pos = model.position(mask).flatten(2).permute(2, 0, 1)
    tr = model.transformer
    memory = src
    for layer in tr.encoder.layers:
        memory = layer(memory, pos)
    query_pos = model.query_embed.weight[:, None, :].expand(-1, n, -1)
    tgt = torch.zeros_like(query_pos)
    outs = []
    for layer in tr.decoder.layers:
        tgt = layer(tgt, memory, pos, query_pos)
        hs = tr.decoder.norm(tgt).transpose(0, 1)  # N x Q x d
        out = {"pred_logits": model.class_embed(hs)}
        for name, key, _ in odam_detr.HEADS:
            out[key] = getattr(model, name)(hs)
        out["pred_boxes"] = out["pred_boxes"].sigmoid()
        outs.append(out)
    return outs


class AllLayers(nn.Module):
    """forward_all_layers as a module's forward, for DistributedDataParallel (which syncs gradients of forward)."""

    def __init__(self, model):
        super().__init__()
        self.model = model

    def forward(self, img):
        return forward_all_layers(self.model, img)


def frozen_state_dict(model):
    """The state dict with BatchNorm2d turned into FrozenBatchNorm2d's keys (no num_batches_tracked), float32."""
    return {k: v.detach().float().clone() for k, v in model.state_dict().items()
            if not k.endswith("num_batches_tracked")}


def export(model, path, epoch, meta, fp16=False):
    """Writes {"model", "args", "epoch", "odam_meta"} as the released checkpoints are written; `args` is an
    argparse.Namespace carrying nheads for the C++ loader."""
    cfg = model.cfg
    sd = frozen_state_dict(model)
    if fp16:
        sd = {k: v.half() for k, v in sd.items()}
    args = argparse.Namespace(nheads=cfg.nheads, enc_layers=cfg.enc_layers, dec_layers=cfg.dec_layers,
                              hidden_dim=cfg.d_model, dim_feedforward=cfg.ffn, num_queries=cfg.num_queries,
                              backbone=f"resnet{cfg.backbone_depth}", backbone_width=cfg.backbone_width,
                              dilation=cfg.dilation, num_classes=cfg.num_classes)
    tmp = path + ".tmp"
    torch.save({"model": sd, "args": args, "epoch": epoch, "odam_meta": meta}, tmp)
    os.replace(tmp, path)


def load_exported(path):
    """An exported checkpoint as odam_detr.Detector (frozen batch norm), in eval mode, float32."""
    ck = torch.load(path, map_location="cpu")
    a = ck["args"]
    cfg = odam_detr.Config(backbone_depth=int(a.backbone[len("resnet"):]), backbone_width=a.backbone_width,
                           enc_layers=a.enc_layers, dec_layers=a.dec_layers, d_model=a.hidden_dim, nheads=a.nheads,
                           ffn=a.dim_feedforward, num_queries=a.num_queries, num_classes=a.num_classes,
                           dilation=getattr(a, "dilation", False))
    model = odam_detr.Detector(cfg, norm_layer=FrozenBatchNorm2d)
    model.load_state_dict({k: v.float() for k, v in ck["model"].items()}, strict=True)
    model.eval()
    return model, ck

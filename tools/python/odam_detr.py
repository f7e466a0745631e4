"""ODAM's detector in PyTorch: DETR (ResNet + post-norm transformer) with five per-query heads.

The modules and their registration order reproduce the state-dict names of the authors' released
detector.pth (docs/released-code.md, "Detector: DETR with 3D heads"), so a released
checkpoint loads with load_state_dict(strict=True) and a state dict written here reads like one.

  model = Detector(FULL); model.eval()
  out = model(preprocess(rgb_uint8_hwc))   # dict of [Q, n] tensors, see OUTPUT_KEYS
"""
import dataclasses
import math

import torch
import torch.nn.functional as F
import torchvision
from torch import nn
from torchvision.models._utils import IntermediateLayerGetter
from torchvision.models.resnet import BasicBlock, Bottleneck
from torchvision.ops.misc import FrozenBatchNorm2d

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)

# Per-query heads besides class_embed: (module name, output key, width).
HEADS = (("bbox_embed", "pred_boxes", 4), ("offset_embed", "pred_offset", 2), ("angle_embed", "pred_angle", 30),
         ("size_embed", "pred_size", 3), ("depth_embed", "pred_depth", 1))
OUTPUT_KEYS = ("pred_logits", "pred_boxes", "pred_angle", "pred_offset", "pred_size", "pred_depth")
FULL_STATE_DICT_TENSORS = 482


@dataclasses.dataclass(frozen=True)
class Config:
    backbone_depth: int = 50
    enc_layers: int = 6
    dec_layers: int = 6
    d_model: int = 256
    nheads: int = 8
    ffn: int = 2048
    num_queries: int = 100
    num_classes: int = 18  # object classes; class_embed has one more row, for no-object
    backbone_width: int = 64  # stem channels; the four stages have 1, 2, 4, 8 times as many (64: torchvision's)
    dilation: bool = False  # DETR's --dilation (DC5): layer4 at stride 16, see dilate_last_stage


FULL = Config()
TINY = Config(backbone_depth=18, enc_layers=2, dec_layers=2, d_model=64, nheads=4, ffn=128, num_queries=10,
              num_classes=5)
TINY_DC5 = dataclasses.replace(TINY, dilation=True)
CONFIGS = {"full": FULL, "tiny": TINY, "tiny_dc5": TINY_DC5}


def preprocess(rgb):
    """RGB uint8 HxWx3 (tensor or array) -> normalized float32 1x3xHxW, as DETR's ToTensor + Normalize (no resize)."""
    x = torch.as_tensor(rgb).permute(2, 0, 1).float().div(255)
    mean = torch.tensor(IMAGENET_MEAN, dtype=torch.float32)[:, None, None]
    std = torch.tensor(IMAGENET_STD, dtype=torch.float32)[:, None, None]
    return ((x - mean) / std)[None]


def narrow_resnet(depth, width, norm_layer):
    """A BasicBlock ResNet (18 or 34) with stem `width` and stages width x (1, 2, 4, 8), with torchvision's
    module names (conv1, bn1, layer1..4.N.{conv1,bn1,conv2,bn2,downsample.0,downsample.1})."""
    blocks = {18: (2, 2, 2, 2), 34: (3, 4, 6, 3)}[depth]
    net = nn.Module()
    net.conv1 = nn.Conv2d(3, width, kernel_size=7, stride=2, padding=3, bias=False)
    net.bn1 = norm_layer(width)
    net.relu = nn.ReLU(inplace=True)
    net.maxpool = nn.MaxPool2d(kernel_size=3, stride=2, padding=1)
    inplanes = width
    for i, n in enumerate(blocks):
        planes, stride = width * 2 ** i, 1 if i == 0 else 2
        layers = []
        for b in range(n):
            down = None
            if b == 0 and (stride != 1 or inplanes != planes):
                down = nn.Sequential(nn.Conv2d(inplanes, planes, 1, stride=stride, bias=False), norm_layer(planes))
            layers.append(BasicBlock(inplanes, planes, stride if b == 0 else 1, down, norm_layer=norm_layer))
            inplanes = planes
        setattr(net, f"layer{i + 1}", nn.Sequential(*layers))
    return net, inplanes


def dilate_last_stage(layer4):
    """DETR's DC5 on a built layer4: its stride-2 convolutions get stride 1, and every 3x3 convolution of the
    blocks after the first gets dilation 2 (padding 2), so the output is at stride 16 with the receptive field kept.

    This is torchvision's replace_stride_with_dilation=[False, False, True] for Bottleneck blocks (whose first block
    keeps dilation 1), applied the same way to BasicBlock's two 3x3 convolutions, which torchvision refuses to dilate.
    No weight changes shape, so a stride-32 checkpoint loads into a dilated model."""
    for b, block in enumerate(layer4):
        for conv in block.modules():
            if not isinstance(conv, nn.Conv2d):
                continue
            conv.stride = (1, 1)
            if conv.kernel_size == (3, 3) and b > 0:
                conv.dilation, conv.padding = (2, 2), (2, 2)


class Backbone(nn.Module):
    """torchvision ResNet up to layer4 (stride 32, or 16 with dilation) with frozen batch norm; held as `body`.

    width != 64 gives a narrow BasicBlock ResNet with the same key names (norm_layer: BatchNorm2d to train one)."""

    def __init__(self, depth, width=64, norm_layer=FrozenBatchNorm2d, dilation=False):
        super().__init__()
        if width == 64:
            resnet = getattr(torchvision.models, f"resnet{depth}")(
                weights=None, replace_stride_with_dilation=[False, False, False], norm_layer=norm_layer)
            self.num_channels = 512 if depth in (18, 34) else 2048
        else:
            resnet, self.num_channels = narrow_resnet(depth, width, norm_layer)
        if dilation:
            dilate_last_stage(resnet.layer4)
        self.body = IntermediateLayerGetter(resnet, return_layers={"layer4": "0"})

    def forward(self, x):
        return self.body(x)["0"]


class PositionEmbeddingSine(nn.Module):
    """DETR's sine encoding: channels [pos_y, pos_x], each d/2 features, sin on even and cos on odd ones."""

    def __init__(self, num_pos_feats, temperature=10000, scale=2 * math.pi):
        super().__init__()
        self.num_pos_feats = num_pos_feats
        self.temperature = temperature
        self.scale = scale

    def forward(self, mask):
        """mask: N x H x W bool, True on padding. Returns N x 2*num_pos_feats x H x W."""
        not_mask = ~mask
        y_embed = not_mask.cumsum(1, dtype=torch.float32)
        x_embed = not_mask.cumsum(2, dtype=torch.float32)
        eps = 1e-6
        y_embed = y_embed / (y_embed[:, -1:, :] + eps) * self.scale
        x_embed = x_embed / (x_embed[:, :, -1:] + eps) * self.scale
        dim_t = torch.arange(self.num_pos_feats, dtype=torch.float32, device=mask.device)
        dim_t = self.temperature ** (2 * (dim_t // 2) / self.num_pos_feats)
        pos_x = x_embed[:, :, :, None] / dim_t
        pos_y = y_embed[:, :, :, None] / dim_t
        pos_x = torch.stack((pos_x[:, :, :, 0::2].sin(), pos_x[:, :, :, 1::2].cos()), dim=4).flatten(3)
        pos_y = torch.stack((pos_y[:, :, :, 0::2].sin(), pos_y[:, :, :, 1::2].cos()), dim=4).flatten(3)
        return torch.cat((pos_y, pos_x), dim=3).permute(0, 3, 1, 2)


class EncoderLayer(nn.Module):
    """Post-norm: q = k = src + pos, v = src."""

    def __init__(self, d_model, nheads, ffn):
        super().__init__()
        self.self_attn = nn.MultiheadAttention(d_model, nheads, dropout=0.0)
        self.linear1 = nn.Linear(d_model, ffn)
        self.linear2 = nn.Linear(ffn, d_model)
        self.norm1 = nn.LayerNorm(d_model)
        self.norm2 = nn.LayerNorm(d_model)

    def forward(self, src, pos, key_padding_mask=None):
        q = k = src + pos
        src = self.norm1(src + self.self_attn(q, k, src, key_padding_mask=key_padding_mask, need_weights=False)[0])
        return self.norm2(src + self.linear2(F.relu(self.linear1(src))))


class DecoderLayer(nn.Module):
    """Post-norm: self-attention over the queries, cross-attention to the memory, FFN."""

    def __init__(self, d_model, nheads, ffn):
        super().__init__()
        self.self_attn = nn.MultiheadAttention(d_model, nheads, dropout=0.0)
        self.multihead_attn = nn.MultiheadAttention(d_model, nheads, dropout=0.0)
        self.linear1 = nn.Linear(d_model, ffn)
        self.linear2 = nn.Linear(ffn, d_model)
        self.norm1 = nn.LayerNorm(d_model)
        self.norm2 = nn.LayerNorm(d_model)
        self.norm3 = nn.LayerNorm(d_model)

    def forward(self, tgt, memory, pos, query_pos, memory_key_padding_mask=None):
        q = k = tgt + query_pos
        tgt = self.norm1(tgt + self.self_attn(q, k, tgt, need_weights=False)[0])
        attn = self.multihead_attn(tgt + query_pos, memory + pos, memory, key_padding_mask=memory_key_padding_mask,
                                   need_weights=False)[0]
        tgt = self.norm2(tgt + attn)
        return self.norm3(tgt + self.linear2(F.relu(self.linear1(tgt))))


class Encoder(nn.Module):
    def __init__(self, cfg):
        super().__init__()
        self.layers = nn.ModuleList(EncoderLayer(cfg.d_model, cfg.nheads, cfg.ffn) for _ in range(cfg.enc_layers))

    def forward(self, src, pos, key_padding_mask):
        for layer in self.layers:
            src = layer(src, pos, key_padding_mask)
        return src


class Decoder(nn.Module):
    def __init__(self, cfg):
        super().__init__()
        self.layers = nn.ModuleList(DecoderLayer(cfg.d_model, cfg.nheads, cfg.ffn) for _ in range(cfg.dec_layers))
        self.norm = nn.LayerNorm(cfg.d_model)

    def forward(self, tgt, memory, pos, query_pos, memory_key_padding_mask):
        for layer in self.layers:
            tgt = layer(tgt, memory, pos, query_pos, memory_key_padding_mask)
        return self.norm(tgt)


class Transformer(nn.Module):
    def __init__(self, cfg):
        super().__init__()
        self.encoder = Encoder(cfg)
        self.decoder = Decoder(cfg)
        for p in self.parameters():  # DETR's _reset_parameters
            if p.dim() > 1:
                nn.init.xavier_uniform_(p)

    def forward(self, src, mask, query_embed, pos):
        """src, pos: 1 x d x h x w; mask: 1 x h x w; query_embed: Q x d. Returns Q x d (last decoder layer)."""
        src = src.flatten(2).permute(2, 0, 1)  # (h*w, 1, d), sequence first as nn.MultiheadAttention wants
        pos = pos.flatten(2).permute(2, 0, 1)
        mask = mask.flatten(1)
        query_pos = query_embed[:, None, :]
        memory = self.encoder(src, pos, mask)
        return self.decoder(torch.zeros_like(query_pos), memory, pos, query_pos, mask)[:, 0]


class MLP(nn.Module):
    """DETR's MLP: Linear layers with ReLU between them and none after the last."""

    def __init__(self, input_dim, hidden_dim, output_dim, num_layers):
        super().__init__()
        dims = [hidden_dim] * (num_layers - 1)
        self.layers = nn.ModuleList(nn.Linear(n, k) for n, k in zip([input_dim] + dims, dims + [output_dim]))

    def forward(self, x):
        for i, layer in enumerate(self.layers):
            x = layer(x)
            if i < len(self.layers) - 1:
                x = F.relu(x)
        return x


class Detector(nn.Module):
    # Registration order follows DETR's (transformer, class/bbox heads, query_embed, input_proj, backbone), so a
    # saved state dict lists its keys in the same order as a DETR checkpoint.
    def __init__(self, cfg, norm_layer=FrozenBatchNorm2d):
        super().__init__()
        self.cfg = cfg
        d = cfg.d_model
        self.transformer = Transformer(cfg)
        self.class_embed = nn.Linear(d, cfg.num_classes + 1)
        for name, _, width in HEADS:
            setattr(self, name, MLP(d, d, width, 3))
        self.query_embed = nn.Embedding(cfg.num_queries, d)
        backbone = Backbone(cfg.backbone_depth, cfg.backbone_width, norm_layer, cfg.dilation)
        self.input_proj = nn.Conv2d(backbone.num_channels, d, kernel_size=1)
        # "backbone.0.": DETR's Joiner holds the backbone as .0 and its weightless position encoding as .1
        self.backbone = nn.Sequential(backbone)
        self.position = PositionEmbeddingSine(d // 2)

    def forward(self, img, mask=None):
        """img: normalized 1x3xHxW; mask: optional 1xHxW bool, True on padded pixels.

        Returns the last decoder layer's per-query outputs, batch dimension dropped, before post-processing."""
        if img.dim() != 4 or img.shape[0] != 1 or img.shape[1] != 3:
            raise ValueError(f"expected a 1x3xHxW image, got {tuple(img.shape)}")
        if mask is None:
            mask = torch.zeros(img.shape[0], img.shape[2], img.shape[3], dtype=torch.bool, device=img.device)
        feat = self.backbone[0](img)
        mask = F.interpolate(mask[None].float(), size=feat.shape[-2:]).to(torch.bool)[0]  # nearest, as DETR
        hs = self.transformer(self.input_proj(feat), mask, self.query_embed.weight, self.position(mask))
        out = {"pred_logits": self.class_embed(hs)}
        for name, key, _ in HEADS:
            out[key] = getattr(self, name)(hs)
        out["pred_boxes"] = out["pred_boxes"].sigmoid()
        return {k: out[k] for k in OUTPUT_KEYS}


def build(cfg):
    model = Detector(cfg)
    n = len(model.state_dict())
    if cfg == FULL and n != FULL_STATE_DICT_TENSORS:
        raise AssertionError(f"full detector has {n} state-dict tensors, expected {FULL_STATE_DICT_TENSORS}")
    return model


@torch.no_grad()
def randomize(model, img, generator):
    """Random weights whose activations stay informative on `img` (a normalized 1x3xHxW tensor).

    - Backbone: a random ResNet under frozen batch norm with unit statistics collapses to nearly constant
      features, so each BN takes its running statistics from its own input on `img` (calibrated in forward
      order, so every BN sees calibrated layers upstream), with a random affine part.
    - Transformer: DETR's xavier init averages everything out (the encoder smooths the tokens towards one
      another and the decoder's queries come out nearly equal), so attention is sharpened (q, k rows x3),
      encoder attention damped (v, out x0.5) and decoder cross-attention strengthened (v, out x2).
    - Heads: unit-gain init, so outputs are O(1) and the box sigmoid is not flat.
    - Biases and LayerNorm parameters, zero or one by default, are random so that parity tests exercise them.
    """
    def uniform(t, lo, hi):
        t.copy_(torch.rand(t.shape, generator=generator) * (hi - lo) + lo)

    bns = [m for m in model.backbone.modules() if isinstance(m, FrozenBatchNorm2d)]
    for bn in bns:
        uniform(bn.weight, 0.5, 1.5)
        uniform(bn.bias, -0.1, 0.1)
    for block in model.backbone.modules():
        # Small gains closing each residual branch, as in trained ResNets; with unit gains the random network is
        # chaotic and float32 rounding grows ~10x more through ResNet-50, which would loosen parity tolerances.
        if isinstance(block, (Bottleneck, BasicBlock)):
            uniform((block.bn3 if isinstance(block, Bottleneck) else block.bn2).weight, 0.1, 0.5)

    def calibrate(bn, inputs):
        x = inputs[0]
        bn.running_mean.copy_(x.mean(dim=(0, 2, 3)))
        bn.running_var.copy_(x.var(dim=(0, 2, 3), unbiased=False))

    hooks = [bn.register_forward_pre_hook(calibrate) for bn in bns]
    try:
        model.backbone(img)
    finally:
        for h in hooks:
            h.remove()

    d = model.cfg.d_model
    for name, m in model.transformer.named_modules():
        if isinstance(m, nn.MultiheadAttention):
            m.in_proj_weight[:2 * d] *= 3
            vo = 0.5 if name.startswith("encoder.") else 2.0 if name.endswith("multihead_attn") else 1.0
            m.in_proj_weight[2 * d:] *= vo
            m.out_proj.weight *= vo
            uniform(m.in_proj_bias, -0.2, 0.2)
            uniform(m.out_proj.bias, -0.2, 0.2)
        elif isinstance(m, nn.LayerNorm):
            uniform(m.weight, 0.5, 1.5)
            uniform(m.bias, -0.2, 0.2)
        elif isinstance(m, nn.Linear):
            uniform(m.bias, -0.2, 0.2)

    heads = [[model.class_embed]] + [getattr(model, name).layers for name, _, _ in HEADS]
    for layers in heads:
        for i, layer in enumerate(layers):
            gain = 2.0 if i < len(layers) - 1 else 1.0  # ReLU halves the second moment of the hidden layers
            layer.weight.copy_(torch.randn(layer.weight.shape, generator=generator)
                               * math.sqrt(gain / layer.in_features))
            uniform(layer.bias, -0.2, 0.2)

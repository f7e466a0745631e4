"""ODAM's associator in PyTorch: SuperGlue's attentional GNN with Sinkhorn, matching map objects (tracks) to the
detections of the current frame.

Module names reproduce the state-dict names of the released associator.pth (127 tensors at the defaults; see
docs/released-code.md, "Associator: attentional GNN with Sinkhorn"):
  bin_score, encoder.{0,2}, fuser.layers.N.*, gnn.layers.N.attn.{merge,proj.0..2}, gnn.layers.N.mlp.{0,2},
  final_proj.

  model = Associator(load_config(yaml_path)); model.eval()
  log_assignment = model(window_tracks(tracks), torch.tensor(detections))   # (m+1) x (n+1), n at most 30
  matches = decide(log_assignment, model.config["match_threshold"])          # track index or -1 per detection
"""
import copy
import math
import os

import torch
from torch import nn

OBS_DIM = 79   # [frame_id, class, box(4), dim(3), t_co(3), sin, cos, score, code(64)]
WINDOW = 100   # observations of a track the fuser sees
PAD = -1.0     # value of every entry of a padding row, frame id included
HEADS = 4      # SuperGlue's MultiHeadedAttention is always built with 4 heads
MAX_DETECTIONS = 30  # the released _collater's detection columns

DEFAULTS = {
    "descriptor_dim": 256,
    "keypoint_encoder": [256],
    "GNN_layers": ["self", "cross"] * 4,
    "self_GNN_layers": ["self"] * 2,
    "sinkhorn_iterations": 100,
    "match_threshold": 0.1,
}
DEFAULT_STATE_DICT_TENSORS = 127


def load_config(path=None):
    """The associator's settings from an ODAM-style YAML (keys at top level or under any mapping), over DEFAULTS."""
    config = copy.deepcopy(DEFAULTS)
    if path is None:
        return config
    import yaml

    def find(node):
        if isinstance(node, dict):
            for k, v in node.items():
                if k in DEFAULTS:
                    config[k] = v
                else:
                    find(v)

    with open(path) as f:
        find(yaml.safe_load(f))
    return config


BUNDLED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets")


def add_trained_args(parser):
    """--weights and --config of a trained associator, the bundled one by default (load_trained reads them)."""
    parser.add_argument("--weights", default=os.path.join(BUNDLED, "associator.pth"))
    parser.add_argument("--config", default=os.path.join(BUNDLED, "associator.yaml"))


def load_trained(weights, config_path):
    """A trained associator ({"model": state_dict}, as train_associator.py and assets/associator.pth hold it) with its
    YAML config, in eval mode, over packed windows (the padded ones' scores to rounding)."""
    model = Associator(load_config(config_path)).eval()
    model.load_state_dict(torch.load(weights, map_location="cpu", weights_only=False)["model"])
    model.packed = True
    return model


def window_tracks(tracks):
    """Tracks (lists of 79-value observations) -> float32 [m, WINDOW, 79]: each track's last WINDOW observations,
    followed by rows of PAD when it has fewer. The order of the padding rows does not matter: the fuser has no
    position other than the frame id, and the pool averages."""
    out = torch.full((len(tracks), WINDOW, OBS_DIM), PAD, dtype=torch.float32)
    for i, track in enumerate(tracks):
        rows = torch.as_tensor(track, dtype=torch.float32).reshape(-1, OBS_DIM)[-WINDOW:]
        out[i, :len(rows)] = rows
    return out


def collate_detections(detections):
    """[n, 79] detections -> ([79, MAX_DETECTIONS], kept) as the released _collater builds them: the first
    MAX_DETECTIONS detections as columns, then columns of PAD (frame id included) up to MAX_DETECTIONS."""
    dets = torch.as_tensor(detections).reshape(-1, OBS_DIM)[:MAX_DETECTIONS]
    columns = torch.full((OBS_DIM, MAX_DETECTIONS), PAD, dtype=dets.dtype, device=dets.device)
    columns[:, :len(dets)] = dets.t()
    return columns, len(dets)


def MLP(channels):
    """Conv1d (kernel 1) layers with ReLU between them; no batch norm (keys .0, .2, ...)."""
    layers = []
    for i in range(1, len(channels)):
        layers.append(nn.Conv1d(channels[i - 1], channels[i], kernel_size=1, bias=True))
        if i < len(channels) - 1:
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


def frame_encoding(frame_ids, dim):
    """[..., L] frame ids -> [..., dim, L]: sin on even channels, cos on odd, div_term = exp(-ln(10000) 2i / dim)."""
    div_term = torch.exp(torch.arange(0, dim, 2, dtype=frame_ids.dtype, device=frame_ids.device) *
                         (-math.log(10000.0) / dim))
    angle = frame_ids[..., None] * div_term
    pe = torch.stack([torch.sin(angle), torch.cos(angle)], dim=-1).flatten(-2)
    return pe.transpose(-1, -2)


def attention(query, key, value, key_bias=None):
    """key_bias [b, M]: added to every query's logit of that key (log multiplicities, packed_track_descriptors)."""
    dim = query.shape[1]
    scores = torch.einsum("bdhn,bdhm->bhnm", query, key) / dim ** .5
    if key_bias is not None:
        scores = scores + key_bias[:, None, None, :]
    prob = torch.nn.functional.softmax(scores, dim=-1)
    return torch.einsum("bhnm,bdhm->bdhn", prob, value)


class MultiHeadedAttention(nn.Module):
    def __init__(self, num_heads, d_model):
        super().__init__()
        assert d_model % num_heads == 0
        self.dim = d_model // num_heads
        self.num_heads = num_heads
        self.merge = nn.Conv1d(d_model, d_model, kernel_size=1)
        self.proj = nn.ModuleList([copy.deepcopy(self.merge) for _ in range(3)])

    def forward(self, query, key, value, key_bias=None):
        b = query.size(0)
        # view(dim, heads): channel c belongs to head c % heads.
        query, key, value = [l(x).view(b, self.dim, self.num_heads, -1)
                             for l, x in zip(self.proj, (query, key, value))]
        x = attention(query, key, value, key_bias)
        return self.merge(x.contiguous().view(b, self.dim * self.num_heads, -1))


class AttentionalPropagation(nn.Module):
    def __init__(self, feature_dim, num_heads):
        super().__init__()
        self.attn = MultiHeadedAttention(num_heads, feature_dim)
        self.mlp = MLP([feature_dim * 2, feature_dim * 2, feature_dim])
        nn.init.constant_(self.mlp[-1].bias, 0.0)

    def forward(self, x, source, key_bias=None):
        message = self.attn(x, source, source, key_bias)
        return self.mlp(torch.cat([x, message], dim=1))


class AttentionalGNN(nn.Module):
    def __init__(self, feature_dim, layer_names):
        super().__init__()
        self.layers = nn.ModuleList([AttentionalPropagation(feature_dim, HEADS) for _ in layer_names])
        self.names = list(layer_names)

    def forward(self, desc0, desc1):
        for layer, name in zip(self.layers, self.names):
            src0, src1 = (desc1, desc0) if name == "cross" else (desc0, desc1)
            delta0, delta1 = layer(desc0, src0), layer(desc1, src1)  # both from the old descriptors
            desc0, desc1 = desc0 + delta0, desc1 + delta1
        return desc0, desc1

    def self_only(self, desc, key_bias=None):
        """The fuser: self layers over one batch of sequences."""
        for layer in self.layers:
            desc = desc + layer(desc, desc, key_bias)
        return desc


def log_sinkhorn_iterations(Z, log_mu, log_nu, iters):
    u, v = torch.zeros_like(log_mu), torch.zeros_like(log_nu)
    for _ in range(iters):
        u = log_mu - torch.logsumexp(Z + v.unsqueeze(1), dim=2)
        v = log_nu - torch.logsumexp(Z + u.unsqueeze(2), dim=1)
    return Z + u.unsqueeze(2) + v.unsqueeze(1)


def log_optimal_transport(scores, alpha, iters):
    b, m, n = scores.shape
    one = scores.new_tensor(1)
    ms, ns = (m * one).to(scores), (n * one).to(scores)
    bins0 = alpha.expand(b, m, 1)
    bins1 = alpha.expand(b, 1, n)
    alpha = alpha.expand(b, 1, 1)
    couplings = torch.cat([torch.cat([scores, bins0], -1), torch.cat([bins1, alpha], -1)], 1)
    norm = -(ms + ns).log()
    log_mu = torch.cat([norm.expand(m), ns.log()[None] + norm])
    log_nu = torch.cat([norm.expand(n), ms.log()[None] + norm])
    log_mu, log_nu = log_mu[None].expand(b, -1), log_nu[None].expand(b, -1)
    Z = log_sinkhorn_iterations(couplings, log_mu, log_nu, iters)
    return Z - norm  # probabilities times m + n


class Associator(nn.Module):
    def __init__(self, config=None):
        super().__init__()
        self.config = {**DEFAULTS, **(config or {})}
        d = self.config["descriptor_dim"]
        if any(n != "self" for n in self.config["self_GNN_layers"]):
            raise ValueError("self_GNN_layers: the fuser has only 'self' layers")
        if any(n not in ("self", "cross") for n in self.config["GNN_layers"]):
            raise ValueError("GNN_layers: each layer is 'self' or 'cross'")
        self.encoder = MLP([OBS_DIM - 1] + list(self.config["keypoint_encoder"]) + [d])
        nn.init.constant_(self.encoder[-1].bias, 0.0)
        self.fuser = AttentionalGNN(d, self.config["self_GNN_layers"])
        self.gnn = AttentionalGNN(d, self.config["GNN_layers"])
        self.final_proj = nn.Conv1d(d, d, kernel_size=1, bias=True)
        self.register_parameter("bin_score", nn.Parameter(torch.tensor(1.)))
        self.packed = False  # True: the same descriptors without the padding's work (packed_track_descriptors)

    def embed(self, obs):
        """[B, L, 79] -> [B, d, L]: encoder(values 1..78) + frame_encoding(value 0)."""
        d = self.config["descriptor_dim"]
        return self.encoder(obs[..., 1:].transpose(1, 2)) + frame_encoding(obs[..., 0], d)

    def scores(self, tracks, detections):
        """tracks [m, WINDOW, 79] (window_tracks), detections [n, 79] -> the [1, m, min(n, 30)] scores before
        Sinkhorn. As released, the detections are collated to 30 columns and the padding columns take part, unmasked,
        in every layer; only the real columns' scores are kept."""
        d = self.config["descriptor_dim"]
        columns, n = collate_detections(detections)
        desc0 = self.track_descriptors(tracks)                          # [m, d]
        desc0 = desc0.t()[None]                                         # [1, d, m]
        desc1 = self.embed(columns.t()[None])                           # [1, d, 30]
        desc0, desc1 = self.gnn(desc0, desc1)
        mdesc0, mdesc1 = self.final_proj(desc0), self.final_proj(desc1)
        return torch.einsum("bdn,bdm->bnm", mdesc0, mdesc1)[:, :, :n] / d ** .5

    def track_descriptors(self, tracks):
        """[m, WINDOW, 79] windows -> [m, d]: the fuser over each window, then the mean over its rows."""
        if not self.packed:
            return self.fuser.self_only(self.embed(tracks)).mean(dim=2)
        return packed_track_descriptors(self, tracks)

    def forward(self, tracks, detections):
        """tracks [m, WINDOW, 79] (window_tracks), detections [n, 79] -> log assignment [(m+1), (min(n, 30)+1)]:
        detections past the 30th are not seen."""
        scores = self.scores(tracks, detections)
        return log_optimal_transport(scores, self.bin_score, self.config["sinkhorn_iterations"])[0]


PACK_BOUNDS = (1, 2, 4, 8, 16, 32, 64, WINDOW)


def packed_track_descriptors(model, tracks):
    """Associator.track_descriptors without computing the padding row by row, as odam's packed windows do
    (docs/associator.md): every padding row of a window is the same vector through every fuser layer (the fuser
    sees no position), so a track of L observations is its L rows and one padding row that counts for WINDOW - L
    keys in each softmax (a key bias of log(WINDOW - L)) and rows in the mean. Tracks are grouped by length (at most
    PACK_BOUNDS' bounds) so that each group is one batch of windows of its longest track's length plus one; the
    extra slots of shorter tracks are padding rows too, each counting once. The same result to rounding."""
    real = (tracks != PAD).any(dim=-1)           # [m, WINDOW]
    lengths = real.sum(dim=1)
    if not torch.equal(real, torch.arange(WINDOW)[None] < lengths[:, None]):
        raise ValueError("packed_track_descriptors: a window's observations must come before its padding")
    d = model.config["descriptor_dim"]
    out = tracks.new_empty((tracks.shape[0], d))
    low = 0
    for bound in PACK_BOUNDS:
        group = torch.nonzero((lengths > low) & (lengths <= bound)).flatten()
        low = bound
        if len(group) == 0:
            continue
        width = int(lengths[group].max())
        slots = min(width + 1, WINDOW)
        counts = torch.ones((len(group), slots), dtype=tracks.dtype)
        if slots > width:                        # the last slot stands for the padding past the group's width
            counts[:, width] = float(WINDOW - width)
        desc = model.fuser.self_only(model.embed(tracks[group, :slots]), counts.log())
        out[group] = (desc * counts[:, None]).sum(dim=2) / WINDOW
    return out


def assign(cost):
    """Minimum-cost assignment of a rows x cols list-of-lists (any shape): [(row, col)], min(rows, cols) pairs.
    The O(n^3) shortest augmenting path method (Jonker-Volgenant style potentials) on rows <= cols."""
    transposed = len(cost) > len(cost[0])
    if transposed:
        cost = [list(c) for c in zip(*cost)]
    n, m = len(cost), len(cost[0])
    inf = float("inf")
    u, v = [0.0] * (n + 1), [0.0] * (m + 1)
    p, way = [0] * (m + 1), [0] * (m + 1)  # p[j]: row (1-based) assigned to column j; column 0 is virtual
    for i in range(1, n + 1):
        p[0], j0 = i, 0
        minv, used = [inf] * (m + 1), [False] * (m + 1)
        while True:
            used[j0] = True
            i0, delta, j1 = p[j0], inf, 0
            for j in range(1, m + 1):
                if not used[j]:
                    cur = cost[i0 - 1][j - 1] - u[i0] - v[j]
                    if cur < minv[j]:
                        minv[j], way[j] = cur, j0
                    if minv[j] < delta:
                        delta, j1 = minv[j], j
            for j in range(m + 1):
                if used[j]:
                    u[p[j]] += delta
                    v[j] -= delta
                else:
                    minv[j] -= delta
            j0 = j1
            if p[j0] == 0:
                break
        while j0:
            j1 = way[j0]
            p[j0] = p[j1]
            j0 = j1
    pairs = [(p[j] - 1, j - 1) for j in range(1, m + 1) if p[j]]
    return sorted((c, r) for r, c in pairs) if transposed else sorted(pairs)


def decide(log_assignment, match_threshold=0.1):
    """The released rule: Hungarian on p = exp of the inner m x n block with cost 1 - p; a pair is a match when
    p > match_threshold. Returns the matched track index (or -1) of each detection."""
    p = log_assignment[:-1, :-1].exp().tolist()
    matches = [-1] * len(p[0])
    for t, det in assign([[1.0 - x for x in row] for row in p]):
        if p[t][det] > match_threshold:
            matches[det] = t
    return matches


def decide_released(log_assignment, match=0.1, attach=0.8, new_track=0.8):
    """The released per-detection decision (host/mapping/decide.h): the matched track when its p >= attach, -1 (a
    new track) when unmatched and the dustbin p >= new_track, else None (dropped)."""
    p = log_assignment.exp()
    out = []
    for det, t in enumerate(decide(log_assignment, match)):
        if t >= 0:
            out.append(t if p[t, det] >= attach else None)
        else:
            out.append(-1 if p[-1, det] >= new_track else None)
    return out

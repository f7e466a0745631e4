#include "host/detector/architecture.h"

#include <vector>

#include "host/core/error.h"

namespace odam::detector {

namespace {

// Dimension 0 of a tensor that must have `rank` dimensions, to size the rest from.
uint32_t leading_dim(const io::Checkpoint& ck, const std::string& key, size_t rank) {
  const auto& t = ck.tensor(key);
  if (t.shape().size() != rank || t.shape()[0] <= 0)
    throw Error(ck.path().string() + ": key '" + key + "' has shape " + io::shape_string(t.shape()) + ", expected " +
                std::to_string(rank) + " dimensions");
  return static_cast<uint32_t>(t.shape()[0]);
}

uint32_t count_indexed(const io::Checkpoint& ck, const std::string& prefix, const std::string& suffix) {
  uint32_t n = 0;
  while (ck.has(prefix + std::to_string(n) + suffix)) ++n;
  return n;
}

void expect_conv_bn(const io::Checkpoint& ck, const std::string& conv, const std::string& bn, int64_t out, int64_t in,
                    int64_t k) {
  ck.expect(conv + ".weight", {out, in, k, k});
  for (const char* p : {".weight", ".bias", ".running_mean", ".running_var"}) ck.expect(bn + p, {out});
}

void expect_linear(const io::Checkpoint& ck, const std::string& name, int64_t out, int64_t in) {
  ck.expect(name + ".weight", {out, in});
  ck.expect(name + ".bias", {out});
}

void expect_norm(const io::Checkpoint& ck, const std::string& name, int64_t d) {
  ck.expect(name + ".weight", {d});
  ck.expect(name + ".bias", {d});
}

void expect_attention(const io::Checkpoint& ck, const std::string& name, int64_t d) {
  ck.expect(name + ".in_proj_weight", {3 * d, d});
  ck.expect(name + ".in_proj_bias", {3 * d});
  expect_linear(ck, name + ".out_proj", d, d);
}

void infer_backbone(const io::Checkpoint& ck, Architecture& a) {
  a.stem_channels = leading_dim(ck, kBody + "conv1.weight", 4);
  expect_conv_bn(ck, kBody + "conv1", kBody + "bn1", a.stem_channels, 3, 7);
  a.block = ck.has(kBody + "layer1.0.conv3.weight") ? BlockKind::Bottleneck : BlockKind::Basic;
  const uint32_t e = a.expansion();
  for (uint32_t l = 0; l < 4; ++l) {
    const std::string layer = kBody + "layer" + std::to_string(l + 1) + ".";
    a.blocks[l] = count_indexed(ck, layer, ".conv1.weight");
    const uint32_t w = a.widths[l] = leading_dim(ck, layer + "0.conv1.weight", 4);
    for (uint32_t b = 0; b < a.blocks[l]; ++b) {
      const std::string p = layer + std::to_string(b) + ".";
      const uint32_t in = a.in_channels(l, b);
      if (a.block == BlockKind::Bottleneck) {
        expect_conv_bn(ck, p + "conv1", p + "bn1", w, in, 1);
        expect_conv_bn(ck, p + "conv2", p + "bn2", w, w, 3);
        expect_conv_bn(ck, p + "conv3", p + "bn3", w * e, w, 1);
      } else {
        expect_conv_bn(ck, p + "conv1", p + "bn1", w, in, 3);
        expect_conv_bn(ck, p + "conv2", p + "bn2", w, w, 3);
      }
      if (a.downsamples(l, b)) expect_conv_bn(ck, p + "downsample.0", p + "downsample.1", w * e, in, 1);
    }
  }
  a.backbone_channels = a.widths[3] * e;
}

void infer_transformer(const io::Checkpoint& ck, Architecture& a) {
  const uint32_t d = a.d_model = leading_dim(ck, "input_proj.weight", 4);
  ck.expect("input_proj.weight", {d, a.backbone_channels, 1, 1});
  ck.expect("input_proj.bias", {d});
  if (ck.has("transformer.encoder.norm.weight"))
    throw Error(ck.path().string() +
                ": key 'transformer.encoder.norm.weight' belongs to a pre-norm transformer; expected DETR's "
                "post-norm layers");
  a.encoder_layers = count_indexed(ck, kEncoder, ".self_attn.in_proj_weight");
  a.decoder_layers = count_indexed(ck, kDecoder, ".self_attn.in_proj_weight");
  a.ffn = leading_dim(ck, kDecoder + "0.linear1.weight", 2);
  for (uint32_t l = 0; l < a.encoder_layers; ++l) {
    const std::string p = kEncoder + std::to_string(l) + ".";
    expect_attention(ck, p + "self_attn", d);
    expect_linear(ck, p + "linear1", a.ffn, d);
    expect_linear(ck, p + "linear2", d, a.ffn);
    for (const char* n : {"norm1", "norm2"}) expect_norm(ck, p + n, d);
  }
  for (uint32_t l = 0; l < a.decoder_layers; ++l) {
    const std::string p = kDecoder + std::to_string(l) + ".";
    expect_attention(ck, p + "self_attn", d);
    expect_attention(ck, p + "multihead_attn", d);
    expect_linear(ck, p + "linear1", a.ffn, d);
    expect_linear(ck, p + "linear2", d, a.ffn);
    for (const char* n : {"norm1", "norm2", "norm3"}) expect_norm(ck, p + n, d);
  }
  expect_norm(ck, "transformer.decoder.norm", d);
}

void infer_heads(const io::Checkpoint& ck, Architecture& a) {
  const uint32_t d = a.d_model;
  a.queries = leading_dim(ck, "query_embed.weight", 2);
  ck.expect("query_embed.weight", {a.queries, d});
  const uint32_t logits = leading_dim(ck, "class_embed.weight", 2);
  if (logits < 2)
    throw Error(ck.path().string() + ": key 'class_embed.weight' has " + std::to_string(logits) +
                " rows, expected at least one class and the no-object row");
  a.classes = logits - 1;
  expect_linear(ck, "class_embed", logits, d);
  a.mlp_hidden = leading_dim(ck, "bbox_embed.layers.0.weight", 2);
  a.angle_bins = leading_dim(ck, "angle_embed.layers.2.weight", 2);
  const auto widths = mlp_head_widths(a);
  for (size_t h = 0; h < kMlpHeads.size(); ++h) {
    const std::string p = std::string(kMlpHeads[h]) + ".layers.";
    expect_linear(ck, p + "0", a.mlp_hidden, d);
    expect_linear(ck, p + "1", a.mlp_hidden, a.mlp_hidden);
    expect_linear(ck, p + "2", widths[h], a.mlp_hidden);
  }
}

// A field of the pickled argparse.Namespace `args`, or null when the checkpoint has none.
const io::pickle::Value* find_arg(const io::Checkpoint& ck, const std::string& name) {
  const io::pickle::Value& root = ck.root();
  const io::pickle::Value* args = root.get_if<io::pickle::Dict>() ? root.find("args") : nullptr;
  const auto* object = args ? args->get_if<io::pickle::Object>() : nullptr;
  const io::pickle::Value* state = object ? object->state.get() : nullptr;
  return state && state->get_if<io::pickle::Dict>() ? state->find(name) : nullptr;
}

// args.nheads and args.dilation, where the checkpoint has them.
void read_args(const io::Checkpoint& ck, Architecture& a) {
  if (const io::pickle::Value* nheads = find_arg(ck, "nheads")) {
    const int64_t h = nheads->as_int();
    if (h <= 0 || h > a.d_model)
      throw Error(ck.path().string() + ": args.nheads is " + std::to_string(h) + ", expected 1.." +
                  std::to_string(a.d_model));
    a.heads = static_cast<uint32_t>(h);
  }
  if (a.d_model % a.heads != 0 || a.head_dim() > 128)
    throw Error(ck.path().string() + ": d_model " + std::to_string(a.d_model) + " with " + std::to_string(a.heads) +
                " heads; expected heads dividing d_model into head sizes of at most 128");
  if (const io::pickle::Value* dilation = find_arg(ck, "dilation")) {
    if (!dilation->get_if<bool>())
      throw Error(ck.path().string() + ": args.dilation is " + dilation->describe() + ", expected a bool");
    a.dilation = dilation->as_bool();
  }
}

}  // namespace

uint32_t Architecture::stride(uint32_t layer, uint32_t block) const {
  return block > 0 || layer == 0 || (dilation && layer == 3) ? 1 : 2;
}

uint32_t Architecture::dilation_of(uint32_t layer, uint32_t block) const {
  return dilation && layer == 3 && block > 0 ? 2 : 1;
}

uint32_t Architecture::in_channels(uint32_t layer, uint32_t block) const {
  if (block > 0) return widths[layer] * expansion();
  return layer == 0 ? stem_channels : widths[layer - 1] * expansion();
}

bool Architecture::downsamples(uint32_t layer, uint32_t block) const {
  return stride(layer, block) != 1 || in_channels(layer, block) != widths[layer] * expansion();
}

uint32_t Architecture::resnet_depth() const {
  const uint32_t per_block = block == BlockKind::Bottleneck ? 3 : 2;
  return 2 + per_block * (blocks[0] + blocks[1] + blocks[2] + blocks[3]);
}

std::string Architecture::summary() const {
  return "ResNet-" + std::to_string(resnet_depth()) + (dilation ? "-DC5" : "") + ", " + std::to_string(encoder_layers) +
         "+" + std::to_string(decoder_layers) + " layers, d " + std::to_string(d_model) + ", " + std::to_string(heads) +
         " heads, FFN " + std::to_string(ffn) + ", " + std::to_string(queries) + " queries, " +
         std::to_string(classes) + "+1 classes";
}

std::array<uint32_t, 5> mlp_head_widths(const Architecture& a) { return {4, 2, a.angle_bins, 3, 1}; }

Architecture infer_architecture(const io::Checkpoint& ck) {
  Architecture a;
  infer_backbone(ck, a);
  infer_transformer(ck, a);
  infer_heads(ck, a);
  read_args(ck, a);
  return a;
}

}  // namespace odam::detector

#pragma once
// The detector's sizes, read from a checkpoint's tensor names and shapes (docs/released-code.md,
// "Checkpoints"): ResNet block type and counts, transformer depth and widths, queries, classes
// and head widths. Two settings are not in the tensors and come from the pickled `args` when the
// checkpoint has them: `nheads` (else 8) and DETR's `dilation` (DC5; else false).
#include <array>
#include <cstdint>
#include <string>

#include "host/io/checkpoint.h"

namespace odam::detector {

enum class BlockKind { Basic, Bottleneck };

struct Architecture {
  // Backbone: torchvision ResNet up to layer4 (stride 32, or 16 when dilated).
  BlockKind block = BlockKind::Bottleneck;
  std::array<uint32_t, 4> blocks{};  // residual blocks per layer
  std::array<uint32_t, 4> widths{};  // conv1 output channels of each layer's blocks
  uint32_t stem_channels = 64;
  uint32_t backbone_channels = 0;  // layer4 output channels
  bool dilation = false;           // DC5: layer4 unstrided, its later blocks' 3x3 convs dilated 2
  // Transformer (post-norm DETR).
  uint32_t d_model = 0, heads = 8, ffn = 0;
  uint32_t encoder_layers = 0, decoder_layers = 0;
  uint32_t queries = 0;
  uint32_t classes = 0;  // object classes; class_embed has classes + 1 rows (no-object last)
  // Per-query heads: 3-layer MLPs of hidden width mlp_hidden.
  uint32_t mlp_hidden = 0;
  uint32_t angle_bins = 0;  // yaw bins over [0, 180) degrees

  uint32_t expansion() const { return block == BlockKind::Bottleneck ? 4 : 1; }
  // Layer `layer` (0..3) starts at stride 2 except the first (and a dilated layer4); a block has a
  // downsample branch when it changes the stride or the width.
  uint32_t stride(uint32_t layer, uint32_t block) const;
  // The dilation of a block's 3x3 convolutions, as tools/python/odam_detr.py's dilate_last_stage:
  // 2 in a dilated layer4's blocks after the first (torchvision's DC5 for Bottleneck), else 1.
  uint32_t dilation_of(uint32_t layer, uint32_t block) const;
  uint32_t in_channels(uint32_t layer, uint32_t block) const;
  bool downsamples(uint32_t layer, uint32_t block) const;
  // 18, 34, 50, 101, ... as torchvision names them: 2 + (convolutions per block) * blocks.
  uint32_t resnet_depth() const;
  uint32_t head_dim() const { return d_model / heads; }
  // "ResNet-50, 6+6 layers, d 256, 8 heads, FFN 2048, 100 queries, 18+1 classes".
  std::string summary() const;
};

// Reads and validates every tensor the detector uses (each missing key or wrong shape is an
// Error naming the file and the key). Throws on a pre-norm transformer (encoder.norm).
Architecture infer_architecture(const io::Checkpoint& ckpt);

// Checkpoint key prefixes, shared by the loader.
inline const std::string kBody = "backbone.0.body.";
inline const std::string kEncoder = "transformer.encoder.layers.";
inline const std::string kDecoder = "transformer.decoder.layers.";

// The five MLP heads in the order their outputs are laid out on the device, with their output
// widths (angle's is the architecture's angle_bins).
inline constexpr std::array<const char*, 5> kMlpHeads = {"bbox_embed", "offset_embed", "angle_embed", "size_embed",
                                                         "depth_embed"};
std::array<uint32_t, 5> mlp_head_widths(const Architecture& a);

}  // namespace odam::detector

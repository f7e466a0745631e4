#include "host/detector/load.h"

namespace odam::detector {

Backbone load_backbone(const nn::WeightUploader& up, const Architecture& a) {
  Backbone bb;
  bb.stem = up.conv(kBody + "conv1", kBody + "bn1", 2, 3, 4);  // RGB padded to 4 channels
  const bool bottleneck = a.block == BlockKind::Bottleneck;
  for (uint32_t l = 0; l < 4; ++l) {
    auto& layer = bb.layers.emplace_back();
    for (uint32_t b = 0; b < a.blocks[l]; ++b) {
      const std::string p = kBody + "layer" + std::to_string(l + 1) + "." + std::to_string(b) + ".";
      const uint32_t s = a.stride(l, b), d = a.dilation_of(l, b);
      ResidualBlock blk;
      // torchvision's Bottleneck strides its 3x3 conv (ResNet v1.5), the BasicBlock its first. A 3x3
      // convolution pads by its dilation, so the map keeps its size.
      blk.conv1 = bottleneck ? up.conv(p + "conv1", p + "bn1", 1, 0) : up.conv(p + "conv1", p + "bn1", s, d, 1, d);
      blk.conv2 = up.conv(p + "conv2", p + "bn2", bottleneck ? s : 1, d, 1, d);
      if (bottleneck) blk.conv3 = up.conv(p + "conv3", p + "bn3", 1, 0);
      if (a.downsamples(l, b)) blk.downsample = up.conv(p + "downsample.0", p + "downsample.1", s, 0);
      layer.push_back(std::move(blk));
    }
  }
  return bb;
}

}  // namespace odam::detector

#include "host/detector/weights.h"

#include "host/detector/load.h"

namespace odam::detector {

Weights load_weights(rt::Device& device, const io::Checkpoint& ckpt, const Architecture& a, rt::DType weight_type) {
  Weights w;
  w.layout = nn::weight_layout(device);
  const nn::WeightUploader up(device, ckpt, w.layout, weight_type);
  w.backbone = load_backbone(up, a);
  w.input_proj = up.conv("input_proj", "", 1, 0);
  w.encoder = load_encoder(up, a);
  w.decoder = load_decoder(up, a);
  w.heads = load_heads(up, a);
  return w;
}

}  // namespace odam::detector

#include <span>

#include "host/detector/load.h"

namespace odam::detector {

std::vector<EncoderLayer> load_encoder(const nn::WeightUploader& up, const Architecture& a) {
  const uint32_t d = a.d_model;
  std::vector<EncoderLayer> layers;
  for (uint32_t l = 0; l < a.encoder_layers; ++l) {
    const std::string p = kEncoder + std::to_string(l) + ".";
    const auto w = up.values(p + "self_attn.in_proj_weight"), b = up.values(p + "self_attn.in_proj_bias");
    const std::span<const float> ws(w), bs(b);
    EncoderLayer e;
    // q and k share their input (src + pos): one projection with the q and k row blocks.
    e.qk = up.linear(ws.first(2 * d * d), bs.first(2 * d), 2 * d, d, p + "self_attn.qk");
    e.v = up.linear(ws.subspan(2 * d * d), bs.subspan(2 * d), d, d, p + "self_attn.v");
    e.out = up.linear(p + "self_attn.out_proj");
    e.linear1 = up.linear(p + "linear1");
    e.linear2 = up.linear(p + "linear2");
    e.norm1 = up.norm(p + "norm1");
    e.norm2 = up.norm(p + "norm2");
    layers.push_back(std::move(e));
  }
  return layers;
}

}  // namespace odam::detector

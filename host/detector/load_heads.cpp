#include <algorithm>

#include "host/detector/load.h"

namespace odam::detector {

Heads load_heads(const nn::WeightUploader& up, const Architecture& a) {
  const uint32_t d = a.d_model, h = a.mlp_hidden, n = uint32_t(kMlpHeads.size());
  const auto widths = mlp_head_widths(a);
  Heads heads;
  heads.cls = up.linear("class_embed");
  std::vector<float> w1, b1, w2, b2;
  for (const char* head : kMlpHeads) {
    const std::string p = std::string(head) + ".layers.";
    const auto w = up.values(p + "0.weight"), b = up.values(p + "0.bias");
    w1.insert(w1.end(), w.begin(), w.end());
    b1.insert(b1.end(), b.begin(), b.end());
    // Each second layer is one matrix of the batched gemm, in the gemm's weight layout.
    const auto m = up.values(p + "1.weight");
    const auto laid = up.layout() == rt::ops::BLayout::Packed4 ? rt::ops::pack_b4(m, h, h) : m;
    w2.insert(w2.end(), laid.begin(), laid.end());
    const auto c = up.values(p + "1.bias");
    b2.insert(b2.end(), c.begin(), c.end());
  }
  heads.hidden1 = up.linear(w1, b1, n * h, d, "heads.hidden1");
  heads.hidden2_weight = up.tensor(w2, {int64_t(w2.size())}, "heads.hidden2.weight");
  std::vector<float> residual;
  for (uint32_t q = 0; q < a.queries; ++q) residual.insert(residual.end(), b2.begin(), b2.end());
  heads.hidden2_residual = up.tensor(residual, {a.queries, n * h}, "heads.hidden2.bias");
  heads.box = up.linear("bbox_embed.layers.2");

  for (uint32_t i = 1; i < n; ++i) heads.rest_width += widths[i];
  std::vector<float> w3(size_t(heads.rest_width) * n * h, 0.0f), b3;
  uint32_t row = 0;
  for (uint32_t i = 1; i < n; ++i) {
    const std::string p = std::string(kMlpHeads[i]) + ".layers.2.";
    const auto w = up.values(p + "weight"), b = up.values(p + "bias");
    for (uint32_t o = 0; o < widths[i]; ++o, ++row)
      std::copy_n(w.begin() + size_t(o) * h, h, w3.begin() + size_t(row) * n * h + size_t(i) * h);
    b3.insert(b3.end(), b.begin(), b.end());
  }
  heads.rest = up.linear(w3, b3, heads.rest_width, n * h, "heads.rest");
  return heads;
}

}  // namespace odam::detector

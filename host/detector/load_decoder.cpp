#include <Eigen/Core>
#include <cmath>
#include <span>

#include "host/detector/load.h"

namespace odam::detector {

namespace {

using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vec = Eigen::RowVectorXd;

Rows to_rows(std::span<const float> v, Eigen::Index rows, Eigen::Index cols) {
  return Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), rows, cols)
      .cast<double>();
}
Vec to_vec(std::span<const float> v) { return to_rows(v, 1, Eigen::Index(v.size())); }
std::vector<float> to_floats(const Rows& m) {
  std::vector<float> out(size_t(m.size()));
  Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.data(), m.rows(), m.cols()) =
      m.cast<float>();
  return out;
}

// PyTorch's LayerNorm of every row: biased variance, eps inside the square root.
Rows layer_norm(const Rows& x, const Vec& gamma, const Vec& beta) {
  Rows y(x.rows(), x.cols());
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const double mean = x.row(r).mean();
    const double var = (x.row(r).array() - mean).square().mean();
    y.row(r) = ((x.row(r).array() - mean) / std::sqrt(var + 1e-5)).matrix().cwiseProduct(gamma) + beta;
  }
  return y;
}

// One nn.MultiheadAttention's in_proj split into its row blocks (q rows 0..d, k d..2d, v 2d..3d).
struct InProj {
  std::vector<float> w, b;
  uint32_t d;
  std::span<const float> weight(int block) const { return std::span(w).subspan(size_t(block) * d * d, size_t(d) * d); }
  std::span<const float> bias(int block) const { return std::span(b).subspan(size_t(block) * d, d); }
  // x W_block^T + b_block, for the host-side terms.
  Rows project(const Rows& x, int block) const {
    return (x * to_rows(weight(block), d, d).transpose()).rowwise() + to_vec(bias(block));
  }
};

InProj in_proj(const nn::WeightUploader& up, const std::string& attn, uint32_t d) {
  return {up.values(attn + ".in_proj_weight"), up.values(attn + ".in_proj_bias"), d};
}

}  // namespace

Decoder load_decoder(const nn::WeightUploader& up, const Architecture& a) {
  const uint32_t d = a.d_model, q = a.queries, L = a.decoder_layers;
  const Rows query_pos = to_rows(up.values("query_embed.weight"), q, d);
  Decoder dec;
  std::vector<float> memory_k_w, memory_k_b, memory_v_w, memory_v_b;
  for (uint32_t l = 0; l < L; ++l) {
    const std::string p = kDecoder + std::to_string(l) + ".";
    const InProj self = in_proj(up, p + "self_attn", d), cross = in_proj(up, p + "multihead_attn", d);
    DecoderLayer dl;
    if (l == 0) {
      const auto wo = up.values(p + "self_attn.out_proj.weight"), bo = up.values(p + "self_attn.out_proj.bias");
      const Vec attn = to_vec(self.bias(2)) * to_rows(wo, d, d).transpose() + to_vec(bo);
      const Rows tgt =
          layer_norm(attn.replicate(q, 1), to_vec(up.values(p + "norm1.weight")), to_vec(up.values(p + "norm1.bias")));
      dec.first_tgt = up.tensor(to_floats(tgt), {q, d}, "decoder.first_tgt");
      dec.first_cross_q = up.tensor(to_floats(cross.project(tgt + query_pos, 0)), {q, d}, "decoder.first_cross_q");
    } else {
      Rows residual(q, 3 * d);
      residual << self.project(query_pos, 0), self.project(query_pos, 1), to_vec(self.bias(2)).replicate(q, 1);
      dl.self_qkv = up.linear(self.w, {}, 3 * d, d, p + "self_attn.qkv");
      dl.self_residual = up.tensor(to_floats(residual), {q, 3 * d}, p + "self_attn.query_pos_terms");
      dl.self_out = up.linear(p + "self_attn.out_proj");
      dl.norm1 = up.norm(p + "norm1");
      dl.cross_q = up.linear(cross.weight(0), {}, d, d, p + "multihead_attn.q");
      dl.cross_q_residual =
          up.tensor(to_floats(cross.project(query_pos, 0)), {q, d}, p + "multihead_attn.query_pos_terms");
    }
    for (int block : {1, 2}) {
      auto& w = block == 1 ? memory_k_w : memory_v_w;
      auto& b = block == 1 ? memory_k_b : memory_v_b;
      w.insert(w.end(), cross.weight(block).begin(), cross.weight(block).end());
      b.insert(b.end(), cross.bias(block).begin(), cross.bias(block).end());
    }
    dl.cross_out = up.linear(p + "multihead_attn.out_proj");
    dl.norm2 = up.norm(p + "norm2");
    dl.linear1 = up.linear(p + "linear1");
    dl.linear2 = up.linear(p + "linear2");
    dl.norm3 = up.norm(p + "norm3");
    dec.layers.push_back(std::move(dl));
  }
  dec.memory_k = up.linear(memory_k_w, memory_k_b, L * d, d, "decoder.memory_k");
  dec.memory_v = up.linear(memory_v_w, memory_v_b, L * d, d, "decoder.memory_v");
  dec.norm = up.norm("transformer.decoder.norm");
  return dec;
}

}  // namespace odam::detector

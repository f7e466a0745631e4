#include "host/associator/weights.h"

#include <Eigen/Core>
#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>

#include "host/core/error.h"
#include "host/nn/weight_upload.h"

namespace odam::associator {
namespace {

using nn::Linear;
using MatD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

MatD to_double(std::span<const float> v, int64_t rows, int64_t cols) {
  return Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), rows, cols)
      .cast<double>();
}

std::vector<float> to_float(const MatD& m) {
  std::vector<float> out(size_t(m.size()));
  Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.data(), m.rows(), m.cols()) =
      m.cast<float>();
  return out;
}

// Conv1d kernel-1 weights (out, in, 1) are gemm weights as they lie; records the keys it reads.
struct Loader {
  const io::Checkpoint& ckpt;
  const nn::WeightUploader& up;
  std::set<std::string> used;

  std::vector<float> weight(const std::string& key, uint32_t out, uint32_t in) {
    used.insert(key + ".weight");
    return ckpt.expect(key + ".weight", {out, in, 1}).as_float();
  }
  std::vector<float> bias(const std::string& key, uint32_t out) {
    used.insert(key + ".bias");
    return ckpt.expect(key + ".bias", {out}).as_float();
  }
  Linear conv1d(const std::string& key, uint32_t out, uint32_t in, uint32_t padded_in) {
    std::vector<float> w = weight(key, out, in);
    if (padded_in != in) {
      std::vector<float> p(size_t(out) * padded_in, 0.0f);
      for (uint32_t o = 0; o < out; ++o) std::copy_n(&w[size_t(o) * in], in, &p[size_t(o) * padded_in]);
      w = std::move(p);
    }
    return up.linear(w, bias(key, out), out, padded_in, key);
  }
  PropagationLayer propagation(const std::string& key, uint32_t d) {
    PropagationLayer l;
    std::vector<float> qkv_w, qkv_b;
    for (int i = 0; i < 3; ++i) {
      const std::string p = key + ".attn.proj." + std::to_string(i);
      const auto w = weight(p, d, d), b = bias(p, d);
      qkv_w.insert(qkv_w.end(), w.begin(), w.end());
      qkv_b.insert(qkv_b.end(), b.begin(), b.end());
    }
    l.qkv = up.linear(qkv_w, qkv_b, 3 * d, d, key + ".attn.qkv");
    const MatD wm = to_double(weight(key + ".attn.merge", d, d), d, d);
    const MatD bm = to_double(bias(key + ".attn.merge", d), d, 1);
    const MatD w1 = to_double(weight(key + ".mlp.0", 2 * d, 2 * d), 2 * d, 2 * d);
    const MatD b1 = to_double(bias(key + ".mlp.0", 2 * d), 2 * d, 1);
    const MatD w1x = w1.leftCols(d), w1m = w1.rightCols(d);
    l.mlp_x = up.linear(to_float(w1x), to_float(b1 + w1m * bm), 2 * d, d, key + ".mlp.0.x");
    l.mlp_msg = up.linear(to_float(w1m * wm), {}, 2 * d, d, key + ".mlp.0.message*merge");
    l.mlp_out = conv1d(key + ".mlp.2", d, 2 * d, 2 * d);
    return l;
  }
};

// Layers N in the keys "<prefix>N.*".
size_t count_layers(const io::Checkpoint& ckpt, const std::string& prefix) {
  std::set<int> layers;
  for (const auto& name : ckpt.names())
    if (name.rfind(prefix, 0) == 0) layers.insert(std::atoi(name.c_str() + prefix.size()));
  return layers.size();
}

std::string layer_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return "[" + s + "]";
}

}  // namespace

Weights load_weights(rt::Device& device, const io::Checkpoint& ckpt, const AssociatorConfig& config) {
  const std::string file = ckpt.path().string();
  const uint32_t d = config.descriptor_dim;
  const std::pair<const char*, const std::vector<std::string>*> lists[] = {{"fuser.layers.", &config.self_gnn_layers},
                                                                           {"gnn.layers.", &config.gnn_layers}};
  for (const auto& [prefix, names] : lists) {
    const size_t have = count_layers(ckpt, prefix);
    if (have != names->size())
      throw Error(file + ": " + std::to_string(have) + " " + prefix + "N layers, the config lists " +
                  std::to_string(names->size()) + " " + layer_list(*names));
  }
  Weights w;
  w.layout = nn::weight_layout(device);
  const nn::WeightUploader up(device, ckpt, w.layout);
  Loader load{ckpt, up, {}};

  std::vector<uint32_t> widths{kFeatures};
  widths.insert(widths.end(), config.keypoint_encoder.begin(), config.keypoint_encoder.end());
  widths.push_back(d);
  for (size_t i = 0; i + 1 < widths.size(); ++i)
    w.encoder.push_back(load.conv1d("encoder." + std::to_string(2 * i), widths[i + 1], widths[i],
                                    i == 0 ? kFeaturesPadded : widths[i]));
  for (size_t i = 0; i < config.self_gnn_layers.size(); ++i)
    w.fuser.push_back(load.propagation("fuser.layers." + std::to_string(i), d));
  for (size_t i = 0; i < config.gnn_layers.size(); ++i)
    w.gnn.push_back(load.propagation("gnn.layers." + std::to_string(i), d));
  w.final_proj = load.conv1d("final_proj", d, d, d);
  load.used.insert("bin_score");
  const auto bin = ckpt.tensor("bin_score").as_float();
  if (bin.size() != 1) throw Error(file + ": bin_score has " + std::to_string(bin.size()) + " values, expected 1");
  w.bin_score = up.tensor(bin, {1}, "bin_score");
  for (const auto& name : ckpt.names())
    if (!load.used.count(name))
      throw Error(file + ": unexpected tensor '" + name + "' for an associator with " +
                  std::to_string(widths.size() - 1) + " encoder layers, fuser " + layer_list(config.self_gnn_layers) +
                  " and GNN " + layer_list(config.gnn_layers));
  return w;
}

}  // namespace odam::associator

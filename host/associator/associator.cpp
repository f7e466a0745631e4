#include "host/associator/associator.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "host/detector/weight_upload.h"
#include "host/mapping/hungarian.h"
#include "runtime/error.h"
#include "runtime/ops/attention.h"
#include "runtime/ops/gemm.h"
#include "runtime/ops/pool.h"
#include "runtime/ops/posenc.h"
#include "runtime/ops/sinkhorn.h"

namespace odam::associator {

namespace {

using detector::Linear;
using MatD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr uint32_t kHeads = 4;                // SuperGlue's MultiHeadedAttention always has 4
constexpr uint32_t kFeatures = kObsDim - 1;   // values 1..78 feed the encoder
constexpr uint32_t kFeaturesPadded = 80;      // zero-padded so the first product reads whole vec4s

// One AttentionalPropagation layer, x += mlp([x, merge(attn(proj x, proj src))]), with the
// merge folded into mlp.0's message half on the host (double precision):
//   h = relu(W1x x + (W1m Wmerge) a + (b1 + W1m bmerge)), x += W2 h + b2.
struct PropagationLayer {
  Linear qkv;      // [3d, d]: proj.0 | proj.1 | proj.2 rows
  Linear mlp_x;    // [2d, d]: mlp.0 columns 0..d-1, with the folded bias
  Linear mlp_msg;  // [2d, d]: mlp.0 columns d..2d-1 times merge, no bias
  Linear mlp_out;  // [d, 2d]: mlp.2
};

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
  const detector::WeightUploader& up;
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

struct Associator::Weights {
  rt::ops::BLayout layout = rt::ops::BLayout::NK;
  std::vector<Linear> encoder;
  std::vector<PropagationLayer> fuser, gnn;
  Linear final_proj;
  rt::Tensor bin_score;
};

namespace {

// A set of descriptors x [rows, d] with the scratch its layers need.
struct Side {
  uint32_t rows = 0;
  rt::Tensor features, frame_ids;  // encoder inputs [rows, kFeaturesPadded], [rows] (not for pooled tracks)
  std::vector<rt::Tensor> hidden;  // encoder hidden layers
  rt::Tensor x, qkv, message, mlp;

  Side(rt::Device& dev, uint32_t r, uint32_t d, const AssociatorConfig& c, bool encoded, const std::string& name)
      : rows(r) {
    const int64_t n = r;
    if (encoded) {
      features = rt::Tensor(dev, {n, kFeaturesPadded}, rt::DType::F32, name + ".features");
      frame_ids = rt::Tensor(dev, {n}, rt::DType::F32, name + ".frame_ids");
      for (uint32_t w : c.keypoint_encoder) hidden.emplace_back(dev, std::vector<int64_t>{n, w}, rt::DType::F32, name + ".enc");
    }
    x = rt::Tensor(dev, {n, d}, rt::DType::F32, name + ".x");
    qkv = rt::Tensor(dev, {n, 3 * d}, rt::DType::F32, name + ".qkv");
    message = rt::Tensor(dev, {n, d}, rt::DType::F32, name + ".message");
    mlp = rt::Tensor(dev, {n, 2 * d}, rt::DType::F32, name + ".mlp");
  }
};

struct Recorder {
  rt::Stream& s;
  const Associator::Weights& w;
  uint32_t d;

  void linear(const rt::Tensor& x, const Linear& l, rt::Tensor& out, uint32_t rows, const rt::Tensor* residual,
              bool relu, const std::string& name) {
    rt::ops::GemmShape g;
    g.M = rows, g.N = l.out, g.K = l.in, g.b_layout = w.layout;
    rt::ops::gemm(s, x, l.weight, out, g, {l.bias.empty() ? nullptr : &l.bias, residual, relu}, name);
  }
  // x = encoder(features) + frame encoding(frame ids).
  void encode(Side& side, const std::string& name) {
    rt::ops::sinusoidal_1d(s, side.frame_ids, side.x, side.rows, d, name + ".frame_encoding");
    const rt::Tensor* in = &side.features;
    for (size_t i = 0; i + 1 < w.encoder.size(); ++i) {
      linear(*in, w.encoder[i], side.hidden[i], side.rows, nullptr, true, name + ".encoder." + std::to_string(2 * i));
      in = &side.hidden[i];
    }
    linear(*in, w.encoder.back(), side.x, side.rows, &side.x, false,
           name + ".encoder." + std::to_string(2 * (w.encoder.size() - 1)) + "+frame_encoding");
  }
  // side.message = attention of side's queries over src's keys and values, `batch` sequences.
  void attend(Side& side, const Side& src, uint32_t batch, uint32_t q_len, uint32_t kv_len, const std::string& name) {
    const rt::ops::AttentionShape shape{batch, q_len, kv_len, kHeads, d / kHeads, rt::ops::HeadLayout::Interleaved};
    rt::ops::attention(s, {&side.qkv, 0, 3 * d}, {&src.qkv, d, 3 * d}, {&src.qkv, 2 * d, 3 * d}, nullptr,
                       side.message, shape, name + ".attention");
  }
  void update(const PropagationLayer& l, Side& side, const std::string& name) {
    linear(side.x, l.mlp_x, side.mlp, side.rows, nullptr, false, name + ".mlp.0.x");
    linear(side.message, l.mlp_msg, side.mlp, side.rows, &side.mlp, true, name + ".mlp.0.message+relu");
    linear(side.mlp, l.mlp_out, side.x, side.rows, &side.x, false, name + ".mlp.2+residual");
  }
};

}  // namespace

// Everything one (m, n) needs; the stream is declared last, so it is destroyed first. The
// detection side has kMaxDetections rows whatever n; final_proj and the scores read its first n.
struct Associator::Recording {
  Recording(rt::Device& dev, uint32_t m_, uint32_t n_, const AssociatorConfig& c)
      : m(m_), n(n_),
        history(dev, m_ * kWindow, c.descriptor_dim, c, true, "history"),
        tracks(dev, m_, c.descriptor_dim, c, false, "tracks"),
        detections(dev, kMaxDetections, c.descriptor_dim, c, true, "detections"),
        proj0(dev, {m_, c.descriptor_dim}, rt::DType::F32, "tracks.final_proj"),
        proj1(dev, {n_, c.descriptor_dim}, rt::DType::F32, "detections.final_proj"),
        scores(dev, {m_, n_}, rt::DType::F32, "scores"),
        potentials(dev, {m_ + 1 + n_ + 1}, rt::DType::F32, "sinkhorn.potentials"),
        out(dev, {m_ + 1, n_ + 1}, rt::DType::F32, "log_assignment") {}
  uint32_t m, n;
  Side history, tracks, detections;
  rt::Tensor proj0, proj1, scores, potentials, out;
  std::unique_ptr<rt::Stream> stream;
};

Associator::Associator(rt::Device& device, const io::Checkpoint& ckpt, AssociatorConfig config,
                       AssociatorOptions options)
    : device_(device), config_(std::move(config)), options_(options), weights_(std::make_unique<Weights>()) {
  const std::string file = ckpt.path().string();
  const uint32_t d = config_.descriptor_dim;
  const std::pair<const char*, const std::vector<std::string>*> lists[] = {{"fuser.layers.", &config_.self_gnn_layers},
                                                                          {"gnn.layers.", &config_.gnn_layers}};
  for (const auto& [prefix, names] : lists) {
    const size_t have = count_layers(ckpt, prefix);
    if (have != names->size())
      throw rt::Error(file + ": " + std::to_string(have) + " " + prefix + "N layers, the config lists " +
                      std::to_string(names->size()) + " " + layer_list(*names));
  }
  Weights& w = *weights_;
  w.layout = device.tier() == rt::Tier::CpuDriver ? rt::ops::BLayout::Packed4 : rt::ops::BLayout::NK;
  const detector::WeightUploader up(device, ckpt, w.layout);
  Loader load{ckpt, up, {}};

  std::vector<uint32_t> widths{kFeatures};
  widths.insert(widths.end(), config_.keypoint_encoder.begin(), config_.keypoint_encoder.end());
  widths.push_back(d);
  for (size_t i = 0; i + 1 < widths.size(); ++i)
    w.encoder.push_back(load.conv1d("encoder." + std::to_string(2 * i), widths[i + 1], widths[i],
                                    i == 0 ? kFeaturesPadded : widths[i]));
  for (size_t i = 0; i < config_.self_gnn_layers.size(); ++i)
    w.fuser.push_back(load.propagation("fuser.layers." + std::to_string(i), d));
  for (size_t i = 0; i < config_.gnn_layers.size(); ++i)
    w.gnn.push_back(load.propagation("gnn.layers." + std::to_string(i), d));
  w.final_proj = load.conv1d("final_proj", d, d, d);
  load.used.insert("bin_score");
  const auto bin = ckpt.tensor("bin_score").as_float();
  if (bin.size() != 1) throw rt::Error(file + ": bin_score has " + std::to_string(bin.size()) + " values, expected 1");
  w.bin_score = up.tensor(bin, {1}, "bin_score");
  for (const auto& name : ckpt.names())
    if (!load.used.count(name))
      throw rt::Error(file + ": unexpected tensor '" + name + "' for an associator with " +
                      std::to_string(widths.size() - 1) + " encoder layers, fuser " +
                      layer_list(config_.self_gnn_layers) + " and GNN " + layer_list(config_.gnn_layers));
}

Associator::~Associator() = default;

const rt::Stream* Associator::stream() const { return rec_ ? rec_->stream.get() : nullptr; }

void Associator::record(uint32_t m, uint32_t n) {
  rec_.reset();
  auto rec = std::make_unique<Recording>(device_, m, n, config_);
  rec->stream = std::make_unique<rt::Stream>(device_, rt::StreamOptions{options_.profile, options_.shapes});
  const uint32_t d = config_.descriptor_dim;
  Recorder r{*rec->stream, *weights_, d};
  Side &hist = rec->history, &t = rec->tracks, &det = rec->detections;

  r.encode(hist, "history");
  for (size_t l = 0; l < weights_->fuser.size(); ++l) {
    const std::string p = "fuser." + std::to_string(l);
    r.linear(hist.x, weights_->fuser[l].qkv, hist.qkv, hist.rows, nullptr, false, p + ".qkv");
    r.attend(hist, hist, m, kWindow, kWindow, p);
    r.update(weights_->fuser[l], hist, p);
  }
  rt::ops::mean_rows(*rec->stream, hist.x, t.x, m, kWindow, d, "history.average_pool");
  r.encode(det, "detections");

  // Every detection row, padding included and unmasked, as released.
  const uint32_t rows = det.rows;
  for (size_t l = 0; l < weights_->gnn.size(); ++l) {
    const PropagationLayer& layer = weights_->gnn[l];
    const bool cross = config_.gnn_layers[l] == "cross";
    const std::string p = "gnn." + std::to_string(l) + (cross ? ".cross" : ".self");
    r.linear(t.x, layer.qkv, t.qkv, m, nullptr, false, p + ".tracks.qkv");
    r.linear(det.x, layer.qkv, det.qkv, rows, nullptr, false, p + ".detections.qkv");
    // Both messages from the descriptors before this layer's updates.
    r.attend(t, cross ? det : t, 1, m, cross ? rows : m, p + ".tracks");
    r.attend(det, cross ? t : det, 1, rows, cross ? m : rows, p + ".detections");
    r.update(layer, t, p + ".tracks");
    r.update(layer, det, p + ".detections");
  }
  r.linear(t.x, weights_->final_proj, rec->proj0, m, nullptr, false, "tracks.final_proj");
  // Only the real detections are scored.
  r.linear(det.x, weights_->final_proj, rec->proj1, n, nullptr, false, "detections.final_proj");
  rt::ops::GemmShape g;
  g.M = m, g.N = n, g.K = d, g.b_layout = rt::ops::BLayout::NK;
  rt::ops::gemm(*rec->stream, rec->proj0, rec->proj1, rec->scores, g, {nullptr, nullptr, false, 1.0f / std::sqrt(float(d))},
                "scores");
  rt::ops::log_sinkhorn(*rec->stream, rec->scores, weights_->bin_score, rec->potentials, rec->out, 1, m, n,
                        config_.sinkhorn_iterations);
  rec_ = std::move(rec);
}

namespace {

// The encoder's inputs of `rows` observations: frame ids, and values 1..78 zero-padded to 80.
void split_observations(std::span<const float> obs, size_t rows, std::vector<float>& frame_ids,
                        std::vector<float>& features) {
  frame_ids.assign(rows, 0.0f);
  features.assign(rows * kFeaturesPadded, 0.0f);
  for (size_t r = 0; r < rows; ++r) {
    frame_ids[r] = obs[r * kObsDim];
    std::copy_n(&obs[r * kObsDim + 1], kFeatures, &features[r * kFeaturesPadded]);
  }
}

}  // namespace

LogAssignment Associator::run(std::span<const Track> tracks, std::span<const Observation> detections) {
  if (tracks.empty() || detections.empty())
    throw rt::Error("associator: needs at least one track and one detection (got " + std::to_string(tracks.size()) +
                    " and " + std::to_string(detections.size()) + ")");
  if (tracks.size() > rt::ops::kSinkhornMaxSide)
    throw rt::Error("associator: at most " + std::to_string(rt::ops::kSinkhornMaxSide) + " tracks");
  for (size_t i = 0; i < tracks.size(); ++i)
    if (tracks[i].empty()) throw rt::Error("associator: track " + std::to_string(i) + " has no observations");
  const uint32_t m = uint32_t(tracks.size()), n = uint32_t(std::min<size_t>(detections.size(), kMaxDetections));
  if (!rec_ || rec_->m != m || rec_->n != n) record(m, n);

  std::vector<float> ids, features;
  const std::vector<float> window = window_tracks(tracks);
  split_observations(window, size_t(m) * kWindow, ids, features);
  rec_->history.frame_ids.upload(ids);
  rec_->history.features.upload(features);
  split_observations(collate_detections(detections), kMaxDetections, ids, features);
  rec_->detections.frame_ids.upload(ids);
  rec_->detections.features.upload(features);
  rec_->stream->run();
  return {m, n, rec_->out.download()};
}

std::vector<int> decide_matches(const LogAssignment& z, float threshold) {
  std::vector<double> p(size_t(z.m) * z.n), cost(p.size());
  for (uint32_t i = 0; i < z.m; ++i)
    for (uint32_t j = 0; j < z.n; ++j) {
      p[size_t(i) * z.n + j] = std::exp(double(z.at(i, j)));
      cost[size_t(i) * z.n + j] = 1.0 - p[size_t(i) * z.n + j];
    }
  const std::vector<int> track_to_det = mapping::hungarian(cost, z.m, z.n);
  std::vector<int> matches(z.n, -1);
  for (uint32_t i = 0; i < z.m; ++i) {
    const int j = track_to_det[i];
    if (j >= 0 && p[size_t(i) * z.n + j] > threshold) matches[size_t(j)] = int(i);
  }
  return matches;
}

}  // namespace odam::associator

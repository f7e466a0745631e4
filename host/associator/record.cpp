#include "host/associator/record.h"

#include <algorithm>
#include <cmath>

#include "runtime/ops/attention.h"
#include "runtime/ops/gemm.h"
#include "runtime/ops/pool.h"
#include "runtime/ops/posenc.h"
#include "runtime/ops/sinkhorn.h"

namespace odam::associator {
namespace {

struct Recorder {
  rt::Stream& s;
  const Weights& w;
  uint32_t d;

  void linear(const rt::Tensor& x, const nn::Linear& l, rt::Tensor& out, uint32_t rows, const rt::Tensor* residual,
              bool relu, const std::string& name) {
    nn::linear(s, x, l, out, rows, w.layout, residual, relu, name);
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
    rt::ops::attention(s, {&side.qkv, 0, 3 * d}, {&src.qkv, d, 3 * d}, {&src.qkv, 2 * d, 3 * d}, nullptr, side.message,
                       shape, name + ".attention");
  }
  void update(const PropagationLayer& l, Side& side, const std::string& name) {
    linear(side.x, l.mlp_x, side.mlp, side.rows, nullptr, false, name + ".mlp.0.x");
    linear(side.message, l.mlp_msg, side.mlp, side.rows, &side.mlp, true, name + ".mlp.0.message+relu");
    linear(side.mlp, l.mlp_out, side.x, side.rows, &side.x, false, name + ".mlp.2+residual");
  }
};

}  // namespace

std::unique_ptr<Recording> record(rt::Device& device, const Weights& weights, const AssociatorConfig& config,
                                  uint32_t m, uint32_t n, rt::StreamOptions options, bool packed,
                                  uint32_t history_rows) {
  auto rec = std::make_unique<Recording>(device, m, n, config, packed, history_rows);
  rec->stream = std::make_unique<rt::Stream>(device, options);
  const uint32_t d = config.descriptor_dim;
  Recorder r{*rec->stream, weights, d};
  Side &hist = rec->history, &t = rec->tracks, &det = rec->detections;

  r.encode(hist, "history");
  for (size_t l = 0; l < weights.fuser.size(); ++l) {
    const std::string p = "fuser." + std::to_string(l);
    r.linear(hist.x, weights.fuser[l].qkv, hist.qkv, hist.rows, nullptr, false, p + ".qkv");
    if (packed) {
      const rt::ops::AttentionShape shape{query_block_count(m, hist.rows), 0, 0, kHeads, d / kHeads,
                                          rt::ops::HeadLayout::Interleaved};
      rt::ops::segmented_attention(*rec->stream, {&hist.qkv, 0, 3 * d}, {&hist.qkv, d, 3 * d},
                                   {&hist.qkv, 2 * d, 3 * d}, {&rec->query_blocks, &rec->key_weights, hist.rows},
                                   hist.message, shape, p + ".attention");
    } else {
      r.attend(hist, hist, m, kWindow, kWindow, p);
    }
    r.update(weights.fuser[l], hist, p);
  }
  if (packed)
    rt::ops::segment_mean(*rec->stream, hist.x, rec->segments, rec->key_weights, t.x, m, hist.rows, d,
                          1.0f / float(kWindow), "history.average_pool");
  else
    rt::ops::mean_rows(*rec->stream, hist.x, t.x, m, kWindow, d, "history.average_pool");
  r.encode(det, "detections");

  // Every detection row, padding included and unmasked, as released.
  const uint32_t rows = det.rows;
  for (size_t l = 0; l < weights.gnn.size(); ++l) {
    const PropagationLayer& layer = weights.gnn[l];
    const bool cross = config.gnn_layers[l] == "cross";
    const std::string p = "gnn." + std::to_string(l) + (cross ? ".cross" : ".self");
    r.linear(t.x, layer.qkv, t.qkv, m, nullptr, false, p + ".tracks.qkv");
    r.linear(det.x, layer.qkv, det.qkv, rows, nullptr, false, p + ".detections.qkv");
    // Both messages from the descriptors before this layer's updates.
    r.attend(t, cross ? det : t, 1, m, cross ? rows : m, p + ".tracks");
    r.attend(det, cross ? t : det, 1, rows, cross ? m : rows, p + ".detections");
    r.update(layer, t, p + ".tracks");
    r.update(layer, det, p + ".detections");
  }
  r.linear(t.x, weights.final_proj, rec->proj0, m, nullptr, false, "tracks.final_proj");
  // Only the real detections are scored.
  r.linear(det.x, weights.final_proj, rec->proj1, n, nullptr, false, "detections.final_proj");
  rt::ops::GemmShape g;
  g.M = m, g.N = n, g.K = d, g.b_layout = rt::ops::BLayout::NK;
  rt::ops::gemm(*rec->stream, rec->proj0, rec->proj1, rec->scores, g,
                {nullptr, nullptr, false, 1.0f / std::sqrt(float(d))}, "scores");
  rt::ops::log_sinkhorn(*rec->stream, rec->scores, weights.bin_score, rec->potentials, rec->out, 1, m, n,
                        config.sinkhorn_iterations);
  return rec;
}

}  // namespace odam::associator

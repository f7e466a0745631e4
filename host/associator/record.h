#pragma once
// The associator's graph for m tracks and n detections, recorded into one stream: the
// encoders, the fuser over every track's window, the matcher layers, the scores and Sinkhorn.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "host/associator/config.h"
#include "host/associator/weights.h"
#include "runtime/device.h"
#include "runtime/ops/attention.h"
#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::associator {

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
      for (uint32_t w : c.keypoint_encoder)
        hidden.emplace_back(dev, std::vector<int64_t>{n, w}, rt::DType::F32, name + ".enc");
    }
    x = rt::Tensor(dev, {n, d}, rt::DType::F32, name + ".x");
    qkv = rt::Tensor(dev, {n, 3 * d}, rt::DType::F32, name + ".qkv");
    message = rt::Tensor(dev, {n, d}, rt::DType::F32, name + ".message");
    mlp = rt::Tensor(dev, {n, 2 * d}, rt::DType::F32, name + ".mlp");
  }
};

// Items of the packed fuser's attention table (rt::ops::segment_query_blocks) for m tracks in
// `rows` rows: enough for any lengths.
inline uint32_t query_block_count(uint32_t m, uint32_t rows) { return m + rows / rt::ops::kSegmentQueries; }

// Everything one (m, n) needs; the stream is declared last, so it is destroyed first. The
// detection side has kMaxDetections rows whatever n; final_proj and the scores read its first n.
// The history has m x kWindow rows (the released padded windows) or, packed, `history_rows`
// (pack_windows' rows, and more that belong to no track: a capacity, so that the recording
// survives a few frames of growing tracks), with the tracks' segments and key weights.
struct Recording {
  Recording(rt::Device& dev, uint32_t m_, uint32_t n_, const AssociatorConfig& c, bool packed_, uint32_t history_rows)
      : m(m_),
        n(n_),
        packed(packed_),
        history(dev, packed_ ? history_rows : m_ * kWindow, c.descriptor_dim, c, true, "history"),
        segments(dev, {m_, 2}, rt::DType::F32, "history.segments"),
        query_blocks(dev, {int64_t(query_block_count(m_, packed_ ? history_rows : 0)), 3}, rt::DType::F32,
                     "history.query_blocks"),
        key_weights(dev, {packed_ ? history_rows : 1u}, rt::DType::F32, "history.key_weights"),
        tracks(dev, m_, c.descriptor_dim, c, false, "tracks"),
        detections(dev, kMaxDetections, c.descriptor_dim, c, true, "detections"),
        proj0(dev, {m_, c.descriptor_dim}, rt::DType::F32, "tracks.final_proj"),
        proj1(dev, {n_, c.descriptor_dim}, rt::DType::F32, "detections.final_proj"),
        scores(dev, {m_, n_}, rt::DType::F32, "scores"),
        potentials(dev, {m_ + 1 + n_ + 1}, rt::DType::F32, "sinkhorn.potentials"),
        out(dev, {m_ + 1, n_ + 1}, rt::DType::F32, "log_assignment") {}
  uint32_t m, n;
  bool packed;
  Side history;
  rt::Tensor segments, query_blocks, key_weights;  // packed only
  Side tracks, detections;
  rt::Tensor proj0, proj1, scores, potentials, out;
  std::unique_ptr<rt::Stream> stream;
};

// Records the whole graph for (m, n) with the stream options given: the released padded windows
// (history_rows unused) or the packed ones over history_rows rows.
std::unique_ptr<Recording> record(rt::Device& device, const Weights& weights, const AssociatorConfig& config,
                                  uint32_t m, uint32_t n, rt::StreamOptions options, bool packed = false,
                                  uint32_t history_rows = 0);

}  // namespace odam::associator

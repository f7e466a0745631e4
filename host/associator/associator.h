#pragma once
// ODAM's associator on the device: SuperGlue's attentional GNN with Sinkhorn matching the
// tracks (map objects, each a history of observations) to the current frame's detections.
// Observation encoder + frame-id encoding, the fuser over every track's window (all tracks in
// one batch), average pool, self/cross matcher layers, final_proj, scores and log-domain
// Sinkhorn all run on the device in fp32; the decision rule (host/mapping/decide.h) runs on the host.
// As released, the detection side always has kMaxDetections rows (collate_detections): the
// padding rows take part in the encoder, frame encoding and every matcher layer, and only the
// real tracks x detections scores go into Sinkhorn.
// Weights come from a released-format associator.pth, sizes and layer lists from the config.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "host/associator/config.h"
#include "host/associator/observations.h"
#include "host/io/checkpoint.h"
#include "runtime/device.h"
#include "runtime/stream.h"

namespace odam::associator {

struct Weights;    // host/associator/weights.h
struct Recording;  // host/associator/record.h

// (m + 1) x (n + 1) row-major: rows are tracks then the dustbin, columns detections then the
// dustbin; log probabilities times (m + n).
struct LogAssignment {
  uint32_t m = 0, n = 0;
  std::vector<float> values;
  float at(uint32_t i, uint32_t j) const { return values[size_t(i) * (n + 1) + j]; }
};

struct AssociatorOptions {
  bool profile = false;  // per-dispatch GPU times in stream()->timings()
  // Pushed shapes: one pipeline per kernel whatever the numbers of tracks and detections,
  // which change every frame.
  rt::ShapeMode shapes = rt::ShapeMode::Push;
  // The fuser over packed windows (pack_windows): each track's observations and one row for all
  // its padding rows, so a short track costs its length, not kWindow rows. The same outputs up to
  // rounding (tests/host/associator/packed_test.cpp); false runs the released padded windows,
  // m x kWindow rows, the reference the parity tests check against PyTorch.
  bool packed = true;
};

class Associator {
 public:
  // Checks every checkpoint key and shape against the config and uploads the weights.
  Associator(rt::Device& device, const io::Checkpoint& ckpt, AssociatorConfig config = {},
             AssociatorOptions options = {});
  ~Associator();
  Associator(const Associator&) = delete;
  Associator& operator=(const Associator&) = delete;

  const AssociatorConfig& config() const { return config_; }

  // Needs at least one track (each with at least one observation) and one detection. Only the
  // first kMaxDetections detections are seen, as released: the result has n = min(detections,
  // kMaxDetections) columns before the dustbin. Re-records when m or that n changes.
  LogAssignment run(std::span<const Track> tracks, std::span<const Observation> detections);

  // Times of the last run on the host, milliseconds: windowing and uploads (with recording when
  // the shapes changed), the submission to the fence, and the download.
  struct HostTimes {
    double prepare_ms = 0, record_ms = 0, run_ms = 0, download_ms = 0;
    bool recorded = false;
  };
  const HostTimes& host_times() const { return times_; }

  // The stream of the last run; null before the first.
  const rt::Stream* stream() const;

 private:
  rt::Device& device_;
  AssociatorConfig config_;
  AssociatorOptions options_;
  std::unique_ptr<Weights> weights_;
  std::unique_ptr<Recording> rec_;
  HostTimes times_;
};

}  // namespace odam::associator

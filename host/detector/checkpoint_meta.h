#pragma once
// odam's own entry in a detector checkpoint, `odam_meta` (a dict written by tools/python/train):
// the input size the network was trained at, what its angle bins measure and the score threshold
// its scores were calibrated for, and which 2D boxes it learned. Released checkpoints have none
// and keep the released meaning: 800 / 1333, camera-frame yaw, 0.6, and modal boxes.
#include <cstdint>
#include <string>

#include "host/detector/postprocess.h"
#include "host/io/checkpoint.h"

namespace odam::detector {

struct CheckpointMeta {
  uint32_t short_side = 800;  // the default resize (preprocess), when the caller gives none
  uint32_t max_size = 1333;
  YawFrame yaw = YawFrame::Camera;
  double score_threshold = 0.6;  // PostprocessOptions::score_threshold
  // The 2D boxes it was trained on: the projected 3D box (true) or the visible extent (false);
  // `odam ablate` builds its oracle detections the same way (oracle::OracleOptions::amodal).
  bool amodal_boxes = false;
};

// `root`: the checkpoint's whole pickled object; `file` names it in errors. Keys: short_side,
// max_size (positive ints), yaw ("camera" | "allocentric"), score_threshold (a float in [0, 1)),
// boxes ("modal" | "amodal"); each is optional, others are ignored. One is required: azimuth
// "forward", the camera azimuth the bins were trained with (host/mapping/tracks.h).
CheckpointMeta read_meta(const io::pickle::Value& root, const std::string& file);
inline CheckpointMeta read_meta(const io::Checkpoint& ckpt) { return read_meta(ckpt.root(), ckpt.path().string()); }

// The post-processing the checkpoint asks for: its yaw frame and score threshold, the rest default.
PostprocessOptions postprocess_options(const CheckpointMeta& meta);

}  // namespace odam::detector

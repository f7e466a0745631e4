#pragma once
// OBS.json, the input of `odam fit` (docs/backend.md, "Files"):
//   {"K": 3x3, "width": W, "height": H,
//    "objects": [{"class": name and/or "class_id": id,
//                 "init": {"center": [x, y, z], "yaw": r, "size": [sx, sy, sz]},
//                 "observations": [{"T_wc": 4x4, "box": [x1, y1, x2, y2], "frame"?: id}, ...]}]}
// "init" is the detector average (world frame, the box convention of docs/files.md). A missing
// "frame" is the observation's index. Malformed input throws Error naming the file and the
// key, e.g. "obs.json: objects[1].observations[4].box: expected 4 numbers".
#include <cstdint>
#include <filesystem>
#include <vector>

#include "host/backend/fit.h"
#include "host/core/camera.h"
#include "host/mapping/tracks.h"

namespace odam::backend {

struct ObjectObservations {
  uint32_t class_id = 0;
  mapping::TrackEstimate average;
  std::vector<View> views;
};

struct FitInput {
  CameraModel camera;
  std::vector<ObjectObservations> objects;
};

FitInput read_fit_input(const std::filesystem::path& path);

}  // namespace odam::backend

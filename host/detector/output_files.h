#pragma once
// The detector's output files: --raw (raw_to_json) and --json (the detections), written to a
// temporary name beside the target and renamed, so a crash never leaves half a file.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "host/detector/postprocess.h"

namespace odam::detector {

// {"image": {"width", "height"}, "K": 3x3, "detections": [{"query", "class_id", "class",
// "score", "box": [x1, y1, x2, y2], "center": [x, y, z], "size": [3], "yaw", "depth"}]},
// see docs/detector.md.
nlohmann::json detections_to_json(const std::vector<Detection>& detections, uint32_t width, uint32_t height,
                                  const Eigen::Matrix3d& k);

}  // namespace odam::detector

#pragma once
// One detection of one frame, as the detector, a detections file or the oracle gives it: the
// type every layer above the detector shares.
#include <array>
#include <cstdint>

namespace odam {

struct Detection {
  uint32_t query = 0;
  uint32_t class_id = 0;
  double score = 0;                // the class's softmax probability
  std::array<double, 4> box{};     // x1, y1, x2, y2 in pixels of the original image
  std::array<double, 3> center{};  // camera frame (x right, y down, z forward), metres
  std::array<double, 3> size{};    // pred_size as it is, metres
  double yaw = 0;                  // radians in [0, pi): camera frame (host/core/camera.h)
  double depth = 0;                // metres
};

// A detection's ground-truth instance when none is known (detections files, host/eval).
inline constexpr int kNoInstance = -1;

}  // namespace odam

#pragma once
// The IoUs of the detector's suppression and of matching detections to ground truth: of two
// image boxes, and of two axis-aligned 3D boxes (the oriented one is host/core/box3d.h's).
#include <array>

namespace odam {

// IoU of two xyxy boxes; 0 when their union is empty.
double iou_2d(const std::array<double, 4>& a, const std::array<double, 4>& b);
// IoU of two axis-aligned boxes of the given sizes centred at the given points (a negative
// extent counts as empty); 0 when their union is empty.
double iou_3d(const std::array<double, 3>& center_a, const std::array<double, 3>& size_a,
              const std::array<double, 3>& center_b, const std::array<double, 3>& size_b);

}  // namespace odam

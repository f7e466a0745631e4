#pragma once
// From the raw per-query outputs to detections, as in the reference: softmax over all classes
// and no-object, a score threshold, 2D boxes in original pixels, the 3D center unprojected
// from the offset-shifted box center at the predicted depth, yaw from the angle bins, then 3D
// and 2D non-maximum suppression. A checkpoint whose bins measure yaw relative to the viewing
// ray (allocentric, odam's trained defaults) has it turned back into the camera frame here.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "host/core/box_iou.h"
#include "host/core/detection.h"
#include "host/detector/raw_outputs.h"

namespace odam::detector {

// What the angle bins measure: the camera-frame yaw (released checkpoints), or the yaw relative to
// the viewing ray to the object's centre (yaw_co - ray, equal for an object straight ahead).
enum class YawFrame { Camera, Allocentric };

struct PostprocessOptions {
  double score_threshold = 0.6;  // on the best class probability, no-object excluded
  double iou_3d = 0.25;          // same class, camera-frame axis-aligned 3D IoU above this: suppressed
  double iou_2d = 0.5;           // any class, 2D IoU above this: suppressed
  size_t max_detections = 30;
  YawFrame yaw_frame = YawFrame::Camera;
};

// (cx, cy, w, h) normalised to the image -> (x1, y1, x2, y2) in pixels of width x height.
std::array<double, 4> box_to_pixels(std::span<const float, 4> cxcywh, uint32_t width, uint32_t height);
// depth * K^-1 [u, v, 1].
std::array<double, 3> unproject(const Eigen::Matrix3d& k, double u, double v, double depth);
// The arg-max bin times 180 / bins degrees, in radians (30 bins: 6 degrees each).
double yaw_from_bins(std::span<const float> logits);
// The camera-frame yaw in [0, pi) of a bin angle: itself, or for allocentric bins
// bin_yaw + atan2(center.z, center.x) - pi/2, modulo pi: plus the viewing ray's angle measured as
// yaw_co is (from forward towards left, atan2(-x, z), which is that).
double camera_yaw(double bin_yaw, const std::array<double, 3>& center, YawFrame frame);

// Every query above the threshold, decoded, in descending score order (ties by query).
std::vector<Detection> decode(const RawOutputs& raw, uint32_t width, uint32_t height, const Eigen::Matrix3d& k,
                              const PostprocessOptions& options = {});
// Greedy suppression over score-sorted detections: a detection is dropped when a kept one of
// the same class overlaps it in 3D above iou_3d, or any kept one overlaps it in 2D above
// iou_2d; at most max_detections are kept.
std::vector<Detection> suppress(const std::vector<Detection>& sorted, const PostprocessOptions& options = {});

inline std::vector<Detection> postprocess(const RawOutputs& raw, uint32_t width, uint32_t height,
                                          const Eigen::Matrix3d& k, const PostprocessOptions& options = {}) {
  return suppress(decode(raw, width, height, k, options), options);
}

}  // namespace odam::detector

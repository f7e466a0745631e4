#include "host/detector/postprocess.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "host/core/error.h"

namespace odam::detector {

namespace {

void expect_shape(const Matrix& m, const char* key, uint32_t rows, uint32_t cols) {
  if (m.rows != rows || (cols && m.cols != cols) || m.values.size() != size_t(m.rows) * m.cols)
    throw Error(std::string("postprocess: ") + key + " is " + std::to_string(m.rows) + "x" + std::to_string(m.cols) +
                ", expected " + std::to_string(rows) + " rows" +
                (cols ? " of " + std::to_string(cols) : std::string()));
}

}  // namespace

std::array<double, 4> box_to_pixels(std::span<const float, 4> b, uint32_t width, uint32_t height) {
  const double cx = b[0], cy = b[1], w = b[2], h = b[3];
  return {(cx - w / 2) * width, (cy - h / 2) * height, (cx + w / 2) * width, (cy + h / 2) * height};
}

std::array<double, 3> unproject(const Eigen::Matrix3d& k, double u, double v, double depth) {
  const Eigen::Vector3d ray = k.inverse() * Eigen::Vector3d(u, v, 1.0);
  return {ray.x() * depth, ray.y() * depth, ray.z() * depth};
}

double yaw_from_bins(std::span<const float> logits) {
  if (logits.empty()) throw Error("yaw_from_bins: no angle bins");
  const auto best = std::max_element(logits.begin(), logits.end()) - logits.begin();
  return double(best) * (std::numbers::pi / double(logits.size()));
}

double camera_yaw(double bin_yaw, const std::array<double, 3>& center, YawFrame frame) {
  if (frame == YawFrame::Camera) return bin_yaw;
  const double yaw = std::fmod(bin_yaw + std::atan2(center[2], center[0]) - std::numbers::pi / 2, std::numbers::pi);
  return yaw < 0 ? yaw + std::numbers::pi : yaw;
}

std::vector<Detection> decode(const RawOutputs& raw, uint32_t width, uint32_t height, const Eigen::Matrix3d& k,
                              const PostprocessOptions& options) {
  const uint32_t q = raw.logits.rows;
  if (raw.logits.cols < 2) throw Error("postprocess: pred_logits needs a class and the no-object column");
  expect_shape(raw.logits, "pred_logits", q, 0);
  expect_shape(raw.boxes, "pred_boxes", q, 4);
  expect_shape(raw.angle, "pred_angle", q, 0);
  expect_shape(raw.offset, "pred_offset", q, 2);
  expect_shape(raw.size, "pred_size", q, 3);
  expect_shape(raw.depth, "pred_depth", q, 1);
  const uint32_t classes = raw.logits.cols - 1;  // the last column is no-object
  std::vector<Detection> out;
  for (uint32_t i = 0; i < q; ++i) {
    const float* logits = &raw.logits.values[size_t(i) * raw.logits.cols];
    const double top = *std::max_element(logits, logits + raw.logits.cols);
    double sum = 0;
    for (uint32_t c = 0; c <= classes; ++c) sum += std::exp(logits[c] - top);
    const uint32_t best = uint32_t(std::max_element(logits, logits + classes) - logits);
    const double score = std::exp(logits[best] - top) / sum;
    if (!(score > options.score_threshold)) continue;

    Detection d;
    d.query = i, d.class_id = best, d.score = score;
    const std::span<const float, 4> box(&raw.boxes.values[size_t(i) * 4], 4);
    d.box = box_to_pixels(box, width, height);
    d.depth = raw.depth.at(i, 0);
    const double u = (box[0] + raw.offset.at(i, 0)) * width, v = (box[1] + raw.offset.at(i, 1)) * height;
    d.center = unproject(k, u, v, d.depth);
    for (int c = 0; c < 3; ++c) d.size[size_t(c)] = raw.size.at(i, uint32_t(c));
    d.yaw = camera_yaw(yaw_from_bins(std::span(&raw.angle.values[size_t(i) * raw.angle.cols], raw.angle.cols)),
                       d.center, options.yaw_frame);
    out.push_back(d);
  }
  std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  return out;
}

std::vector<Detection> suppress(const std::vector<Detection>& sorted, const PostprocessOptions& options) {
  std::vector<Detection> kept;
  for (const Detection& d : sorted) {
    if (kept.size() >= options.max_detections) break;
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const Detection& k) {
      return (k.class_id == d.class_id && iou_3d(k.center, k.size, d.center, d.size) > options.iou_3d) ||
             iou_2d(k.box, d.box) > options.iou_2d;
    });
    if (!overlaps) kept.push_back(d);
  }
  return kept;
}

}  // namespace odam::detector

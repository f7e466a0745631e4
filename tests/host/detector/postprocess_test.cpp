#include "host/detector/postprocess.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace odam::detector {
namespace {

Eigen::Matrix3d camera() {
  Eigen::Matrix3d k;
  k << 500, 0, 320, 0, 400, 240, 0, 0, 1;
  return k;
}

// One query per entry of `logits`, with the given box and the rest fixed.
RawOutputs raw_for(const std::vector<std::vector<float>>& logits, const std::vector<std::array<float, 4>>& boxes) {
  RawOutputs r;
  const uint32_t q = uint32_t(logits.size()), c = uint32_t(logits[0].size());
  r.logits = {q, c, {}}, r.boxes = {q, 4, {}}, r.angle = {q, 30, std::vector<float>(q * 30, 0.0f)};
  r.offset = {q, 2, std::vector<float>(q * 2, 0.0f)}, r.size = {q, 3, std::vector<float>(q * 3, 1.0f)};
  r.depth = {q, 1, std::vector<float>(q, 2.0f)};
  for (uint32_t i = 0; i < q; ++i) {
    r.logits.values.insert(r.logits.values.end(), logits[i].begin(), logits[i].end());
    r.boxes.values.insert(r.boxes.values.end(), boxes[i].begin(), boxes[i].end());
  }
  return r;
}

Detection det(uint32_t cls, double score, std::array<double, 4> box, std::array<double, 3> center) {
  Detection d;
  d.class_id = cls, d.score = score, d.box = box, d.center = center, d.size = {1, 1, 1};
  return d;
}

TEST(DetectorPostprocess, BoxesGoFromNormalisedCenterSizeToPixelCorners) {
  const float b[4] = {0.5f, 0.25f, 0.2f, 0.5f};
  const auto px = box_to_pixels(std::span<const float, 4>(b), 640, 480);
  EXPECT_NEAR(px[0], 256, 1e-4);  // (0.5 - 0.1) * 640
  EXPECT_NEAR(px[1], 0, 1e-4);    // (0.25 - 0.25) * 480
  EXPECT_NEAR(px[2], 384, 1e-4);
  EXPECT_NEAR(px[3], 240, 1e-4);
}

TEST(DetectorPostprocess, CenterIsTheShiftedPixelUnprojectedAtTheDepth) {
  const auto c = unproject(camera(), 820, 40, 3.0);  // (820-320)/500*3, (40-240)/400*3, 3
  EXPECT_NEAR(c[0], 3.0, 1e-12);
  EXPECT_NEAR(c[1], -1.5, 1e-12);
  EXPECT_NEAR(c[2], 3.0, 1e-12);

  // Through decode: box center (0.5, 0.5) of 640x480 plus offset (0.25, -0.125) is pixel (480, 180).
  RawOutputs r = raw_for({{5, 0, 0}}, {{0.5f, 0.5f, 0.1f, 0.1f}});
  r.offset.values = {0.25f, -0.125f};
  const auto d = decode(r, 640, 480, camera());
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].center[0], (480.0 - 320) / 500 * 2, 1e-6);
  EXPECT_NEAR(d[0].center[1], (180.0 - 240) / 400 * 2, 1e-6);
  EXPECT_NEAR(d[0].center[2], 2.0, 1e-6);
}

TEST(DetectorPostprocess, YawIsTheArgmaxBinTimesSixDegrees) {
  std::vector<float> bins(30, 0.0f);
  EXPECT_EQ(yaw_from_bins(bins), 0.0) << "ties: the first bin";
  bins[7] = 2.0f;
  EXPECT_NEAR(yaw_from_bins(bins), 42.0 * std::numbers::pi / 180.0, 1e-12);
  bins[29] = 3.0f;
  EXPECT_NEAR(yaw_from_bins(bins), 174.0 * std::numbers::pi / 180.0, 1e-12);
}

TEST(DetectorPostprocess, IousOfHandMadeBoxes) {
  EXPECT_NEAR(iou_2d({0, 0, 2, 2}, {1, 1, 3, 3}), 1.0 / 7.0, 1e-12);
  EXPECT_EQ(iou_2d({0, 0, 1, 1}, {2, 2, 3, 3}), 0.0);
  EXPECT_EQ(iou_2d({0, 0, 0, 0}, {0, 0, 0, 0}), 0.0) << "empty union";
  // Unit cubes shifted by half along x: 0.5 / 1.5.
  EXPECT_NEAR(iou_3d({0, 0, 0}, {1, 1, 1}, {0.5, 0, 0}, {1, 1, 1}), 1.0 / 3.0, 1e-12);
  // A 2x2x2 box holding a unit cube: 1 / 8.
  EXPECT_NEAR(iou_3d({0, 0, 0}, {2, 2, 2}, {0.5, 0.5, 0.5}, {1, 1, 1}), 0.125, 1e-12);
  EXPECT_EQ(iou_3d({0, 0, 0}, {-1, 1, 1}, {0, 0, 0}, {-1, 1, 1}), 0.0) << "negative extents are empty";
}

TEST(DetectorPostprocess, SoftmaxOverAllLogitsAndTheThreshold) {
  // Query 0: classes {ln 8, 0} and no-object 0 -> p = 8/10 = 0.8, kept. Query 1: p(class 1) =
  // 6/(1+6+1) = 0.75 but no-object is not a class. Query 2: 0.5, dropped. Query 3: no-object wins.
  const float l8 = std::log(8.0f), l6 = std::log(6.0f), l2 = std::log(2.0f);
  const auto r =
      raw_for({{l8, 0, 0}, {0, l6, 0}, {l2, 0, 0}, {0, 0, 9}},
              {{0.2f, 0.2f, 0.1f, 0.1f}, {0.6f, 0.6f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.1f, 0.1f}});
  const auto d = decode(r, 640, 480, camera());
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].query, 0u);
  EXPECT_EQ(d[0].class_id, 0u);
  EXPECT_NEAR(d[0].score, 0.8, 1e-6);
  EXPECT_EQ(d[1].query, 1u);
  EXPECT_EQ(d[1].class_id, 1u);
  EXPECT_NEAR(d[1].score, 0.75, 1e-6);
}

TEST(DetectorPostprocess, SuppressionBy3dIouWithinAClassAnd2dIouAcrossClasses) {
  const std::vector<Detection> sorted = {
      det(0, 0.9, {0, 0, 10, 10}, {0, 0, 5}),
      det(0, 0.8, {100, 0, 110, 10}, {0.2, 0, 5}),  // same class, 3D IoU 0.8/1.2 > 0.25: gone
      det(1, 0.7, {200, 0, 210, 10}, {0.2, 0, 5}),  // other class, same 3D place, 2D apart: kept
      det(2, 0.6, {1, 0, 11, 10}, {9, 9, 9}),       // 2D IoU 90/110 > 0.5 with the first: gone
      det(0, 0.5, {300, 0, 310, 10}, {0.8, 0, 5}),  // same class, 3D IoU 0.2/1.8 < 0.25: kept
  };
  const auto kept = suppress(sorted);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].score, 0.9);
  EXPECT_EQ(kept[1].score, 0.7);
  EXPECT_EQ(kept[2].score, 0.5);
}

TEST(DetectorPostprocess, AtMostThirtyDetections) {
  std::vector<Detection> sorted;
  for (int i = 0; i < 40; ++i)
    sorted.push_back(det(0, 1.0 - i * 0.01, {i * 20.0, 0, i * 20.0 + 10, 10}, {i * 5.0, 0, 5}));
  EXPECT_EQ(suppress(sorted).size(), 30u);
}

}  // namespace
}  // namespace odam::detector

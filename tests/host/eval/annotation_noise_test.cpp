// Annotation error on ground truth (host/eval/annotation_noise.h): its spread is the configured
// one, it is the same for a scene whatever else is scored, and none leaves the boxes alone.
#include "host/eval/annotation_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "host/io/box_yaw.h"

namespace odam::eval {
namespace {

std::vector<GroundTruth> boxes(const std::string& scene, size_t n) {
  std::vector<GroundTruth> gt;
  for (size_t i = 0; i < n; ++i) gt.push_back({scene, 5, {{double(i), 1, 0.5}, {0.5, 0.6, 0.9}, 0.3}});
  return gt;
}

double stddev(const std::vector<double>& v) {
  double mean = 0, var = 0;
  for (const double x : v) mean += x / double(v.size());
  for (const double x : v) var += (x - mean) * (x - mean) / double(v.size() - 1);
  return std::sqrt(var);
}

TEST(AnnotationNoise, SpreadIsTheConfiguredOne) {
  const std::vector<GroundTruth> exact = boxes("scene0000_00", 4000);
  std::vector<GroundTruth> noisy = exact;
  perturb(noisy, {.center_m = 0.075, .yaw_deg = 5, .size_rel = 0.05, .seed = 1});
  std::vector<double> dx, dz, yaw, size;
  for (size_t i = 0; i < exact.size(); ++i) {
    dx.push_back(noisy[i].box.center[0] - exact[i].box.center[0]);
    dz.push_back(noisy[i].box.center[2] - exact[i].box.center[2]);
    // The wrapped yaw's difference, back in (-pi/2, pi/2].
    yaw.push_back(std::remainder(noisy[i].box.yaw - exact[i].box.yaw, std::numbers::pi) * 180 / std::numbers::pi);
    size.push_back(noisy[i].box.size[1] / exact[i].box.size[1] - 1);
    EXPECT_GE(noisy[i].box.yaw, 0);
    EXPECT_LT(noisy[i].box.yaw, std::numbers::pi);
  }
  // 4000 draws: a standard deviation is within about 1.1% of sigma (one standard error); allow 5%.
  EXPECT_NEAR(stddev(dx), 0.075, 0.075 * 0.05);
  EXPECT_NEAR(stddev(dz), 0.075, 0.075 * 0.05);
  EXPECT_NEAR(stddev(yaw), 5, 5 * 0.05);
  EXPECT_NEAR(stddev(size), 0.05, 0.05 * 0.05);
}

TEST(AnnotationNoise, AScenesBoxesDoNotDependOnTheOtherScenes) {
  std::vector<GroundTruth> alone = boxes("a", 5), with = boxes("b", 3);
  const std::vector<GroundTruth> a = boxes("a", 5);
  with.insert(with.end(), a.begin(), a.end());
  const AnnotationNoise n{.center_m = 0.1, .yaw_deg = 5, .size_rel = 0.05, .seed = 9};
  perturb(alone, n);
  perturb(with, n);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(alone[i].box.center, with[3 + i].box.center);
    EXPECT_EQ(alone[i].box.yaw, with[3 + i].box.yaw);
  }
  std::vector<GroundTruth> other_seed = boxes("a", 5);
  perturb(other_seed, {.center_m = 0.1, .seed = 10});
  EXPECT_NE(other_seed[0].box.center, alone[0].box.center);
}

TEST(AnnotationNoise, NoneLeavesTheBoxesAlone) {
  std::vector<GroundTruth> gt = boxes("a", 3);
  gt[1].box.yaw = -2;  // not wrapped either
  const std::vector<GroundTruth> before = gt;
  perturb(gt, {});
  for (size_t i = 0; i < gt.size(); ++i) {
    EXPECT_EQ(gt[i].box.center, before[i].box.center);
    EXPECT_EQ(gt[i].box.size, before[i].box.size);
    EXPECT_EQ(gt[i].box.yaw, before[i].box.yaw);
  }
}

}  // namespace
}  // namespace odam::eval

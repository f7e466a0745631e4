// Detector detections take the ground-truth instance of the oracle box they overlap most, the
// higher-scoring detection first, and nothing below the IoU bar.
#include "host/pipeline/instance_labels.h"

#include <gtest/gtest.h>

#include "host/eval/association.h"

namespace odam::pipeline {
namespace {

Detection det(std::array<double, 4> box, double score) {
  Detection d;
  d.box = box;
  d.score = score;
  return d;
}

TEST(InstanceLabels, BestOverlapWinsAndEachTruthIsTakenOnce) {
  io::DetectionsFile oracle;
  oracle.frames.push_back({3, {det({0, 0, 10, 10}, 1), det({20, 0, 30, 10}, 1)}, {7, 9}});
  io::DetectionsFile found;
  // Two detections on instance 7 (the higher score takes it), one on 9 with IoU 0.6 (kept),
  // one far away (nothing), and a frame the oracle has no entry for.
  found.frames.push_back(
      {3,
       {det({0, 0, 10, 9}, 0.7), det({0, 0, 10, 10}, 0.9), det({20, 0, 26, 10}, 0.8), det({50, 50, 60, 60}, 0.95)},
       {}});
  found.frames.push_back({4, {det({0, 0, 10, 10}, 0.9)}, {}});
  label_instances(found, oracle);
  EXPECT_EQ(found.frames[0].instances, (std::vector<int>{kNoInstance, 7, 9, kNoInstance}));
  EXPECT_EQ(found.frames[1].instances, (std::vector<int>{kNoInstance}));
  EXPECT_TRUE(found.has_instances);
}

}  // namespace
}  // namespace odam::pipeline

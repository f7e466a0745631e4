// The released decision rule on constructed log-assignments, and the per-frame detection limit.
#include "host/mapping/decide.h"

#include <gtest/gtest.h>

#include <cmath>

namespace odam::mapping {
namespace {

// Probabilities, (m + 1) x (n + 1) row-major, to a log-assignment.
associator::LogAssignment make(uint32_t m, uint32_t n, const std::vector<double>& p) {
  associator::LogAssignment z{m, n, {}};
  for (double v : p) z.values.push_back(float(std::log(v)));
  return z;
}

TEST(Decide, AttachNewTrackDrop) {
  // 2 tracks, 5 detections. Hungarian pairs track 0 with det 1 (0.5: matched, below 0.8 ->
  // dropped) and track 1 with det 0 (0.9: attached). Det 2: unmatched, dustbin 0.85 -> new.
  // Det 3: unmatched, dustbin 0.5 -> dropped. Det 4: unmatched (the tracks are taken), dustbin
  // exactly 0.8 -> new.
  const associator::LogAssignment z = make(2, 5,
                                           {0.05, 0.50, 0.02, 0.03, 0.40, 0.01,  //
                                            0.90, 0.04, 0.02, 0.03, 0.30, 0.01,  //
                                            0.05, 0.40, 0.85, 0.50, 0.80, 0.01});
  const std::vector<Decision> d = decide(z);
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d[0].fate, Fate::Attach);
  EXPECT_EQ(d[0].track, 1);
  EXPECT_EQ(d[1].fate, Fate::Drop);
  EXPECT_EQ(d[2].fate, Fate::NewTrack);
  EXPECT_EQ(d[3].fate, Fate::Drop);
  EXPECT_EQ(d[4].fate, Fate::NewTrack);
}

TEST(Decide, MatchedBelowAttachIsDroppedEvenWithHighDustbin) {
  // p = 0.15 > 0.1 makes it a match; 0.15 < 0.8 drops it, whatever its dustbin says.
  const associator::LogAssignment z = make(1, 1, {0.15, 0.8, 0.85, 0.1});
  const std::vector<Decision> d = decide(z);
  EXPECT_EQ(d[0].fate, Fate::Drop);
  EXPECT_EQ(d[0].track, -1);
  // At p = 0.1 it is no match: the dustbin decides.
  EXPECT_EQ(decide(make(1, 1, {0.1, 0.8, 0.85, 0.1}))[0].fate, Fate::NewTrack);
}

TEST(Decide, HungarianIsGlobal) {
  // Greedy would give det 0 to track 0 (0.95) and leave det 1 with 0.1; the optimum pairs
  // track 0 - det 1 and track 1 - det 0 (0.9 + 0.9).
  const associator::LogAssignment z = make(2, 2,
                                           {0.95, 0.90, 0.01,  //
                                            0.90, 0.10, 0.01,  //
                                            0.01, 0.01, 0.01});
  const std::vector<Decision> d = decide(z);
  EXPECT_EQ(d[0].fate, Fate::Attach);
  EXPECT_EQ(d[0].track, 1);
  EXPECT_EQ(d[1].fate, Fate::Attach);
  EXPECT_EQ(d[1].track, 0);
}

TEST(Decide, TopDetections) {
  std::vector<Detection> dets(35);
  for (size_t i = 0; i < dets.size(); ++i) dets[i].score = double((i * 8) % 35) / 35;
  const std::vector<size_t> top = top_detections(dets);
  ASSERT_EQ(top.size(), kMaxDetections);
  for (size_t k = 0; k + 1 < top.size(); ++k) EXPECT_GT(dets[top[k]].score, dets[top[k + 1]].score);
  EXPECT_DOUBLE_EQ(dets[top.back()].score, 5.0 / 35);  // the five lowest left out
  EXPECT_EQ(top_detections(std::span(dets).first(3)).size(), 3u);
}

}  // namespace
}  // namespace odam::mapping

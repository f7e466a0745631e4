// The IoU baseline: Hungarian on 1 - 3D IoU, same class only, under a threshold.
#include "host/mapping/iou_association.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace odam::mapping {
namespace {

WorldObservation obs(uint32_t cls, double x, double y = 0, double yaw = 0) {
  return {cls, 0.9, {}, {1, 1, 1}, {x, y, 0.5}, yaw, 0};
}

TEST(IouAssoc, HungarianSameClassThreshold) {
  const std::vector<MapTrack> tracks{{0, {obs(1, 0)}}, {1, {obs(1, 0.5)}}, {2, {obs(2, 3)}}};
  // Det 0 (x 0.3) overlaps both class-1 tracks, det 1 (x -0.3) only track 0 well: the optimum
  // gives det 0 to track 1 and det 1 to track 0. Det 2 is class 2 on top of track 0: new. Det 3
  // (class 2, x 3.95): IoU 0.05 / 1.95 with track 2, under 0.1: new. Det 4: class 2, x 3.2.
  const std::vector<WorldObservation> dets{obs(1, 0.3), obs(1, -0.3), obs(2, 0), obs(2, 3.95), obs(2, 3.2)};
  const std::vector<int> m = iou_associate(tracks, dets);
  EXPECT_EQ(m, (std::vector<int>{1, 0, -1, -1, 2}));
  // A stricter threshold rejects det 1 (IoU 0.7 / 1.3).
  EXPECT_EQ(iou_associate(tracks, dets, {0.6})[1], -1);
  EXPECT_TRUE(iou_associate({}, dets).size() == dets.size());
  EXPECT_TRUE(iou_associate(tracks, {}).empty());
}

TEST(IouAssoc, UsesTheTrackEstimate) {
  // The track's estimate is the mean of its observations (x 1), which the detection at x 1.1
  // overlaps (IoU 0.9 / 1.1), although neither observation alone does by more than 0.1.
  const std::vector<MapTrack> tracks{{0, {obs(1, 0.0), obs(1, 2.0)}}};
  const std::vector<WorldObservation> dets{obs(1, 1.1)};
  EXPECT_EQ(iou_associate(tracks, dets)[0], 0);
  // Yaw: a unit box turned by 45 degrees overlaps its unturned twin by an octagon (IoU 0.71).
  const std::vector<MapTrack> turned{{0, {obs(1, 5, 0, 0.785398)}}};
  EXPECT_EQ(iou_associate(turned, std::vector<WorldObservation>{obs(1, 5)})[0], 0);
}

TEST(IouAssoc, CandidatesLimitTheTracksAndKeepTheirIndices) {
  const std::vector<MapTrack> tracks{{0, {obs(1, 0)}}, {1, {obs(1, 0.5)}}, {2, {obs(2, 3)}}};
  const std::vector<WorldObservation> dets{obs(1, 0.3), obs(1, -0.3), obs(2, 3.2)};
  // Without track 1, det 0 (x 0.3) takes track 0 (IoU 0.7 / 1.3) and det 1 (x -0.3, the same IoU
  // with track 0) is left new: a tie the solver breaks by the lower cost, equal here, so only
  // one of the two may hold track 0.
  const std::vector<size_t> without_1{0, 2};
  const std::vector<int> m = iou_associate(tracks, without_1, dets);
  EXPECT_EQ(std::count(m.begin(), m.begin() + 2, 0), 1);
  EXPECT_EQ(std::count(m.begin(), m.begin() + 2, -1), 1);
  EXPECT_EQ(m[2], 2);  // the index into `tracks`, not into the candidates
  EXPECT_EQ(iou_associate(tracks, std::vector<size_t>{}, dets), (std::vector<int>{-1, -1, -1}));
}

TEST(IouAssoc, TrackIouIsZeroAcrossClasses) {
  const MapTrack track{0, {obs(1, 0)}};
  // Unit boxes 0.5 apart along x: IoU 0.5 / 1.5.
  EXPECT_NEAR(track_iou(track, obs(1, 0.5)), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(track_iou(track, obs(2, 0.5)), 0.0);
  EXPECT_EQ(track_iou(track, obs(1, 1.5)), 0.0);
}

}  // namespace
}  // namespace odam::mapping

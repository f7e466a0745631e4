// Merging split tracks: the rules on hand-made tracks, then simulated scans: split tracks of one
// chair merge, two chairs 0.6 m apart do not, and the end-of-sequence call re-fits the merged one.
#include <gtest/gtest.h>

#include "host/backend/merge.h"
#include "host/backend/scale_prior.h"
#include "host/backend/sequence_end.h"
#include "host/io/assets.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using namespace test;

mapping::WorldObservation obs(uint32_t frame, uint32_t class_id, double x = 0) {
  mapping::WorldObservation o;
  o.frame = frame;
  o.class_id = class_id;
  o.t_wo = {x, 0, 0};
  o.dims = {1, 1, 1};
  return o;
}

TEST(MergeRules, MedianClassCompatibilityAndMajority) {
  const mapping::MapTrack t{0, {obs(0, 5), obs(1, 4), obs(2, 5), obs(3, 7)}};
  EXPECT_EQ(median_class(t), 5u);  // sorted 4 5 5 7: the lower median
  EXPECT_TRUE(compatible_classes(4, 5));
  EXPECT_TRUE(compatible_classes(5, 4));
  EXPECT_TRUE(compatible_classes(1, 1));
  EXPECT_FALSE(compatible_classes(1, 5));
  const std::vector<mapping::MapTrack> tracks{t, {1, {obs(4, 4), obs(5, 4), obs(6, 4)}}};
  EXPECT_EQ(majority_class(tracks, std::vector<size_t>{0, 1}), 4u);  // four sofas, two chairs, one bookshelf
}

TEST(MergeRules, OneObservationPerFrameFromTheLongestMember) {
  const std::vector<mapping::MapTrack> tracks{{3, {obs(1, 5, 1), obs(2, 5, 1)}},
                                              {8, {obs(2, 5, 2), obs(3, 5, 2), obs(4, 5, 2)}}};
  const mapping::MapTrack m = merge_tracks(tracks, std::vector<size_t>{0, 1});
  EXPECT_EQ(m.id, 3u);
  ASSERT_EQ(m.observations.size(), 4u);
  const double expected_x[] = {1, 2, 2, 2};  // frame 2 from the longer track (x = 2)
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(m.observations[i].frame, i + 1);
    EXPECT_EQ(m.observations[i].t_wo[0], expected_x[i]);
  }
}

TEST(MergeRules, AverageLinkageAtTheThreshold) {
  // Unit boxes along x: IoU(0, 0.9) = 0.1/1.9, distance 0.947 < 0.95: merged; at 0.95 apart the
  // IoU is 0.05/1.95, distance 0.974: not. Incompatible classes never merge, however close.
  auto track = [](uint32_t id, uint32_t cls) { return mapping::MapTrack{id, {obs(id, cls)}}; };
  auto box = [](double x) { return Box3D{{x, 0, 0}, {1, 1, 1}, 0}; };
  const std::vector<mapping::MapTrack> tracks{track(0, 5), track(1, 5), track(2, 5), track(3, 1)};
  const std::vector<Box3D> boxes{box(0), box(0.9), box(5), box(5)};
  EXPECT_EQ(merge_groups(tracks, boxes), (std::vector<std::vector<size_t>>{{0, 1}, {2}, {3}}));
  const std::vector<Box3D> apart{box(0), box(0.95), box(5), box(5)};
  EXPECT_EQ(merge_groups(tracks, apart), (std::vector<std::vector<size_t>>{{0}, {1}, {2}, {3}}));
}

struct Scene {
  Box3D chair_a, chair_b;
  std::vector<mapping::MapTrack> tracks;  // chair A split in two, then chair B
  FramePoses poses;
};

// Two chairs 0.6 m apart along their width, seen along one 90-view scan; chair A's track is
// split at frame 45.
Scene two_chairs() {
  Scene s;
  s.chair_a = {{0.0, -0.3, 0.45}, {0.55, 0.5, 0.9}, 0.0};
  s.chair_b = {{0.0, 0.3, 0.45}, {0.55, 0.5, 0.9}, 0.0};
  const auto poses = scan({0, 0, 0.45}, 90, -0.6, 1.6, 71);
  for (size_t f = 0; f < poses.size(); ++f) s.poses.set(uint32_t(f), poses[f]);
  const ClassObject& c = kClassObjects[5];
  auto views = [&](const Box3D& b) {
    return views_of(implicit_surface_points(vec(b.center), b.yaw, vec(b.size) / 2, c.e1, c.e2), poses, camera());
  };
  const std::vector<View> a = views(s.chair_a), b = views(s.chair_b);
  const mapping::TrackEstimate avg_a = perturbed(s.chair_a, 0.1, 0.1, 0.2),
                               avg_b = perturbed(s.chair_b, 0.1, 0.1, -0.2);
  s.tracks.push_back(track_of({a.begin(), a.begin() + 45}, avg_a, 5, 0, 72));
  s.tracks.push_back(track_of({a.begin() + 45, a.end()}, avg_a, 5, 1, 73));
  s.tracks.push_back(track_of(b, avg_b, 5, 2, 74));
  return s;
}

TEST(Merge, SplitTracksMergeDistinctChairsDoNot) {
  const Scene s = two_chairs();
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));
  std::vector<Box3D> boxes;
  for (const mapping::MapTrack& t : s.tracks)
    boxes.push_back(fit_object(5, mapping::estimate(t), track_views(t, s.poses), camera(), &prior, {}).box);
  EXPECT_GT(odam::iou(boxes[0], s.chair_a), 0.8);
  EXPECT_GT(odam::iou(boxes[1], s.chair_a), 0.8);
  EXPECT_GT(odam::iou(boxes[2], s.chair_b), 0.8);
  EXPECT_EQ(merge_groups(s.tracks, boxes), (std::vector<std::vector<size_t>>{{0, 1}, {2}}));
}

mapping::TrackStore store_of(const std::vector<mapping::MapTrack>& tracks) {
  mapping::TrackStore store;
  for (const mapping::MapTrack& t : tracks) {
    const size_t k = store.start(t.observations.front());
    for (size_t i = 1; i < t.observations.size(); ++i) store.attach(k, t.observations[i]);
  }
  return store;
}

TEST(Merge, SequenceEndFitsMergesAndRefits) {
  const Scene s = two_chairs();
  const mapping::TrackStore store = store_of(s.tracks);
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));
  const std::vector<MappedObject> map = finish_sequence(store, s.poses, camera(), &prior);
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map[0].id, 0u);
  EXPECT_EQ(map[0].tracks, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(map[0].frames.size(), 90u);
  EXPECT_EQ(map[0].fit.usable_views, 90);
  EXPECT_EQ(map[0].class_id, 5u);
  EXPECT_GT(odam::iou(map[0].fit.box, s.chair_a), 0.9);
  EXPECT_EQ(map[1].tracks, (std::vector<uint32_t>{2}));
  EXPECT_GT(odam::iou(map[1].fit.box, s.chair_b), 0.9);
  EXPECT_NEAR(map[1].score, 0.9, 1e-12);
}

TEST(Merge, SequenceEndLeavesOutObjectsSeenInFewFrames) {
  // Chair A split into two 45-frame tracks, chair B seen in 30 frames only. The limit applies to
  // the merged objects: A (90 frames) stays at a limit of 50 though each of its parts has 45.
  Scene s = two_chairs();
  s.tracks[2].observations.resize(30);
  const mapping::TrackStore store = store_of(s.tracks);
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));
  SequenceOptions o;
  o.min_frames = 50;
  const std::vector<MappedObject> kept = finish_sequence(store, s.poses, camera(), &prior, o);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].id, 0u);
  EXPECT_EQ(kept[0].tracks, (std::vector<uint32_t>{0, 1}));
  o.min_frames = 30;
  const std::vector<MappedObject> both = finish_sequence(store, s.poses, camera(), &prior, o);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1].id, 1u);
  EXPECT_EQ(both[1].frames.size(), 30u);
}

TEST(Merge, FramesInViewCountsThePosesThatSeeAPoint) {
  // Every pose of the scan is 2.2-3.0 m from the chairs and aimed within 0.25 m of them, and the
  // camera's half-angles are 29 and 22 degrees: chair B's centre, 0.3 m off the target, is in
  // every view (at most 14 degrees off axis); a point 100 m above the target is in none.
  const Scene s = two_chairs();
  EXPECT_EQ(frames_in_view({0.0, 0.3, 0.45}, s.poses, camera()), 90u);
  EXPECT_EQ(frames_in_view({0.0, 0.0, 100.0}, s.poses, camera()), 0u);
  EXPECT_EQ(frames_in_view({0.0, 0.3, 0.45}, FramePoses{}, camera()), 0u);
}

TEST(Merge, SequenceEndKeepsAShortObjectSeenInEnoughOfTheFramesItWasInView) {
  // Chair B seen in 30 of the 90 frames that had it in view (the test above), under a limit of 50
  // frames: kept when the share asked for is at most 30 / 90, dropped above; and with only 4
  // frames (fewer than kMinSeenFrames) dropped at any share.
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));
  SequenceOptions o;
  o.min_frames = 50;
  auto objects = [&](size_t b_frames, double share) {  // chair B's first b_frames observations
    Scene s = two_chairs();
    s.tracks[2].observations.resize(b_frames);
    o.min_seen_share = share;
    return finish_sequence(store_of(s.tracks), s.poses, camera(), &prior, o).size();
  };
  EXPECT_EQ(objects(30, 0.0), 1u);
  EXPECT_EQ(objects(30, 0.33), 2u);
  EXPECT_EQ(objects(30, 0.34), 1u);
  EXPECT_EQ(objects(kMinSeenFrames - 1, 0.01), 1u);
  EXPECT_EQ(objects(kMinSeenFrames, 0.01), 2u);
}

}  // namespace
}  // namespace odam::backend

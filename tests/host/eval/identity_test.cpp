// Association scored by identity on constructed assignments, with IDF1, ID switches and
// fragmentations counted by hand from their definitions (host/eval/identity.h).
#include "host/eval/identity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace odam::eval {
namespace {

// Detections of `instance` in frames [from, to), each joining `track`.
void on_track(std::vector<AssignedDetection>& d, int instance, int track, uint32_t from, uint32_t to) {
  for (uint32_t f = from; f < to; ++f) d.push_back({track, instance, f});
}

// The README's trashbin: 39 frames, split into tracks of 18, 17 and 4 frames with no gap.
// Identity matching: the trashbin gets track 5 (18 frames), so IDTP = 18; 39 object frames and
// 39 track frames: IDF1 = 2*18 / (39+39) = 36/78. ID switches: 5 -> 6 and 6 -> 7, 2.
// Fragmentations: it is never untracked, 0. The matching accuracy calls each track's majority
// right, so it scores this 39/39.
TEST(Identity, AnObjectSplitIntoThreeTracks) {
  std::vector<AssignedDetection> d;
  on_track(d, 3, 5, 0, 18);
  on_track(d, 3, 6, 18, 35);
  on_track(d, 3, 7, 35, 39);
  const IdentityScore s = identity_scores(d);
  EXPECT_EQ(s.idtp, 18);
  EXPECT_EQ(s.object_frames, 39);
  EXPECT_EQ(s.track_frames, 39);
  EXPECT_DOUBLE_EQ(s.idf1(), 36.0 / 78);
  EXPECT_EQ(s.switches, 2);
  EXPECT_EQ(s.fragmentations, 0);
  ASSERT_EQ(s.objects.size(), 1u);
  const ObjectIdentity& o = s.objects[0];
  EXPECT_EQ(o.instance, 3);
  EXPECT_EQ(o.tracks, 3);
  EXPECT_EQ(o.identity_track, 5);
  EXPECT_EQ(o.on_identity, 18);
  EXPECT_EQ(o.elsewhere, 21);
  EXPECT_EQ(o.dropped, 0);
  EXPECT_EQ(association_accuracy(d).accuracy(), 1.0);
}

// Object A on track 1 in frames 0-4 and on track 2 in frames 5-8; object B on track 1 in frames
// 5-8 (track 1 went over from A to B). Overlaps: A-1 5, A-2 4, B-1 4, B-2 0. Taking the largest
// first would leave B nothing: 5. The best one-to-one matching is A-2 and B-1: IDTP 8.
// 13 object frames, 13 track frames: IDF1 = 16/26. A switches once (1 -> 2), B never.
TEST(Identity, TheMatchingMaximisesTheTotalNotEachObject) {
  std::vector<AssignedDetection> d;
  on_track(d, 10, 1, 0, 5);
  on_track(d, 10, 2, 5, 9);
  on_track(d, 11, 1, 5, 9);
  const IdentityScore s = identity_scores(d);
  EXPECT_EQ(s.idtp, 8);
  EXPECT_EQ(s.object_frames, 13);
  EXPECT_EQ(s.track_frames, 13);
  EXPECT_DOUBLE_EQ(s.idf1(), 16.0 / 26);
  EXPECT_EQ(s.switches, 1);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].identity_track, 2);
  EXPECT_EQ(s.objects[0].on_identity, 4);
  EXPECT_EQ(s.objects[0].elsewhere, 5);
  EXPECT_EQ(s.objects[0].switches, 1);
  EXPECT_EQ(s.objects[1].identity_track, 1);
  EXPECT_EQ(s.objects[1].on_identity, 4);
  EXPECT_EQ(s.objects[1].switches, 0);
}

// Frames 0-9 of one object: track 1 in 0-2, dropped in 3-4, track 1 in 5-6, dropped in 7,
// track 2 in 8, dropped in 9. Fragmentations: tracked -> untracked at 3 and at 7, each resumed
// later; the drop at 9 is never resumed: 2. ID switches: back on track 1 after the gap is none,
// 1 -> 2 at frame 8 is one. IDTP: track 1's 5 frames; 10 object frames, 6 track frames:
// IDF1 = 10/16.
TEST(Identity, DroppedDetectionsFragmentATrajectory) {
  std::vector<AssignedDetection> d;
  on_track(d, 4, 1, 0, 3);
  on_track(d, 4, -1, 3, 5);
  on_track(d, 4, 1, 5, 7);
  on_track(d, 4, -1, 7, 8);
  on_track(d, 4, 2, 8, 9);
  on_track(d, 4, -1, 9, 10);
  const IdentityScore s = identity_scores(d);
  EXPECT_EQ(s.fragmentations, 2);
  EXPECT_EQ(s.switches, 1);
  EXPECT_EQ(s.idtp, 5);
  EXPECT_EQ(s.object_frames, 10);
  EXPECT_EQ(s.track_frames, 6);
  EXPECT_DOUBLE_EQ(s.idf1(), 10.0 / 16);
  EXPECT_DOUBLE_EQ(s.idp(), 5.0 / 6);
  EXPECT_DOUBLE_EQ(s.idr(), 5.0 / 10);
  EXPECT_EQ(s.objects[0].dropped, 4);
  EXPECT_EQ(s.objects[0].on_identity, 5);
  EXPECT_EQ(s.objects[0].elsewhere, 1);
}

// Frame order comes from `frame`, not from the order of the list: the same detections as a
// single track with frames shuffled give no switch. A dropped frame before the first tracked one
// is no fragmentation.
TEST(Identity, FramesAreOrderedByTheirIds) {
  const std::vector<AssignedDetection> d = {{7, 1, 3}, {-1, 1, 0}, {7, 1, 1}, {7, 1, 2}};
  const IdentityScore s = identity_scores(d);
  EXPECT_EQ(s.fragmentations, 0);
  EXPECT_EQ(s.switches, 0);
  EXPECT_EQ(s.idtp, 3);
  EXPECT_EQ(s.objects[0].dropped, 1);
}

// Frame 0: object 1 on track 1. Frame 1: two detections of it, on track 2 (first) and track 1:
// it stays matched to track 1, its last track, so no switch; the one on track 2 is a track
// frame that no object frame matches (IDFP). Frame 2: only on track 2, a switch. A detection of
// nothing on track 1 is left out. IDTP: track 1 in frames 0 and 1, 2; object frames 3, track
// frames 4: IDF1 = 4/7.
TEST(Identity, DuplicatesKeepTheLastTrackAndSpuriousDetectionsAreLeftOut) {
  const std::vector<AssignedDetection> d = {{1, 1, 0}, {2, 1, 1}, {1, 1, 1}, {2, 1, 2}, {1, kNoInstance, 2}};
  const IdentityScore s = identity_scores(d);
  EXPECT_EQ(s.switches, 1);
  EXPECT_EQ(s.idtp, 2);
  EXPECT_EQ(s.object_frames, 3);
  EXPECT_EQ(s.track_frames, 4);
  EXPECT_DOUBLE_EQ(s.idf1(), 4.0 / 7);
  EXPECT_EQ(s.objects[0].tracks, 2);
}

// An object whose detections were all dropped gets no track; more objects than tracks leave one
// unmatched. Object 1 on track 0 in frames 0-2, object 2 on track 0 in frames 3-4, object 3
// dropped in frames 0-1: IDTP 3 (object 1), object frames 7, track frames 5: IDF1 = 6/12.
TEST(Identity, UnmatchedObjectsGetNoTrack) {
  std::vector<AssignedDetection> d;
  on_track(d, 1, 0, 0, 3);
  on_track(d, 2, 0, 3, 5);
  on_track(d, 3, -1, 0, 2);
  const IdentityScore s = identity_scores(d);
  EXPECT_EQ(s.idtp, 3);
  EXPECT_DOUBLE_EQ(s.idf1(), 6.0 / 12);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[1].identity_track, -1);
  EXPECT_EQ(s.objects[1].elsewhere, 2);
  EXPECT_EQ(s.objects[2].identity_track, -1);
  EXPECT_EQ(s.objects[2].tracks, 0);
  EXPECT_EQ(s.objects[2].dropped, 2);
}

TEST(Identity, PoolingAddsTheCounts) {
  std::vector<AssignedDetection> a, b;
  on_track(a, 1, 0, 0, 4);  // IDTP 4 of 4 and 4
  on_track(b, 1, 0, 0, 2);  // IDTP 2, then 2 frames on track 1: 4 and 4
  on_track(b, 1, 1, 2, 4);
  IdentityScore s = identity_scores(a);
  s.add(identity_scores(b));
  EXPECT_EQ(s.idtp, 6);
  EXPECT_DOUBLE_EQ(s.idf1(), 12.0 / 16);
  EXPECT_EQ(s.switches, 1);
  EXPECT_EQ(s.objects.size(), 2u);
}

TEST(Identity, EmptyGivesZeroWithoutNaN) {
  const IdentityScore s = identity_scores({});
  for (const double v : {s.idf1(), s.idp(), s.idr()}) {
    EXPECT_FALSE(std::isnan(v));
    EXPECT_EQ(v, 0.0);
  }
  EXPECT_TRUE(s.objects.empty());
  EXPECT_EQ(identity_scores(std::vector<AssignedDetection>{{-1, kNoInstance, 0}}).track_frames, 0);
}

}  // namespace
}  // namespace odam::eval

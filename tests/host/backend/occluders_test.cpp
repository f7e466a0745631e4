// Occluded sides (backend/occluders.h): which sides of a detection a nearer detection of the same
// frame reaches across, against boxes drawn by hand, and what the fit does with them
// (FitOptions::occluded_short_weight): a side cut short by an occluder in front no longer shrinks
// the object, and sides that are not marked are fitted as before.
#include <gtest/gtest.h>

#include <random>

#include "host/backend/occluders.h"
#include "host/backend/track_views.h"
#include "host/core/box3d.h"
#include "reference/scenes/backend.h"

namespace odam::backend {
namespace {

using Sides = std::array<bool, 4>;  // x1, y1, x2, y2
const std::array<double, 4> kChair{100, 100, 150, 200};

Sides sides_of(const std::vector<Occluder>& others) { return covered_sides(kChair, 3.0, others); }

TEST(Occluders, ATableInFrontCoversTheChairsBottomOnly) {
  // The table's top edge is where the chair's visible box ends: its box starts at y 180, inside the
  // chair's (within the 8 px tolerance of y2 = 200 and beyond it), and spans the chair's width.
  EXPECT_EQ(sides_of({{{80, 180, 220, 300}, 2.0}}), (Sides{false, false, false, true}));
  // It also covers the bottom when it starts just below the side, within the tolerance.
  EXPECT_EQ(sides_of({{{80, 205, 220, 300}, 2.0}}), (Sides{false, false, false, true}));
  // Not when it starts beyond the tolerance: then something else ends the chair.
  EXPECT_EQ(sides_of({{{80, 209, 220, 300}, 2.0}}), Sides{});
}

TEST(Occluders, OnlyANearerDetectionOccludes) {
  EXPECT_EQ(sides_of({{{80, 180, 220, 300}, 4.0}}), Sides{});   // behind the chair
  EXPECT_EQ(sides_of({{{80, 180, 220, 300}, 2.95}}), Sides{});  // level with it: within the 0.1 m gap
  EXPECT_EQ(sides_of({{{80, 180, 220, 300}, 2.85}}), (Sides{false, false, false, true}));
}

TEST(Occluders, ASmallObjectInsideTheBoxCutsNoSide) {
  // A display in front of a bookshelf hides part of it but none of its edges.
  EXPECT_EQ(sides_of({{{110, 120, 140, 160}, 2.0}}), Sides{});
}

TEST(Occluders, AnOccluderBesideTheBoxCoversTheSideItSpans) {
  // To the left, overlapping 4 px and spanning the full height: x1 only. It reaches over y1 too,
  // but along 4 of y1's 50 px, under the 30 % the side needs.
  EXPECT_EQ(sides_of({{{40, 90, 104, 210}, 2.0}}), (Sides{true, false, false, false}));
  // Spanning a quarter of the height: under 30 % of the side.
  EXPECT_EQ(sides_of({{{40, 100, 104, 125}, 2.0}}), Sides{});
  // Above and to the right, spanning both sides.
  EXPECT_EQ(sides_of({{{120, 40, 300, 150}, 2.0}}), (Sides{false, true, true, false}));
}

TEST(Occluders, DepthIsTheCameraZOfTheCentre) {
  // A camera at (1, 2, 0.5) looking along world +y (camera x = world x, camera y = world -z).
  Eigen::Matrix4d t_wc = Eigen::Matrix4d::Identity();
  t_wc.block<3, 3>(0, 0) << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  t_wc.block<3, 1>(0, 3) << 1, 2, 0.5;
  EXPECT_NEAR(camera_depth({1, 5, 0.5}, t_wc), 3.0, 1e-12);
  EXPECT_NEAR(camera_depth({4, 2.5, -3}, t_wc), 0.5, 1e-12);
}

TEST(Occluders, TrackViewsMarkWhatAnotherTrackInFrontCovers) {
  // Frame 0: the chair 3 m ahead, the table 2 m ahead and in front of its bottom. Frame 1: the
  // table is not seen. The identity pose looks along world +z.
  FramePoses poses;
  poses.set(0, Eigen::Matrix4d::Identity());
  poses.set(1, Eigen::Matrix4d::Identity());
  mapping::WorldObservation chair0, chair1, table0;
  chair0.box = chair1.box = kChair;
  chair0.t_wo = chair1.t_wo = {0, 0, 3};
  chair1.frame = 1;
  table0.box = {80, 180, 220, 300};
  table0.t_wo = {0, 0.3, 2};
  const std::vector<mapping::MapTrack> tracks{{0, {chair0, chair1}}, {1, {table0}}};
  const FrameOccluders occluders(tracks, poses);
  const std::vector<View> chair = track_views(tracks[0], poses, &occluders);
  ASSERT_EQ(chair.size(), 2u);
  EXPECT_EQ(chair[0].occluded, (Sides{false, false, false, true}));
  EXPECT_EQ(chair[1].occluded, Sides{});
  EXPECT_EQ(track_views(tracks[1], poses, &occluders)[0].occluded, Sides{});  // the table is in front
  EXPECT_EQ(track_views(tracks[0], poses)[0].occluded, Sides{});              // no occluders given
}

using namespace test;

TEST(Occluders, ABottomCutByAMarkedOccluderNoLongerShrinksTheObject) {
  double symmetric = 0, marked = 0;
  for (int cls = 0; cls < 8; ++cls) {
    Simulated c = simulate_class(cls, 40, 500 + uint32_t(cls));
    // An occluder in front of the bottom in 80 % of the views, cutting 20-50 % of the height
    // (as occlude_bottom), and marked there.
    std::mt19937 rng(600 + uint32_t(cls));
    std::uniform_real_distribution<double> u(0, 1), cut(0.2, 0.5);
    for (View& v : c.views)
      if (u(rng) < 0.8) v.box[3] -= cut(rng) * (v.box[3] - v.box[1]), v.occluded[3] = true;
    FitOptions o;
    symmetric += odam::iou(fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box, c.truth) / 8;
    o.occluded_short_weight = 0.1;
    marked += odam::iou(fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box, c.truth) / 8;
  }
  std::printf("bottom cut in 80%% of the views: mean IoU %.3f symmetric, %.3f with marked sides at 0.1\n", symmetric,
              marked);
  EXPECT_LT(symmetric, 0.7);
  EXPECT_GT(marked, 0.9);
}

TEST(Occluders, UnmarkedSidesAreFittedAsBefore) {
  for (int cls = 0; cls < 8; ++cls) {
    const Simulated c = simulate_class(cls, 40, 700 + uint32_t(cls));
    FitOptions o;
    const Box3D before = fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box;
    o.occluded_short_weight = 0.1;
    const Box3D after = fit_object(uint32_t(cls), c.average, c.views, camera(), &bundled_prior(), o).box;
    for (size_t a = 0; a < 3; ++a) {
      EXPECT_EQ(before.center[a], after.center[a]) << cls;
      EXPECT_EQ(before.size[a], after.size[a]) << cls;
    }
    EXPECT_EQ(before.yaw, after.yaw) << cls;
  }
}

}  // namespace
}  // namespace odam::backend

// Upright yaw-oriented 3D IoU against answers worked out by hand.
#include "host/core/box3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace odam::eval {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSqrt2 = std::numbers::sqrt2;

Box3D box(double x, double y, double z, double sx, double sy, double sz, double yaw = 0) {
  return {{x, y, z}, {sx, sy, sz}, yaw};
}

TEST(Box3dIoU, IdenticalBoxesGiveOne) {
  EXPECT_NEAR(iou(box(0, 0, 0, 1, 1, 1), box(0, 0, 0, 1, 1, 1)), 1.0, 1e-12);
  const Box3D turned = box(3.5, -2, 1, 0.4, 1.7, 0.9, 0.7);
  EXPECT_NEAR(iou(turned, turned), 1.0, 1e-12);
}

TEST(Box3dIoU, DisjointBoxesGiveZero) {
  EXPECT_EQ(iou(box(0, 0, 0, 1, 1, 1), box(3, 0, 0, 1, 1, 1)), 0.0);
  // Same footprint, apart in z.
  EXPECT_EQ(iou(box(0, 0, 0, 1, 1, 1), box(0, 0, 2, 1, 1, 1)), 0.0);
}

TEST(Box3dIoU, TouchingFacesGiveZero) {
  EXPECT_EQ(iou(box(0.5, 0.5, 0.5, 1, 1, 1), box(1.5, 0.5, 0.5, 1, 1, 1)), 0.0);  // side by side
  EXPECT_EQ(iou(box(0, 0, 0.5, 1, 1, 1), box(0, 0, 1.5, 1, 1, 1)), 0.0);          // stacked
  // Turned by 30°, the second box one width further along the first one's own x axis.
  const double yaw = kPi / 6;
  EXPECT_NEAR(iou(box(0, 0, 0, 1, 2, 1, yaw), box(std::cos(yaw), std::sin(yaw), 0, 1, 2, 1, yaw)), 0.0, 1e-12);
}

TEST(Box3dIoU, NestedBoxesGiveTheVolumeRatio) {
  EXPECT_NEAR(iou(box(0, 0, 0, 2, 2, 2), box(0, 0, 0, 1, 1, 1)), 1.0 / 8, 1e-12);
  // A unit cube turned by 45° (half-diagonal 0.71) inside a 4 m cube, off centre.
  EXPECT_NEAR(iou(box(0, 0, 0, 4, 4, 4), box(0.5, -0.5, 1, 1, 1, 1, kPi / 4)), 1.0 / 64, 1e-12);
}

TEST(Box3dIoU, InscribedTurnedSquareTouchesTheEdgesWithItsCorners) {
  // A square of side 1/√2 turned by 45° has its corners at the midpoints of the unit square's
  // edges: the footprint overlap is its whole area, 1/2.
  const Box3D outer = box(0, 0, 0, 1, 1, 1), inner = box(0, 0, 0, 1 / kSqrt2, 1 / kSqrt2, 1, kPi / 4);
  EXPECT_NEAR(footprint_overlap(outer, inner), 0.5, 1e-12);
  EXPECT_NEAR(iou(outer, inner), 0.5, 1e-12);
}

TEST(Box3dIoU, UnitCubesTurnedBy45DegreesMeetInARegularOctagon) {
  // The unit square and its 45° turn about the same centre overlap in a regular octagon of area
  // 2(√2-1); with equal z ranges IoU = (2√2-2) / (2 - (2√2-2)) = 1/√2.
  const Box3D a = box(1, 2, 3, 1, 1, 1), b = box(1, 2, 3, 1, 1, 1, kPi / 4);
  EXPECT_NEAR(footprint_overlap(a, b), 2 * (kSqrt2 - 1), 1e-12);
  EXPECT_NEAR(iou(a, b), (2 * kSqrt2 - 2) / (2 - (2 * kSqrt2 - 2)), 1e-12);
  EXPECT_NEAR(iou(a, b), 1 / kSqrt2, 1e-12);
  EXPECT_NEAR(iou(b, a), 1 / kSqrt2, 1e-12);
}

TEST(Box3dIoU, PartialZOverlap) {
  // z in [0,1] and [0.5,2]: intersection 0.5, union 1 + 1.5 - 0.5 = 2.
  EXPECT_NEAR(iou(box(0, 0, 0.5, 1, 1, 1), box(0, 0, 1.25, 1, 1, 1.5)), 0.25, 1e-12);
}

TEST(Box3dIoU, ShiftedPair) {
  // 2 m cubes, shifted by (1, 0.5, 0): overlap 1 x 1.5 x 2 = 3, union 8 + 8 - 3 = 13.
  EXPECT_NEAR(iou(box(0, 0, 0, 2, 2, 2), box(1, 0.5, 0, 2, 2, 2)), 3.0 / 13, 1e-12);
}

TEST(Box3dIoU, YawTurnsTheSizeAxes) {
  // 2 x 1 x 1 and the same box turned by 90°: the footprints cross in a unit square.
  EXPECT_NEAR(iou(box(0, 0, 0, 2, 1, 1), box(0, 0, 0, 2, 1, 1, kPi / 2)), 1.0 / 3, 1e-12);
  // Turned by 180° it is the same box.
  EXPECT_NEAR(iou(box(0, 0, 0, 2, 1, 1), box(0, 0, 0, 2, 1, 1, kPi)), 1.0, 1e-12);
}

TEST(Box3dIoU, FarFromTheOriginKeepsItsPrecision) {
  EXPECT_NEAR(iou(box(1e6, -1e6, 0, 2, 2, 2), box(1e6 + 1, -1e6 + 0.5, 0, 2, 2, 2)), 3.0 / 13, 1e-9);
}

TEST(Box3dIoU, DegenerateBoxesGiveZeroAndNoNaN) {
  const Box3D flat = box(0, 0, 0, 1, 1, 0), point = box(0, 0, 0, 0, 0, 0);
  EXPECT_EQ(iou(flat, flat), 0.0);
  EXPECT_EQ(iou(point, point), 0.0);
  EXPECT_EQ(iou(point, box(0, 0, 0, 1, 1, 1)), 0.0);
  EXPECT_EQ(iou(box(0, 0, 0, 1, 1, 1), flat), 0.0);
  EXPECT_EQ(footprint_overlap(point, point), 0.0);
}

}  // namespace
}  // namespace odam::eval

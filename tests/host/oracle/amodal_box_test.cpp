// The amodal box against hand-computed projections: a cube straight ahead, a cube cut by the
// near plane, boxes behind the camera or beside the image, and the yaw turning the footprint.
#include "host/oracle/amodal_box.h"
#include "host/core/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace odam::oracle {
namespace {

// fx = fy = 100, principal point (160, 120), 320x240.
CameraModel camera() {
  CameraModel c;
  c.k << 100, 0, 160, 0, 100, 120, 0, 0, 1;
  c.width = 320;
  c.height = 240;
  return c;
}

// Camera-to-world identity: the camera frame is the world frame (z ahead of the camera, which is
// also the box's "up"; amodal_box does not care which way is up).
const Eigen::Matrix4d kIdentity = Eigen::Matrix4d::Identity();

void expect_box(const std::optional<std::array<double, 4>>& got, const std::array<double, 4>& want) {
  ASSERT_TRUE(got.has_value());
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR((*got)[i], want[i], 1e-9) << "side " << i;
}

TEST(AmodalBox, CubeAheadProjectsItsNearFace) {
  // Corners (+-1, +-1, 3) and (+-1, +-1, 5): the near face bounds the projection, 100 / 3 px each way.
  expect_box(amodal_box({{0, 0, 4}, {2, 2, 2}, 0}, kIdentity, camera()),
             {160 - 100.0 / 3, 120 - 100.0 / 3, 160 + 100.0 / 3, 120 + 100.0 / 3});
}

TEST(AmodalBox, OffCentreBoxAndCameraPose) {
  // The same cube 1 m to the right, seen by a camera moved 1 m to the right: the same box.
  Eigen::Matrix4d t_wc = kIdentity;
  t_wc(0, 3) = 1;
  expect_box(amodal_box({{1, 0, 4}, {2, 2, 2}, 0}, t_wc, camera()),
             {160 - 100.0 / 3, 120 - 100.0 / 3, 160 + 100.0 / 3, 120 + 100.0 / 3});
  // Without moving the camera: x in [0, 2] at depth 3 -> u in [160, 226.67]; at depth 5 -> [160, 200].
  expect_box(amodal_box({{1, 0, 4}, {2, 2, 2}, 0}, kIdentity, camera()),
             {160, 120 - 100.0 / 3, 160 + 200.0 / 3, 120 + 100.0 / 3});
}

TEST(AmodalBox, YawTurnsTheBoxAboutItsZAxis) {
  // Turned 45 degrees about z (the optical axis here): the square face becomes a diamond whose
  // half-diagonal is sqrt(2) m at depth 3.
  const double r = 100 * std::sqrt(2.0) / 3;
  expect_box(amodal_box({{0, 0, 4}, {2, 2, 2}, std::numbers::pi / 4}, kIdentity, camera()),
             {160 - r, 120 - r, 160 + r, 120 + r});
}

TEST(AmodalBox, NearPlaneCutsTheBoxAndTheImageClipsIt) {
  // Depths -0.5..1.5: the edges along z cross the near plane at (+-1, +-1, 0.05), 2000 px out.
  expect_box(amodal_box({{0, 0, 0.5}, {2, 2, 2}, 0}, kIdentity, camera()), {0, 0, 320, 240});
  // A thin slab 0.2 m wide whose near part is cut: x in [0.9, 1.1] at depth 0.05 -> u >= 1960, off the image;
  // at depth 1.5, u in [220, 233.3]; so the box is the far face's and the cut's hull, clipped at 320.
  expect_box(amodal_box({{1, 0, 0.5}, {0.2, 0.2, 2}, 0}, kIdentity, camera()), {160 + 100 * 0.9 / 1.5, 0, 320, 240});
}

TEST(AmodalBox, NothingWhenBehindTheCameraOrBesideTheImage) {
  EXPECT_FALSE(amodal_box({{0, 0, -3}, {1, 1, 1}, 0}, kIdentity, camera()).has_value());
  EXPECT_FALSE(amodal_box({{0, 0, 0.02}, {1, 1, 0.02}, 0}, kIdentity, camera()).has_value());  // all nearer than 0.05
  EXPECT_FALSE(amodal_box({{20, 0, 3}, {1, 1, 1}, 0}, kIdentity, camera()).has_value());       // u > 320
}

}  // namespace
}  // namespace odam::oracle

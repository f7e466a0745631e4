// The photographic effects against their definitions: the radial model's pixel mapping, pose
// interpolation on the shortest arc, effects that vanish when their amounts are zero, blur that
// mixes the views along the motion while the instance image stays sharp, and distortion that
// moves a square to where the model says.
#include "host/synth/photo.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "host/synth/primitives.h"

namespace odam::synth {
namespace {

Pinhole test_camera() { return {100, 100, 80, 60, 160, 120}; }

// A wall 3 m ahead of a camera at the origin looking along +z, and a 0.4 m square (instance 5)
// just in front of it, off the image centre towards a corner.
Scene wall_scene() {
  Scene s;
  const Surface grey = make_surface(s.mesh, {0.5f, 0.5f, 0.5f});
  add_quad(s.mesh, {Eigen::Vector3f(-6, -6, 3), {6, -6, 3}, {6, 6, 3}, {-6, 6, 3}}, -Eigen::Vector3f::UnitZ(), grey);
  Mesh square;
  add_quad(square, {Eigen::Vector3f(1.6f, 0.8f, 2.9f), {2.0f, 0.8f, 2.9f}, {2.0f, 1.2f, 2.9f}, {1.6f, 1.2f, 2.9f}},
           -Eigen::Vector3f::UnitZ(), make_surface(square, {0.9f, 0.1f, 0.1f}));
  s.mesh.append(square, Eigen::Isometry3f::Identity(), 5);
  return s;
}

Eigen::Vector2d centroid(const Frame& f, const Pinhole& c, uint16_t instance) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double n = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x)
      if (f.instance[size_t(y) * size_t(c.width) + size_t(x)] == instance) sum += Eigen::Vector2d(x, y), ++n;
  return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(-1, -1);
}

TEST(Photo, UndistortedPixelFollowsTheRadialModel) {
  const Pinhole c = test_camera();
  PhotoEffects e;
  e.k1 = 0.05f, e.k2 = -0.01f;
  EXPECT_TRUE(undistorted_pixel(80, 60, c, e).isApprox(Eigen::Vector2d(80, 60)));
  // Normalised (0.5, -0.3): r^2 = 0.34, factor 1 + 0.05 * 0.34 - 0.01 * 0.34^2.
  const double f = 1 + 0.05 * 0.34 - 0.01 * 0.34 * 0.34;
  const Eigen::Vector2d p = undistorted_pixel(130, 30, c, e);
  EXPECT_NEAR(p.x(), 80 + 50 * f, 1e-5);
  EXPECT_NEAR(p.y(), 60 - 30 * f, 1e-5);
}

TEST(Photo, PosesInterpolateLinearlyAndAlongTheShortestArc) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity(), b = Eigen::Matrix4d::Identity();
  b.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.block<3, 1>(0, 3) = Eigen::Vector3d(1, 2, -2);
  EXPECT_TRUE(interpolate_pose(a, b, 0).isApprox(a, 1e-12));
  EXPECT_TRUE(interpolate_pose(a, b, 1).isApprox(b, 1e-12));
  const Eigen::Matrix4d m = interpolate_pose(a, b, 0.25);
  EXPECT_TRUE(Eigen::Matrix3d(m.block<3, 3>(0, 0))
                  .isApprox(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_TRUE(Eigen::Vector3d(m.block<3, 1>(0, 3)).isApprox(Eigen::Vector3d(0.25, 0.5, -0.5), 1e-12));
}

TEST(Photo, NoBlurAndNoDistortionIsTheSharpFrame) {
  const Scene s = wall_scene();
  const Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  const Frame sharp = render_frame(s, pose, test_camera(), 2, 3);
  PhotoEffects none;
  const Frame a = render_photo(s, pose, pose, test_camera(), 2, 3, none);
  EXPECT_EQ(a.rgb, sharp.rgb);
  EXPECT_EQ(a.instance, sharp.instance);
  PhotoEffects still;  // blur, but the camera did not move
  still.blur = 0.5f;
  EXPECT_EQ(render_photo(s, pose, pose, test_camera(), 2, 3, still).rgb, sharp.rgb);
}

TEST(Photo, BlurMixesTheViewsAlongTheMotionAndKeepsTheInstancesSharp) {
  const Scene s = wall_scene();
  const Pinhole c = test_camera();
  const Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d previous = pose;
  previous(0, 3) = -0.3;  // moved 0.3 m to the right since the last frame
  PhotoEffects e;
  e.blur = 1;
  e.blur_samples = 4;
  const Frame blurred = render_photo(s, pose, previous, c, 1, 0, e);
  const Frame sharp = render_frame(s, pose, c, 1, 0);
  EXPECT_EQ(blurred.instance, sharp.instance);
  EXPECT_NE(blurred.rgb, sharp.rgb);
  // Each pixel is a mean of the shutter's views: within their range.
  std::vector<uint8_t> lo = sharp.rgb, hi = sharp.rgb;
  for (int k = 1; k < 4; ++k) {
    const Frame v = render_frame(s, interpolate_pose(previous, pose, 1 - k / 3.0), c, 1, 0);
    for (size_t i = 0; i < lo.size(); ++i) lo[i] = std::min(lo[i], v.rgb[i]), hi[i] = std::max(hi[i], v.rgb[i]);
  }
  for (size_t i = 0; i < lo.size(); ++i) {
    EXPECT_GE(blurred.rgb[i], lo[i]) << i;
    EXPECT_LE(blurred.rgb[i], hi[i]) << i;
  }
}

TEST(Photo, DistortionMovesContentWhereTheModelSays) {
  const Scene s = wall_scene();
  const Pinhole c = test_camera();
  const Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  PhotoEffects e;
  e.k1 = 0.3f;  // beyond the drawn range, so the shift (about 9 px here) stands out of the pixel grid
  const Frame sharp = render_frame(s, pose, c, 1, 0), warped = render_photo(s, pose, pose, c, 1, 0, e);
  const Eigen::Vector2d u = centroid(sharp, c, 5), d = centroid(warped, c, 5);
  ASSERT_GT(u.x(), 0);
  // The warped square's centre q satisfies undistorted(q) = the sharp one's, to the nonlinearity
  // over the 14-pixel square and the pixel grid (under a pixel).
  EXPECT_NEAR((undistorted_pixel(d.x(), d.y(), c, e) - u).norm(), 0, 0.75);
  // k1 > 0 (barrel) pulls off-centre content towards the centre.
  EXPECT_LT((d - Eigen::Vector2d(c.cx, c.cy)).norm(), (u - Eigen::Vector2d(c.cx, c.cy)).norm() - 5);
}

TEST(Photo, EachSequenceDrawsItsOwnCamera) {
  Sensor a, b;
  const PhotoEffects x = random_photo_effects(1, a), y = random_photo_effects(1, b), z = random_photo_effects(2, b);
  EXPECT_EQ(x.blur, y.blur);
  EXPECT_EQ(x.jpeg_quality, y.jpeg_quality);
  EXPECT_NE(x.k1, z.k1);
  for (uint64_t seed = 0; seed < 50; ++seed) {
    Sensor sensor;
    const PhotoEffects e = random_photo_effects(seed, sensor);
    EXPECT_TRUE(e.blur >= 0.03f && e.blur <= 0.15f && std::abs(e.k1) <= 0.06f && std::abs(e.k2) <= 0.02f);
    EXPECT_TRUE(e.jpeg_quality >= 40 && e.jpeg_quality <= 90);
    EXPECT_TRUE(sensor.exposure >= 0.6f && sensor.exposure <= 1.5f && sensor.noise >= 2 && sensor.noise <= 8);
  }
}

}  // namespace
}  // namespace odam::synth

// A generated room rendered along its trajectory against a ray caster: every pixel shows what the
// nearest surface along its ray is, every instance pixel lies inside its object's amodal box, and
// the camera keeps 1.2-1.7 m high, inside the room and clear of the furniture.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "host/synth/layout.h"
#include "host/synth/random.h"
#include "host/synth/rasterizer.h"
#include "host/synth/render.h"
#include "host/synth/room_area.h"
#include "host/synth/scene.h"
#include "host/synth/trajectory.h"
#include "tests/host/synth/ray_cast.h"

namespace odam::synth {
namespace {

// The furniture fills its box to within 1 mm (furniture_test.cpp); the boxes are written to 1e-6.
constexpr double kBoxSlack = 2e-3;

class RenderedRoom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    room_ = new RoomLayout(generate_layout(child_seed(3, 0)));
    scene_ = new Scene(build_room_scene(*room_));
    poses_ = new std::vector<Eigen::Matrix4d>(scan_trajectory(room_scan_area(*room_, 1), 40, 2));
  }
  static void TearDownTestSuite() {
    delete room_;
    delete scene_;
    delete poses_;
  }
  static RoomLayout* room_;
  static Scene* scene_;
  static std::vector<Eigen::Matrix4d>* poses_;
};
RoomLayout* RenderedRoom::room_ = nullptr;
Scene* RenderedRoom::scene_ = nullptr;
std::vector<Eigen::Matrix4d>* RenderedRoom::poses_ = nullptr;

TEST_F(RenderedRoom, InstancePixelsLieInsideTheirAmodalBoxes) {
  const Pinhole cam = scannet_camera(160, 120);
  int instance_pixels = 0;
  std::set<int> seen;
  for (size_t f = 0; f < poses_->size(); f += 4) {
    const Frame frame = render_frame(*scene_, (*poses_)[f], cam, 1);
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const int id = frame.instance[size_t(v * cam.width + u)];
        if (id == 0) continue;
        ASSERT_LE(id, int(scene_->objects.size()));
        const GtObject& o = scene_->objects[size_t(id - 1)];
        ASSERT_EQ(o.instance, id);
        ++instance_pixels;
        seen.insert(id);
        EXPECT_TRUE(test::hit_box(test::pixel_ray((*poses_)[f], cam, u, v), o.box, kBoxSlack).has_value())
            << "frame " << f << " pixel " << u << "," << v << " of instance " << id << " is outside its box";
      }
  }
  EXPECT_GT(instance_pixels, 5000);
  EXPECT_GE(seen.size(), 2u);
}

TEST_F(RenderedRoom, EveryPixelShowsTheNearestSurfaceAlongItsRay) {
  const Pinhole cam = scannet_camera(160, 120);
  GBuffer g;
  int checked = 0, on_edges = 0;
  for (size_t f = 0; f < poses_->size(); f += 13) {
    const Eigen::Matrix4d& t_wc = (*poses_)[f];
    rasterize(scene_->mesh, t_wc, cam, g);
    for (int v = 1; v < cam.height; v += 4)
      for (int u = 2; u < cam.width; u += 4) {
        const size_t i = size_t(v * cam.width + u);
        const auto [tri, t] = test::nearest_triangle(test::pixel_ray(t_wc, cam, u, v), scene_->mesh, kNearPlane);
        ASSERT_GE(tri, 0) << "the room is closed: every ray hits something";
        ++checked;
        const int drawn = g.triangle[i] < 0 ? -1 : scene_->mesh.triangles[size_t(g.triangle[i])].instance;
        const int want = scene_->mesh.triangles[size_t(tri)].instance;
        if (drawn == want) {
          const test::Ray r = test::pixel_ray(t_wc, cam, u, v);
          EXPECT_NEAR(1.0 / g.inv_depth[i], t * r.dir_z_camera, 1e-3 * t)
              << "frame " << f << " pixel " << u << "," << v;
          continue;
        }
        // Vertices are snapped to 1/4096 pixel: a pixel centre that close to a silhouette may go
        // either way, and then a ray moved by that much sees what was drawn.
        bool explained = false;
        for (const auto& [du, dv] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
          const auto [tri2, t2] = test::nearest_triangle(test::pixel_ray(t_wc, cam, u + du / 4096, v + dv / 4096),
                                                         scene_->mesh, kNearPlane);
          explained = explained || (tri2 >= 0 && scene_->mesh.triangles[size_t(tri2)].instance == drawn);
        }
        EXPECT_TRUE(explained) << "frame " << f << " pixel " << u << "," << v << ": drawn instance " << drawn
                               << ", the ray sees " << want;
        ++on_edges;
      }
  }
  EXPECT_GT(checked, 3000);
  EXPECT_LT(on_edges, checked / 100);
}

TEST_F(RenderedRoom, TheCameraScansAtHandHeightClearOfEverything) {
  const auto obstacles = floor_obstacles(*room_);
  Eigen::Vector3d previous = (*poses_)[0].block<3, 1>(0, 3);
  for (size_t f = 0; f < poses_->size(); ++f) {
    const Eigen::Matrix4d& t = (*poses_)[f];
    const Eigen::Vector3d eye = t.block<3, 1>(0, 3);
    // 1.2-1.7 m, plus the hand shake (at most 1 cm up or down).
    EXPECT_GE(eye.z(), 1.19);
    EXPECT_LE(eye.z(), 1.71);
    for (int a = 0; a < 2; ++a) {
      EXPECT_GE(eye[a], 0.3 - 1e-6);
      EXPECT_LE(eye[a], room_->extent[a] - 0.3 + 1e-6);
    }
    for (const auto& o : obstacles) EXPECT_FALSE(o.near(eye.head<2>().cast<float>(), 0.3f)) << "frame " << f;
    // A rotation, and a smooth path: 40 frames round a room of a few metres.
    EXPECT_NEAR((t.block<3, 3>(0, 0).transpose() * t.block<3, 3>(0, 0) - Eigen::Matrix3d::Identity()).norm(), 0, 1e-9);
    EXPECT_LT((eye - previous).norm(), 0.6) << "frame " << f;
    previous = eye;
  }
}

}  // namespace
}  // namespace odam::synth

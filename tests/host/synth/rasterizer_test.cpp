// The rasterizer against analytic answers: a cube's projected silhouette, a floor reaching behind
// the camera (near-plane clipping, perspective-correct interpolation), and two triangles sharing
// an edge through pixel centres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "host/synth/primitives.h"
#include "host/synth/rasterizer.h"
#include "tests/host/mapping/scene.h"
#include "tests/host/synth/ray_cast.h"

namespace odam::synth {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

double cross(const Vector2d& o, const Vector2d& a, const Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: the convex hull, counter-clockwise in (u, v).
std::vector<Vector2d> convex_hull(std::vector<Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance (pixels) of q to the hull's boundary: positive inside.
double hull_distance(const std::vector<Vector2d>& h, const Vector2d& q) {
  double d = 1e300;
  for (size_t i = 0; i < h.size(); ++i) {
    const Vector2d& a = h[i];
    const Vector2d& b = h[(i + 1) % h.size()];
    d = std::min(d, cross(a, b, q) / (b - a).norm());
  }
  return d;
}

TEST(Rasterizer, CubeCoversExactlyItsProjectedSilhouette) {
  const Pinhole cam = scannet_camera(320, 240);
  // A 0.8 m cube turned about two axes, seen from 2.5 m.
  const Eigen::Isometry3f pose = Eigen::Translation3f(0.3f, -0.2f, 0.5f) *
                                 Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitZ()) *
                                 Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX());
  Mesh mesh;
  mesh.add_material({});
  add_box(mesh, Eigen::Vector3f::Constant(-0.4f), Eigen::Vector3f::Constant(0.4f), {{1, 1, 1}, 0}, pose);
  for (auto& t : mesh.triangles) t.instance = 9;
  const Eigen::Matrix4d t_wc = mapping::test::look_at({2.4, 1.1, 1.3}, {0.35, -0.1, 0.45});

  std::vector<Vector2d> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f c((i & 1) ? 0.4f : -0.4f, (i & 2) ? 0.4f : -0.4f, (i & 4) ? 0.4f : -0.4f);
    const Vector3d w = (pose * c).cast<double>();
    const Vector3d p = t_wc.inverse().block<3, 4>(0, 0) * w.homogeneous();
    ASSERT_GT(p.z(), 0.5);
    corners.push_back({cam.fx * p.x() / p.z() + cam.cx, cam.fy * p.y() / p.z() + cam.cy});
  }
  const auto hull = convex_hull(corners);

  GBuffer g;
  rasterize(mesh, t_wc, cam, g);
  int covered = 0, expected = 0;
  double closest = 1e300;
  const Box3D box{{0, 0, 0}, {0.8, 0.8, 0.8}, 0};
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const double d = hull_distance(hull, {double(u), double(v)});
      closest = std::min(closest, std::abs(d));
      const size_t i = size_t(v) * size_t(cam.width) + size_t(u);
      const bool inside = d > 0, hit = g.triangle[size_t(i)] >= 0;
      EXPECT_EQ(hit, inside) << "pixel " << u << "," << v << " at " << d << " px from the silhouette";
      expected += inside;
      covered += hit;
      if (!hit) continue;
      EXPECT_EQ(mesh.triangles[size_t(g.triangle[i])].instance, 9);
      // The depth is that of the first cube face along the pixel's ray (the cube in its own frame).
      test::Ray r = test::pixel_ray(t_wc, cam, u, v);
      r.origin = pose.inverse().cast<double>() * r.origin;
      r.dir = pose.inverse().linear().cast<double>() * r.dir;
      const auto t = test::hit_box(r, box);
      ASSERT_TRUE(t.has_value());
      EXPECT_NEAR(1.0 / g.inv_depth[i], *t * r.dir_z_camera, 1e-4);
    }
  // No pixel centre within 8 times the snapping error (1/8192 px) of the silhouette, so vertex
  // snapping cannot decide any pixel: the comparison is exact.
  EXPECT_GT(closest, 1e-3);
  EXPECT_EQ(covered, expected);
  EXPECT_GT(expected, 3000);
}

TEST(Rasterizer, FloorReachingBehindTheCameraIsClippedAndInterpolatedInPerspective) {
  const Pinhole cam = scannet_camera(320, 240);
  const float h = 50;
  Mesh mesh;
  mesh.add_material({});
  for (const auto& p :
       {Eigen::Vector3f(-h, -h, 0), Eigen::Vector3f(h, -h, 0), Eigen::Vector3f(h, h, 0), Eigen::Vector3f(-h, h, 0)})
    mesh.vertices.push_back({p, Eigen::Vector3f::UnitZ(), Eigen::Vector3f::Ones(), p});
  mesh.triangles = {{{0, 1, 2}, 0, 1}, {{0, 2, 3}, 0, 1}};
  // 1.5 m above the floor, looking a little down: the floor's far half is in view, the rest of
  // it (and all four corners of one triangle) behind or beside the camera.
  const Eigen::Matrix4d t_wc = mapping::test::look_at({3, -2, 1.5}, {13, 2, 0.2});

  GBuffer g;
  rasterize(mesh, t_wc, cam, g);
  auto floor_hit = [&](double u, double v) -> std::optional<Vector3d> {
    const test::Ray r = test::pixel_ray(t_wc, cam, u, v);
    if (r.dir.z() >= 0) return std::nullopt;
    const Vector3d p = r.origin + r.dir * (-r.origin.z() / r.dir.z());
    if (std::abs(p.x()) > h || std::abs(p.y()) > h) return std::nullopt;
    return p;
  };
  int checked = 0, skipped = 0;
  double worst = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      // Pixels whose centre is within 0.05 px of the floor's horizon or far edge are ambiguous.
      const bool in = floor_hit(u, v).has_value();
      bool ambiguous = false;
      for (const auto& [du, dv] : {std::pair{0.05, 0.05}, {-0.05, 0.05}, {0.05, -0.05}, {-0.05, -0.05}})
        ambiguous = ambiguous || floor_hit(u + du, v + dv).has_value() != in;
      if (ambiguous) {
        ++skipped;
        continue;
      }
      const size_t i = size_t(v) * size_t(cam.width) + size_t(u);
      ASSERT_EQ(g.triangle[i] >= 0, in) << "pixel " << u << "," << v;
      ++checked;
      if (!in) continue;
      // The interpolated position is the ray's hit on the floor: perspective-correct weights.
      const auto& t = mesh.triangles[size_t(g.triangle[i])];
      const float b1 = g.barycentric[i].x(), b2 = g.barycentric[i].y();
      const Eigen::Vector3f p = (1 - b1 - b2) * mesh.vertices[t.v[0]].position + b1 * mesh.vertices[t.v[1]].position +
                                b2 * mesh.vertices[t.v[2]].position;
      const Vector3d expect = *floor_hit(u, v);
      const double dist = (expect - t_wc.block<3, 1>(0, 3)).norm();
      worst = std::max(worst, (p.cast<double>() - expect).norm() / dist);
    }
  EXPECT_LT(worst, 1e-3) << "position error relative to the distance";
  EXPECT_LT(skipped, 2 * cam.width);
  EXPECT_GT(checked, cam.width * cam.height - 2 * cam.width);
}

TEST(Rasterizer, TrianglesSharingAnEdgeThroughPixelCentresCoverEachPixelOnce) {
  // Camera at the origin looking along +z; the quad's corners project to half-integer pixels and
  // its diagonal, v = u - 10, runs through pixel centres.
  const Pinhole cam{200, 200, 160, 120, 320, 240};
  const float z = 2;
  auto at_pixel = [&](double u, double v) {
    return Eigen::Vector3f(float((u - cam.cx) * z / cam.fx), float((v - cam.cy) * z / cam.fy), z);
  };
  Mesh quad;
  quad.add_material({});
  for (const auto& [u, v] : {std::pair{40.5, 30.5}, {200.5, 30.5}, {200.5, 190.5}, {40.5, 190.5}})
    quad.vertices.push_back({at_pixel(u, v), -Eigen::Vector3f::UnitZ(), Eigen::Vector3f::Ones(), {0, 0, 0}});
  Mesh first = quad, second = quad;
  first.triangles = {{{0, 1, 2}, 0, 1}};
  second.triangles = {{{0, 2, 3}, 0, 2}};
  GBuffer a, b;
  rasterize(first, Eigen::Matrix4d::Identity(), cam, a);
  rasterize(second, Eigen::Matrix4d::Identity(), cam, b);
  int on_diagonal = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t i = size_t(v) * size_t(cam.width) + size_t(u);
      const bool inside = u >= 41 && u <= 200 && v >= 31 && v <= 190;
      const int hits = (a.triangle[i] >= 0) + (b.triangle[i] >= 0);
      EXPECT_EQ(hits, inside ? 1 : 0) << "pixel " << u << "," << v;
      on_diagonal += inside && v == u - 10;
    }
  EXPECT_EQ(on_diagonal, 160);
}

}  // namespace
}  // namespace odam::synth

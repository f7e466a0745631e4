// The minimum yaw-oriented box around a super-quadric against analytic boxes, the convex hull,
// and the export mesh (closed, on the surface, facing outwards).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>

#include "host/backend/enclosing_box.h"
#include "host/backend/mesh.h"

namespace odam::backend {
namespace {

constexpr double kPi = std::numbers::pi;

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * kPi); }

TEST(Implicit, OneOnTheAxisTipsAndHomogeneous) {
  const Eigen::Vector3d a(0.5, 0.3, 0.4);
  const Eigen::Vector2d e(0.4, 1.3);
  EXPECT_NEAR(implicit(a, e, {0.5, 0, 0}), 1, 1e-12);
  EXPECT_NEAR(implicit(a, e, {0, -0.3, 0}), 1, 1e-12);
  EXPECT_NEAR(implicit(a, e, {0, 0, 0.4}), 1, 1e-12);
  // F(t p) = t^(2 / e1) F(p).
  const Eigen::Vector3d p(0.1, 0.2, -0.1);
  EXPECT_NEAR(implicit(a, e, 2 * p), std::pow(2.0, 2 / 0.4) * implicit(a, e, p), 1e-9);
}

TEST(EnclosingBox, EllipsoidAndCuboidHaveTheirAxesBox) {
  for (const double e : {1.0, 0.2, 0.6}) {
    const SuperQuadric q = upright({1, -2, 0.5}, 0.7, {0.4, 0.25, 0.3}, {e, e});
    const Box3D b = enclosing_box(q);
    EXPECT_NEAR(b.size[0], 0.8, 1e-6);
    EXPECT_NEAR(b.size[1], 0.5, 1e-6);
    EXPECT_NEAR(b.size[2], 0.6, 1e-6);
    EXPECT_NEAR(angle_diff(b.yaw, 0.7), 0, 1e-9);
    EXPECT_NEAR(b.center[0], 1, 1e-9);
    EXPECT_NEAR(b.center[1], -2, 1e-9);
    EXPECT_NEAR(b.center[2], 0.5, 1e-9);
  }
}

TEST(EnclosingBox, PinchedSectionTurnsTheBoxByFortyFiveDegrees) {
  // e2 = 1.6, a1 = a2 = a: the section |x|^p + |y|^p = a^p with p = 2 / 1.6. Along the diagonal
  // u = (1, 1) / sqrt 2 its half-width is a ||(1, 1)||_q / sqrt 2 with q = p / (p - 1) = 5, so
  // the square turned by 45 degrees has side 2 a 2^(1/5) / sqrt 2 = 1.62 a, well under 2 a.
  const double a = 0.3, side = 2 * a * std::pow(2.0, 0.2) / std::sqrt(2.0);
  const SuperQuadric q = upright({0, 0, 1}, 0.2, {a, a, 0.5}, {0.5, 1.6});
  const Box3D b = enclosing_box(q);
  EXPECT_NEAR(b.size[0], side, 1e-4 * side);
  EXPECT_NEAR(b.size[1], side, 1e-4 * side);
  EXPECT_NEAR(b.size[2], 1.0, 1e-9);
  EXPECT_NEAR(std::abs(angle_diff(b.yaw, 0.2)), kPi / 4, 1e-2);
}

TEST(EnclosingBox, YawHintPicksAmongTheFourEquivalentBoxes) {
  // A 2 x 1 rectangle's points; with the hint near 90 degrees the box is turned and its sides swapped.
  std::vector<Eigen::Vector3d> p;
  for (const double x : {-1.0, 1.0})
    for (const double y : {-0.5, 0.5})
      for (const double z : {0.0, 2.0}) p.emplace_back(x, y, z);
  const Box3D b = enclosing_box(p, 1.5);
  EXPECT_NEAR(angle_diff(b.yaw, kPi / 2), 0, 1e-9);
  EXPECT_NEAR(b.size[0], 1, 1e-9);
  EXPECT_NEAR(b.size[1], 2, 1e-9);
  EXPECT_NEAR(b.size[2], 2, 1e-9);
}

TEST(ConvexHull, DropsInteriorAndCollinearPoints) {
  const std::vector<Eigen::Vector2d> hull =
      convex_hull({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5, 1.5}, {2, 1}, {0, 0}});
  ASSERT_EQ(hull.size(), 4u);
  double area = 0;  // shoelace: positive for counter-clockwise
  for (size_t i = 0; i < hull.size(); ++i)
    area += hull[i].x() * hull[(i + 1) % 4].y() - hull[(i + 1) % 4].x() * hull[i].y();
  EXPECT_NEAR(area / 2, 4, 1e-12);
}

TEST(EnclosingBox, TiltedObjectSpansItsRotatedExtent) {
  // An ellipsoid (e = 1) turned by 90 degrees about world x: its y and z axes swap places.
  SuperQuadric q = upright({0, 0, 1}, 0, {0.4, 0.25, 0.1}, {1, 1});
  q.rotation = {kPi / 2, 0, 0};
  const Box3D b = enclosing_box(q);
  EXPECT_NEAR(b.size[0], 0.8, 1e-6);
  EXPECT_NEAR(b.size[1], 0.2, 1e-3);
  EXPECT_NEAR(b.size[2], 0.5, 1e-6);
}

TEST(Mesh, ClosedOnTheSurfaceFacingOut) {
  const SuperQuadric q = upright({0.5, 0.2, 1}, -0.4, {0.5, 0.3, 0.4}, {0.3, 0.8});
  const Mesh m = mesh(q, 12, 20);
  EXPECT_EQ(m.vertices.size(), 11u * 20 + 2);
  std::map<std::pair<uint32_t, uint32_t>, int> edges;  // directed edges: each once, and its reverse once
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[size_t(k)], t[size_t((k + 1) % 3)]}];
    const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    const Eigen::Vector3d mid = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3;
    EXPECT_GT(n.dot(mid - q.center), 0);
  }
  for (const auto& [e, count] : edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
  // Euler: V - E + F = 2 for a closed surface of genus 0.
  EXPECT_EQ(int(m.vertices.size()) - int(edges.size() / 2) + int(m.triangles.size()), 2);
  for (const Eigen::Vector3d& v : m.vertices)
    EXPECT_NEAR(implicit(q.axes, q.epsilon, q.r_wo().transpose() * (v - q.center)), 1, 1e-6);
}

}  // namespace
}  // namespace odam::backend

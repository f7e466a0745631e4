#pragma once
// The 8 corners and 12 edges of an upright box turned by yaw (Box3D), for projecting it:
// the overlay drawings, the amodal 2D box and the exact cuboid's box term all go through these.
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "host/core/box3d.h"

namespace odam {

// Corner i: bit 0 picks +x/-x, bit 1 +y/-y, bit 2 +z/-z of the box's own axes; world frame.
inline std::array<Eigen::Vector3d, 8> box_corners(const Box3D& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i) {
    const double x = (i & 1 ? 0.5 : -0.5) * b.size[0], y = (i & 2 ? 0.5 : -0.5) * b.size[1],
                 z = (i & 4 ? 0.5 : -0.5) * b.size[2];
    out[size_t(i)] = {b.center[0] + c * x - s * y, b.center[1] + s * x + c * y, b.center[2] + z};
  }
  return out;
}

// Corner pairs that differ in exactly one bit.
inline constexpr std::array<std::array<int, 2>, 12> kBoxEdges = {
    {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

// A point whose projection bounds a box cut at a near plane: corner `corner`, or the point where
// edge `edge` crosses the plane (exactly one of them is >= 0).
struct ClippedPoint {
  int corner = -1, edge = -1;
};

// The point itself, from the box's corners in the camera frame; Vec3 may hold Ceres Jets.
template <typename Vec3>
Vec3 clipped_point(const std::array<Vec3, 8>& c, ClippedPoint p, double near) {
  if (p.corner >= 0) return c[size_t(p.corner)];
  const Vec3 &a = c[size_t(kBoxEdges[size_t(p.edge)][0])], &b = c[size_t(kBoxEdges[size_t(p.edge)][1])];
  const auto za = a.z() - near, zb = b.z() - near;
  return a + (b - a) * (za / (za - zb));
}

// Calls f(point, id) for every point whose projection bounds the box with the part closer than
// `near` cut away: the corners in front (z >= near), then the crossings of the edges that have
// one end in front and one behind. Corners in the camera frame.
template <typename F>
void for_each_clipped_point(const std::array<Eigen::Vector3d, 8>& c, double near, F&& f) {
  for (int i = 0; i < 8; ++i)
    if (c[size_t(i)].z() >= near) f(c[size_t(i)], ClippedPoint{i, -1});
  for (int e = 0; e < 12; ++e) {
    const ClippedPoint p{-1, e};
    if ((c[size_t(kBoxEdges[size_t(e)][0])].z() >= near) != (c[size_t(kBoxEdges[size_t(e)][1])].z() >= near))
      f(clipped_point(c, p, near), p);
  }
}

}  // namespace odam

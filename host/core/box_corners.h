#pragma once
// The 8 corners and 12 edges of an upright box turned by yaw (Box3D), for projecting it:
// the overlay drawings and the amodal 2D box both go through these.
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

}  // namespace odam

#include "host/io/amodal_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odam::io {

namespace {

// The 8 corners of an upright box turned by yaw, in the world frame.
std::array<Eigen::Vector3d, 8> corners(const eval::Box3D& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i) {
    const double x = ((i & 1) ? 0.5 : -0.5) * b.size[0], y = ((i & 2) ? 0.5 : -0.5) * b.size[1],
                 z = ((i & 4) ? 0.5 : -0.5) * b.size[2];
    out[i] = {b.center[0] + c * x - s * y, b.center[1] + s * x + c * y, b.center[2] + z};
  }
  return out;
}

}  // namespace

std::optional<std::array<double, 4>> amodal_box(const eval::Box3D& box, const Eigen::Matrix4d& t_wc,
                                                const mapping::CameraModel& camera) {
  const Eigen::Matrix3d r_cw = t_wc.topLeftCorner<3, 3>().transpose();
  const Eigen::Vector3d t = t_wc.topRightCorner<3, 1>();
  std::array<Eigen::Vector3d, 8> cam;
  const std::array<Eigen::Vector3d, 8> world = corners(box);
  for (int i = 0; i < 8; ++i) cam[i] = r_cw * (world[i] - t);

  double x1 = std::numeric_limits<double>::infinity(), y1 = x1, x2 = -x1, y2 = -x1;
  auto add = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d uvw = camera.k * p;
    x1 = std::min(x1, uvw.x() / uvw.z());
    x2 = std::max(x2, uvw.x() / uvw.z());
    y1 = std::min(y1, uvw.y() / uvw.z());
    y2 = std::max(y2, uvw.y() / uvw.z());
  };
  // The projection of the clipped solid is the hull of its clipped edges' end points: corners in
  // front of the near plane, and the points where the 12 edges cross it.
  for (int i = 0; i < 8; ++i) {
    if (cam[i].z() >= kAmodalNearPlane) add(cam[i]);
    for (int axis = 1; axis < 8; axis <<= 1) {
      const int j = i | axis;
      if (j == i) continue;
      const double zi = cam[i].z() - kAmodalNearPlane, zj = cam[j].z() - kAmodalNearPlane;
      if ((zi < 0) != (zj < 0)) add(cam[i] + (cam[j] - cam[i]) * (zi / (zi - zj)));
    }
  }
  if (!(x1 <= x2)) return std::nullopt;
  const double w = camera.width, h = camera.height;
  const std::array<double, 4> b{std::clamp(x1, 0.0, w), std::clamp(y1, 0.0, h), std::clamp(x2, 0.0, w),
                                std::clamp(y2, 0.0, h)};
  if (b[2] <= b[0] || b[3] <= b[1]) return std::nullopt;
  return b;
}

}  // namespace odam::io

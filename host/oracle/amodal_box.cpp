#include "host/oracle/amodal_box.h"

#include <algorithm>
#include <limits>

#include "host/core/box_corners.h"
#include "host/core/camera.h"

namespace odam::oracle {

std::optional<std::array<double, 4>> amodal_box(const Box3D& box, const Eigen::Matrix4d& t_wc,
                                                const CameraModel& camera) {
  const Eigen::Matrix3d r_cw = t_wc.topLeftCorner<3, 3>().transpose();
  const Eigen::Vector3d t = t_wc.topRightCorner<3, 1>();
  std::array<Eigen::Vector3d, 8> cam;
  const std::array<Eigen::Vector3d, 8> world = odam::box_corners(box);
  for (int i = 0; i < 8; ++i) cam[i] = r_cw * (world[i] - t);

  double x1 = std::numeric_limits<double>::infinity(), y1 = x1, x2 = -x1, y2 = -x1;
  auto add = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d uvw = camera.k * p;
    x1 = std::min(x1, uvw.x() / uvw.z());
    x2 = std::max(x2, uvw.x() / uvw.z());
    y1 = std::min(y1, uvw.y() / uvw.z());
    y2 = std::max(y2, uvw.y() / uvw.z());
  };
  // The projection of the clipped solid is the hull of its clipped edges' end points.
  for_each_clipped_point(cam, kAmodalNearPlane, [&](const Eigen::Vector3d& p, ClippedPoint) { add(p); });
  if (!(x1 <= x2)) return std::nullopt;
  const double w = camera.width, h = camera.height;
  const std::array<double, 4> b{std::clamp(x1, 0.0, w), std::clamp(y1, 0.0, h), std::clamp(x2, 0.0, w),
                                std::clamp(y2, 0.0, h)};
  if (b[2] <= b[0] || b[3] <= b[1]) return std::nullopt;
  return b;
}

}  // namespace odam::oracle

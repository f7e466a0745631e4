#include "host/io/upright_box.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "host/io/box_yaw.h"

namespace odam::io {

UprightBox upright_box_of_axes(const Eigen::Vector3d& center, const std::array<Eigen::Vector3d, 3>& directions,
                               const std::array<double, 3>& extents) {
  Eigen::Vector3d dir[3];
  int vertical = 0;
  for (int i = 0; i < 3; ++i) {
    dir[i] = directions[size_t(i)].normalized();
    if (std::abs(dir[i].z()) > std::abs(dir[vertical].z())) vertical = i;
  }
  const int x = (vertical + 1) % 3, y = (vertical + 2) % 3;

  UprightBox out;
  out.box.center = {center.x(), center.y(), center.z()};
  out.box.size = {extents[size_t(x)], extents[size_t(y)], extents[size_t(vertical)]};
  out.box.yaw = box_yaw(std::atan2(dir[x].y(), dir[x].x()));
  out.tilt_deg = std::acos(std::clamp(dir[2].z(), -1.0, 1.0)) * 180 / std::numbers::pi;
  return out;
}

}  // namespace odam::io

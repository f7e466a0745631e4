#include "host/core/camera.h"

#include <cmath>

namespace odam {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

double camera_azimuth(const Eigen::Matrix4d& t_wc) {
  // The released get_cam_azi: the heading of the third column of R_wc. A camera looking straight
  // up or down has no heading; atan2(0, 0) = 0 then, as released.
  return std::atan2(t_wc(1, 2), t_wc(0, 2));
}

std::array<double, 3> camera_to_world(const Eigen::Matrix4d& t_wc, const std::array<double, 3>& t_co) {
  return arr(t_wc.block<3, 3>(0, 0) * vec(t_co) + t_wc.block<3, 1>(0, 3));
}

std::array<double, 3> world_to_camera(const Eigen::Matrix4d& t_wc, const std::array<double, 3>& t_wo) {
  return arr(t_wc.block<3, 3>(0, 0).transpose() * (vec(t_wo) - t_wc.block<3, 1>(0, 3)));
}

}  // namespace odam

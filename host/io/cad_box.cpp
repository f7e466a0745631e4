#include "host/io/cad_box.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "host/io/box_yaw.h"

namespace odam::io {

Eigen::Matrix4d trs_matrix(const std::array<double, 3>& translation, const std::array<double, 4>& rotation_wxyz,
                           const std::array<double, 3>& scale) {
  const Eigen::Quaterniond q(rotation_wxyz[0], rotation_wxyz[1], rotation_wxyz[2], rotation_wxyz[3]);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = q.normalized().toRotationMatrix() * Eigen::Vector3d(scale[0], scale[1], scale[2]).asDiagonal();
  m.block<3, 1>(0, 3) = Eigen::Vector3d(translation[0], translation[1], translation[2]);
  return m;
}

CadBox upright_box(const Eigen::Matrix4d& model_to_world, const std::array<double, 3>& bbox) {
  constexpr int kModelAxis[3] = {2, 0, 1};  // the model axis of the box's depth, width and up
  const Eigen::Matrix3d l = model_to_world.block<3, 3>(0, 0);
  Eigen::Vector3d dir[3];
  double extent[3];
  int vertical = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d axis = l.col(kModelAxis[i]);
    dir[i] = axis.normalized();
    extent[i] = 2 * bbox[size_t(kModelAxis[i])] * axis.norm();
    if (std::abs(dir[i].z()) > std::abs(dir[vertical].z())) vertical = i;
  }
  const int x = (vertical + 1) % 3, y = (vertical + 2) % 3;

  CadBox out;
  out.box.center = {model_to_world(0, 3), model_to_world(1, 3), model_to_world(2, 3)};
  out.box.size = {extent[x], extent[y], extent[vertical]};
  out.box.yaw = box_yaw(std::atan2(dir[x].y(), dir[x].x()));
  out.tilt_deg = std::acos(std::clamp(dir[2].z(), -1.0, 1.0)) * 180 / std::numbers::pi;
  return out;
}

}  // namespace odam::io

#include "host/io/cad_box.h"

#include <Eigen/Geometry>

namespace odam::io {

Eigen::Matrix4d trs_matrix(const std::array<double, 3>& translation, const std::array<double, 4>& rotation_wxyz,
                           const std::array<double, 3>& scale) {
  const Eigen::Quaterniond q(rotation_wxyz[0], rotation_wxyz[1], rotation_wxyz[2], rotation_wxyz[3]);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = q.normalized().toRotationMatrix() * Eigen::Vector3d(scale[0], scale[1], scale[2]).asDiagonal();
  m.block<3, 1>(0, 3) = Eigen::Vector3d(translation[0], translation[1], translation[2]);
  return m;
}

UprightBox upright_box(const Eigen::Matrix4d& model_to_world, const std::array<double, 3>& bbox) {
  constexpr int kModelAxis[3] = {2, 0, 1};  // the model axis of the box's depth, width and up
  std::array<Eigen::Vector3d, 3> directions;
  std::array<double, 3> extents{};
  for (size_t i = 0; i < 3; ++i) {
    directions[i] = model_to_world.block<3, 1>(0, kModelAxis[i]);
    extents[i] = 2 * bbox[size_t(kModelAxis[i])] * directions[i].norm();
  }
  return upright_box_of_axes(model_to_world.block<3, 1>(0, 3), directions, extents);
}

}  // namespace odam::io

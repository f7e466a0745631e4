#pragma once
// The camera pose of the simulated scans: roll-free, looking at a point (the way a person holds
// a phone while walking round an object), and the same pose rolled.
#include <Eigen/Geometry>
#include <cmath>

namespace odam::ref {

// Camera-to-world pose at `eye` looking at `target`, without roll (its x axis horizontal). The
// camera follows OpenCV: x right, y down, z forward.
inline Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d r = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<3, 1>(0, 0) = r;
  t.block<3, 1>(0, 1) = f.cross(r);
  t.block<3, 1>(0, 2) = f;
  t.block<3, 1>(0, 3) = eye;
  return t;
}

// The same pose rolled by `roll` radians about its own forward (z) axis: x turns towards y.
inline Eigen::Matrix4d rolled(Eigen::Matrix4d t_wc, double roll) {
  const Eigen::Vector3d x = t_wc.block<3, 1>(0, 0), y = t_wc.block<3, 1>(0, 1);
  t_wc.block<3, 1>(0, 0) = std::cos(roll) * x + std::sin(roll) * y;
  t_wc.block<3, 1>(0, 1) = -std::sin(roll) * x + std::cos(roll) * y;
  return t_wc;
}

}  // namespace odam::ref

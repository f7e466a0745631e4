#pragma once
// Cameras for the mapping tests: a roll-free pose looking at a point, and a 640x480 pinhole.
#include <Eigen/Geometry>
#include <numbers>

#include "host/mapping/tracks.h"

namespace odam::mapping::test {

constexpr double kPi = std::numbers::pi;

// Camera-to-world pose at `eye` looking at `target`, without roll (its x axis horizontal).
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

inline CameraModel camera() {
  CameraModel c;
  c.k << 500, 0, 320, 0, 500, 240, 0, 0, 1;
  c.width = 640;
  c.height = 480;
  return c;
}

}  // namespace odam::mapping::test

#pragma once
// The pinhole camera every layer shares: intrinsics with the image size, the camera-to-world
// transforms, and the camera azimuth of the yaw convention.
//
// Yaw convention (the released code's, docs/files.md): the camera azimuth is the world heading
// of the camera's forward (optical, +z) axis, atan2(f_y, f_x) with f the third column of R_wc,
// and yaw_wo = yaw_co + azimuth, yaw_co = yaw_wo - azimuth. For a camera without roll, yaw_co is
// the object's heading in the camera's gravity-aligned frame, measured about up from forward
// towards the camera's left (-x): for a level camera atan2(-d_c.x, d_c.z) of the object's x axis
// d_c. (odam before this convention used the right axis, 90 degrees less.)
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace odam {

// Camera intrinsics and image size, for the projection of a track's estimate.
struct CameraModel {
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  uint32_t width = 1, height = 1;
};

// World heading of the camera's forward axis (see the convention above). T_wc: camera-to-world.
double camera_azimuth(const Eigen::Matrix4d& t_wc);

// A point between the camera frame (x right, y down, z forward) and the world frame.
std::array<double, 3> camera_to_world(const Eigen::Matrix4d& t_wc, const std::array<double, 3>& t_co);
std::array<double, 3> world_to_camera(const Eigen::Matrix4d& t_wc, const std::array<double, 3>& t_wo);

}  // namespace odam

#pragma once
// A pinhole camera in the OpenCV convention (x right, y down, z forward). Pixel (u, v) is the
// image point (u, v) of K: integer coordinates are pixel centres, as in OpenCV.
#include <Eigen/Core>

namespace odam::synth {

struct Pinhole {
  double fx = 1, fy = 1, cx = 0, cy = 0;
  int width = 1, height = 1;

  Eigen::Matrix3d k() const {
    Eigen::Matrix3d m;
    m << fx, 0, cx, 0, fy, cy, 0, 0, 1;
    return m;
  }
};

// ScanNet's colour camera scaled to width x height (io::default_intrinsics).
Pinhole scannet_camera(int width, int height);

}  // namespace odam::synth

#include "host/synth/camera.h"

#include "host/io/intrinsics.h"

namespace odam::synth {

Pinhole scannet_camera(int width, int height) {
  const Eigen::Matrix3d k = io::default_intrinsics(uint32_t(width), uint32_t(height));
  return {k(0, 0), k(1, 1), k(0, 2), k(1, 2), width, height};
}

}  // namespace odam::synth

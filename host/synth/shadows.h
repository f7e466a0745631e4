#pragma once
// Shadows of the point lights: for each light a cube of six 90-degree depth maps, rendered once
// per scene (lights and rooms do not move), looked up with bilinear filtering for soft edges.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "host/synth/mesh.h"

namespace odam::synth {

struct ShadowCube {
  Eigen::Vector3f centre{0, 0, 0};
  int size = 0;                             // pixels per face side
  std::array<std::vector<float>, 6> depth;  // per face (+x, -x, +y, -y, +z, -z): distance along its axis

  // How much of the light reaches p (0..1); `normal` pushes the test point off the surface.
  float light_reaching(const Eigen::Vector3f& p, const Eigen::Vector3f& normal) const;
};

// Emissive surfaces (the lamps themselves, windows) cast no shadow.
ShadowCube render_shadow_cube(const Mesh& mesh, const Eigen::Vector3f& light, int size = 256);

}  // namespace odam::synth

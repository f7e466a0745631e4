#pragma once
// Lambert shading of the visible surfaces: an ambient term brighter from above, point lights
// with a soft distance falloff, and the contact darkening that grounds objects on the floor.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "host/synth/footprint.h"
#include "host/synth/mesh.h"
#include "host/synth/rasterizer.h"

namespace odam::synth {

struct PointLight {
  Eigen::Vector3f position;
  Eigen::Vector3f colour;  // linear intensity at distance 0
  float reach = 3;         // metres at which the intensity has halved
};

struct Lighting {
  Eigen::Vector3f ambient{0.3f, 0.3f, 0.3f};
  std::vector<PointLight> lights;
  std::vector<Footprint> contact;  // the floor darkens under and around these (contact shadows)
  float exposure = 1;
};

// Linear RGB, row-major.
struct LinearImage {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> rgb;
};

// Shades every covered pixel of `g`; empty pixels are black.
void shade(const GBuffer& g, const Mesh& mesh, const Lighting& lighting, const Eigen::Vector3f& eye,
           LinearImage& out);

// 8-bit sRGB, each output pixel the mean of a factor x factor block of `in`.
std::vector<uint8_t> resolve_srgb(const LinearImage& in, int factor);

// The instance id of each pixel's triangle (0 where none).
std::vector<uint16_t> instance_ids(const GBuffer& g, const Mesh& mesh);

}  // namespace odam::synth

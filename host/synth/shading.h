#pragma once
// Lambert shading of the visible surfaces: an ambient term brighter from above, point lights
// with a soft distance falloff, and the contact darkening that grounds objects on the floor.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "host/synth/footprint.h"
#include "host/synth/mesh.h"
#include "host/synth/rasterizer.h"
#include "host/synth/shadows.h"

namespace odam::synth {

struct PointLight {
  Eigen::Vector3f position;
  Eigen::Vector3f colour;  // linear intensity at distance 0
  float reach = 3;         // metres at which the intensity has halved
};

struct Lighting {
  Eigen::Vector3f ambient{0.3f, 0.3f, 0.3f};
  std::vector<PointLight> lights;
  std::vector<ShadowCube> shadows;  // one per light, or none (no shadows)
  std::vector<Footprint> contact;   // the floor darkens under and around these (contact shadows)
};

// The camera's own look: an exposure that drifts slowly over the scan (auto exposure), a white
// balance, darker image corners, and sensor noise that differs from frame to frame.
struct Sensor {
  float exposure = 1;
  float drift = 0;           // relative amplitude of the exposure drift
  float drift_period = 200;  // frames
  float drift_phase = 0;     // radians
  Eigen::Vector3f white_balance{1, 1, 1};
  float vignetting = 0;  // relative darkening in the image corners
  float noise = 0;       // amplitude of the per-pixel noise, in 8-bit levels
};

// 8-bit sRGB of frame `frame` (width / factor x height / factor): each pixel from its factor x
// factor samples of `g`, shaded once where one triangle covers them all and each one at edges,
// so silhouettes are anti-aliased at little cost; then the sensor's gain and noise. Empty
// samples are black.
std::vector<uint8_t> shade_srgb(const GBuffer& g, int factor, const Mesh& mesh, const Lighting& lighting,
                                const Sensor& sensor, int frame, const Eigen::Vector3f& eye);

// The sRGB encoding of a linear intensity in [0, 1] (IEC 61966-2-1), unquantised.
double srgb_from_linear(double linear);

// The linear colour of the surface at barycentric (w1, w2) of triangle `tri` as seen from `eye`
// (surfaces are two-sided: the side facing the eye is lit). shade_srgb's colour before the sensor.
Eigen::Vector3f shade_point(const Mesh& mesh, const Lighting& lighting, const Eigen::Vector3f& eye, int32_t tri,
                            float w1, float w2);

// The instance id of each pixel's triangle (0 where none).
std::vector<uint16_t> instance_ids(const GBuffer& g, const Mesh& mesh);

}  // namespace odam::synth

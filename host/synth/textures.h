#pragma once
// The procedural surface colours: the albedo of a material at a solid-texture coordinate.
#include <Eigen/Core>

#include "host/synth/mesh.h"

namespace odam::synth {

// `colour` is the interpolated vertex colour, `tex` the solid-texture coordinate (metres).
Eigen::Vector3f albedo(const Material& material, const Eigen::Vector3f& colour, const Eigen::Vector3f& tex);

}  // namespace odam::synth

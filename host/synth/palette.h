#pragma once
// Colour choices for furniture and rooms, as linear RGB (the shading works in linear light).
#include <Eigen/Core>

#include "host/synth/random.h"

namespace odam::synth {

// An sRGB colour given as 0..255 components, to linear RGB.
Eigen::Vector3f srgb(float r, float g, float b);

// A random colour of each family, varied around a handful of typical tones.
Eigen::Vector3f wood_colour(Rng& rng);    // oak, walnut, cherry, pine, white-washed
Eigen::Vector3f fabric_colour(Rng& rng);  // greys, blues, beiges, greens, reds
Eigen::Vector3f metal_colour(Rng& rng);   // black, dark grey, aluminium, chrome
Eigen::Vector3f paint_colour(Rng& rng);   // white, off-white, pastel and dark lacquers
Eigen::Vector3f wall_colour(Rng& rng);    // light, low-saturation wall paints
Eigen::Vector3f bright_colour(Rng& rng);  // book spines and clutter: any hue

// `c` with its brightness scaled by a factor in [1 - amount, 1 + amount].
Eigen::Vector3f vary(const Eigen::Vector3f& c, Rng& rng, float amount);

}  // namespace odam::synth

#pragma once
// Value noise for the procedural textures: a hashed lattice, smoothly interpolated. Pure
// functions of position, so every frame (and every thread) sees the same texture.
#include <Eigen/Core>
#include <cstdint>

namespace odam::synth {

// A hash of an integer lattice point to [0, 1).
float lattice_hash(int32_t x, int32_t y, int32_t z, uint32_t salt = 0);

// Smooth noise in [0, 1] with unit lattice spacing.
float value_noise(const Eigen::Vector3f& p, uint32_t salt = 0);

// Octaves of value noise at doubling frequencies and halving amplitudes, in [0, 1].
float fractal_noise(const Eigen::Vector3f& p, int octaves, uint32_t salt = 0);

}  // namespace odam::synth

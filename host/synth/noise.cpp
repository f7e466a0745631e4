#include "host/synth/noise.h"

#include <cmath>

namespace odam::synth {

float lattice_hash(int32_t x, int32_t y, int32_t z, uint32_t salt) {
  uint32_t h = uint32_t(x) * 0x8da6b343u ^ uint32_t(y) * 0xd8163841u ^ uint32_t(z) * 0xcb1ab31fu ^ salt * 0x9e3779b9u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h >> 8) * (1.0f / 16777216.0f);
}

float value_noise(const Eigen::Vector3f& p, uint32_t salt) {
  const float fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const int32_t x = int32_t(fx), y = int32_t(fy), z = int32_t(fz);
  auto smooth = [](float t) { return t * t * (3 - 2 * t); };
  const float u = smooth(p.x() - fx), v = smooth(p.y() - fy), w = smooth(p.z() - fz);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  float c[2][2];
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < 2; ++k)
      c[j][k] = lerp(lattice_hash(x, y + j, z + k, salt), lattice_hash(x + 1, y + j, z + k, salt), u);
  return lerp(lerp(c[0][0], c[1][0], v), lerp(c[0][1], c[1][1], v), w);
}

float fractal_noise(const Eigen::Vector3f& p, int octaves, uint32_t salt) {
  float sum = 0, amplitude = 1, total = 0;
  Eigen::Vector3f q = p;
  for (int i = 0; i < octaves; ++i) {
    sum += amplitude * value_noise(q, salt + uint32_t(i));
    total += amplitude;
    amplitude *= 0.5f;
    q *= 2.03f;  // not exactly 2, so the octaves' lattices do not line up
  }
  return sum / total;
}

}  // namespace odam::synth

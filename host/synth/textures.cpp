#include "host/synth/textures.h"

#include <algorithm>
#include <cmath>

#include "host/synth/noise.h"

namespace odam::synth {
namespace {

float fract(float x) { return x - std::floor(x); }

// Wood: rings of a log running along the texture y axis, wobbled by noise.
Eigen::Vector3f wood(const Eigen::Vector3f& c, const Eigen::Vector3f& p, float scale) {
  const Eigen::Vector3f q(p.x() / scale, p.y() / (8 * scale), p.z() / scale);
  const float warp = 3.0f * fractal_noise(q * 2.0f, 2, 7);
  const float ring = fract((std::abs(q.x() + 0.7f * q.z()) * 6.0f + warp));
  const float tone = 0.86f + 0.14f * std::pow(ring, 3.0f);
  return c * tone;
}

// Boards along x, `scale` wide, 1.3 m long, joints staggered per board; each board tinted.
Eigen::Vector3f planks(const Eigen::Vector3f& c, const Eigen::Vector3f& joint, const Eigen::Vector3f& p, float scale) {
  const float row = std::floor(p.y() / scale);
  const float length = 1.3f;
  const float offset = lattice_hash(int32_t(row), 0, 0, 11) * length;
  const float along = (p.x() + offset) / length;
  const float board = std::floor(along);
  const float across = fract(p.y() / scale) * scale, lengthwise = fract(along) * length;
  if (across < 0.003f || lengthwise < 0.004f) return joint;
  const float tint = 0.85f + 0.3f * lattice_hash(int32_t(row), int32_t(board), 0, 12);
  const Eigen::Vector3f grain_p(p.x() * 0.25f, p.y() * 6.0f + row * 17.0f, 0);
  const float grain = 0.9f + 0.2f * fractal_noise(Eigen::Vector3f(grain_p.x() * 8, grain_p.y(), board), 3, 13);
  return c * (tint * grain);
}

// Square tiles of side `scale` with grout lines; each tile slightly different.
Eigen::Vector3f tiles(const Eigen::Vector3f& c, const Eigen::Vector3f& grout, const Eigen::Vector3f& p, float scale) {
  const float u = p.x() / scale, v = p.y() / scale;
  const float gu = fract(u) * scale, gv = fract(v) * scale;
  if (gu < 0.004f || gv < 0.004f) return grout;
  const float tint = 0.93f + 0.1f * lattice_hash(int32_t(std::floor(u)), int32_t(std::floor(v)), 0, 21);
  return c * (tint * (0.96f + 0.06f * value_noise(p * 9.0f, 22)));
}

}  // namespace

Eigen::Vector3f albedo(const Material& m, const Eigen::Vector3f& c, const Eigen::Vector3f& p) {
  switch (m.pattern) {
    case Pattern::Plain:
    case Pattern::Emissive:
    case Pattern::Unlit: return c;
    case Pattern::Wood: return wood(c, p, m.scale);
    case Pattern::Fabric:
      return c * (0.88f + 0.12f * fractal_noise(p * 40.0f, 2, 3)) * (0.95f + 0.05f * value_noise(p * 4.0f, 4));
    case Pattern::Planks: return planks(c, m.colour2, p, m.scale);
    case Pattern::Tiles: return tiles(c, m.colour2, p, m.scale);
    case Pattern::Plaster: return c * (0.93f + 0.09f * fractal_noise(p * 2.5f, 3, 5));
    case Pattern::Carpet:
      return c * (0.82f + 0.18f * fractal_noise(p * 30.0f, 2, 6)) * (0.9f + 0.1f * value_noise(p * 1.5f, 8));
    case Pattern::Screen: return c * (0.8f + 0.4f * std::clamp(p.z() * 0.5f + 0.5f, 0.f, 1.f));
  }
  return c;
}

}  // namespace odam::synth

#include "host/synth/palette.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace odam::synth {
namespace {

template <size_t N>
Eigen::Vector3f pick(Rng& rng, const std::array<std::array<float, 3>, N>& tones, float amount) {
  const auto& t = tones[size_t(rng.integer(0, int(N) - 1))];
  return vary(srgb(t[0], t[1], t[2]), rng, amount);
}

}  // namespace

Eigen::Vector3f srgb(float r, float g, float b) {
  auto lin = [](float v) {
    v /= 255.f;
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  };
  return {lin(r), lin(g), lin(b)};
}

Eigen::Vector3f vary(const Eigen::Vector3f& c, Rng& rng, float amount) {
  return (c * float(rng.uniform(1 - amount, 1 + amount))).cwiseMin(1.f);
}

Eigen::Vector3f wood_colour(Rng& rng) {
  static constexpr std::array<std::array<float, 3>, 6> tones{
      {{196, 154, 108}, {120, 78, 48}, {150, 90, 60}, {214, 184, 140}, {92, 62, 44}, {225, 215, 200}}};
  return pick(rng, tones, 0.15f);
}

Eigen::Vector3f fabric_colour(Rng& rng) {
  static constexpr std::array<std::array<float, 3>, 9> tones{{{110, 110, 115},
                                                              {70, 72, 80},
                                                              {60, 80, 120},
                                                              {190, 175, 150},
                                                              {90, 110, 80},
                                                              {150, 60, 55},
                                                              {40, 40, 45},
                                                              {160, 150, 140},
                                                              {120, 95, 140}}};
  return pick(rng, tones, 0.15f);
}

Eigen::Vector3f metal_colour(Rng& rng) {
  static constexpr std::array<std::array<float, 3>, 4> tones{
      {{30, 30, 32}, {70, 70, 75}, {170, 172, 178}, {200, 200, 205}}};
  return pick(rng, tones, 0.1f);
}

Eigen::Vector3f paint_colour(Rng& rng) {
  static constexpr std::array<std::array<float, 3>, 7> tones{{{235, 235, 230},
                                                              {245, 240, 225},
                                                              {200, 205, 210},
                                                              {60, 62, 66},
                                                              {150, 170, 185},
                                                              {190, 200, 180},
                                                              {120, 40, 40}}};
  return pick(rng, tones, 0.08f);
}

Eigen::Vector3f wall_colour(Rng& rng) {
  static constexpr std::array<std::array<float, 3>, 7> tones{{{236, 232, 222},
                                                              {225, 225, 225},
                                                              {240, 228, 205},
                                                              {210, 220, 225},
                                                              {215, 225, 205},
                                                              {235, 215, 205},
                                                              {200, 195, 190}}};
  return pick(rng, tones, 0.05f);
}

Eigen::Vector3f bright_colour(Rng& rng) {
  const float h = float(rng.uniform(0, 6)), s = float(rng.uniform(0.3, 0.9)), v = float(rng.uniform(0.25, 0.9));
  const float c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.f) - 1)), m = v - c;
  const int sector = std::min(int(h), 5);
  const std::array<std::array<float, 3>, 6> rgb{{{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  const auto& p = rgb[size_t(sector)];
  return srgb(255 * (p[0] + m), 255 * (p[1] + m), 255 * (p[2] + m));
}

}  // namespace odam::synth

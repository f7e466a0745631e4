#include "host/synth/furniture.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "host/synth/palette.h"

namespace odam::synth {

Surface wood_or_paint(Mesh& m, Rng& rng, double wood_chance) {
  return rng.chance(wood_chance) ? make_surface(m, wood_colour(rng), Pattern::Wood, float(rng.uniform(0.2, 0.5)))
                                 : make_surface(m, paint_colour(rng));
}

// display, table, bathtub, trashbin, sofa, chair, cabinet, bookshelf.
const std::array<Eigen::Vector3f, 8> kClassMeanSize = {
    Eigen::Vector3f(0.22f, 0.60f, 0.45f), Eigen::Vector3f(0.85f, 1.40f, 0.75f), Eigen::Vector3f(0.78f, 1.65f, 0.58f),
    Eigen::Vector3f(0.32f, 0.36f, 0.55f), Eigen::Vector3f(0.92f, 1.95f, 0.82f), Eigen::Vector3f(0.56f, 0.50f, 0.90f),
    Eigen::Vector3f(0.50f, 0.95f, 0.95f), Eigen::Vector3f(0.36f, 1.05f, 1.75f)};

const std::array<Eigen::Vector3f, 8> kClassSizeStddev = {
    Eigen::Vector3f(0.1083f, 0.2191f, 0.1206f), Eigen::Vector3f(0.296f, 0.6826f, 0.1736f),
    Eigen::Vector3f(0.2087f, 0.4192f, 0.2875f), Eigen::Vector3f(0.1023f, 0.1056f, 0.2227f),
    Eigen::Vector3f(0.405f, 0.6144f, 0.1434f),  Eigen::Vector3f(0.1175f, 0.1236f, 0.1164f),
    Eigen::Vector3f(0.1524f, 0.5396f, 0.406f),  Eigen::Vector3f(0.1171f, 0.642f, 0.5834f)};

Eigen::Vector3f sample_size(int class_id, Rng& rng) {
  if (class_id < 0 || class_id >= 8) throw std::invalid_argument("synth: no class id " + std::to_string(class_id));
  const Eigen::Vector3f& mean = kClassMeanSize[size_t(class_id)];
  const Eigen::Vector3f& sd = kClassSizeStddev[size_t(class_id)];
  Eigen::Vector3f s;
  for (int i = 0; i < 3; ++i) {
    const float z = std::clamp(float(rng.normal()), -2.f, 2.f);
    s[i] = std::max(mean[i] + z * sd[i], 0.4f * mean[i]);
  }
  return s;
}

Mesh build_furniture(int class_id, const Eigen::Vector3f& size, uint64_t style_seed) {
  Rng rng(style_seed);
  switch (class_id) {
    case 0: return build_display(size, rng);
    case 1: return build_table(size, rng);
    case 2: return build_bathtub(size, rng);
    case 3: return build_trashbin(size, rng);
    case 4: return build_sofa(size, rng);
    case 5: return build_chair(size, rng);
    case 6: return build_cabinet(size, rng);
    case 7: return build_bookshelf(size, rng);
    default: throw std::invalid_argument("synth: no class id " + std::to_string(class_id));
  }
}

}  // namespace odam::synth

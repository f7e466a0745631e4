#include "host/eval/annotation_noise.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include "host/io/box_yaw.h"

namespace odam::eval {

namespace {

// FNV-1a: a scene's key that does not depend on the standard library's hash.
uint32_t scene_key(const std::string& scene) {
  uint32_t h = 2166136261u;
  for (const unsigned char c : scene) h = (h ^ c) * 16777619u;
  return h;
}

// A standard normal by Box-Muller from the engine's raw bits, so the numbers do not depend on
// the standard library's distributions.
double normal(std::mt19937_64& rng) {
  const double u1 = double(rng() >> 11) * 0x1.0p-53, u2 = double(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2 * std::log(1 - u1)) * std::cos(2 * std::numbers::pi * u2);
}

}  // namespace

void perturb(std::vector<GroundTruth>& gt, const AnnotationNoise& noise) {
  if (noise.center_m == 0 && noise.yaw_deg == 0 && noise.size_rel == 0) return;
  std::map<std::string, uint64_t> index;  // boxes seen so far per scene
  for (GroundTruth& g : gt) {
    const uint64_t i = index[g.scene]++;
    std::seed_seq key{uint32_t(noise.seed), uint32_t(noise.seed >> 32), scene_key(g.scene), uint32_t(i)};
    std::mt19937_64 rng(key);
    for (double& c : g.box.center) c += noise.center_m * normal(rng);
    for (double& s : g.box.size) s *= std::max(0.1, 1 + noise.size_rel * normal(rng));
    g.box.yaw = io::box_yaw(g.box.yaw + noise.yaw_deg * std::numbers::pi / 180 * normal(rng));
  }
}

}  // namespace odam::eval

#pragma once
// The synthetic world's only source of randomness: a small generator with its own uniform and
// normal draws. std::*_distribution is implementation-defined, so it would break "same seed, same
// bytes" across standard libraries.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace odam::synth {

// SplitMix64: a well-mixed 64-bit hash, used to seed and to derive independent child seeds.
inline uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// The seed of sub-stream `index` of `seed` (scene i of a run, frame i of a scene, ...).
inline uint64_t child_seed(uint64_t seed, uint64_t index) { return mix64(mix64(seed) ^ mix64(index + 0x51ed)); }

class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(mix64(seed)) {}
  uint64_t next() { return mix64(state_++); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + int(next() % uint64_t(hi - lo + 1)); }
  bool chance(double p) { return uniform() < p; }
  // Standard normal (Box-Muller; one draw per call keeps the stream simple to reason about).
  double normal() {
    const double u = 1.0 - uniform();  // in (0, 1]: log is finite
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * uniform());
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  uint64_t state_;
};

}  // namespace odam::synth

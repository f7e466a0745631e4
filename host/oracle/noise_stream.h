#pragma once
// A reproducible stream of random numbers keyed by a tuple (seed, frame, instance, kind): the
// key is hashed into the state of a splitmix64 generator, so every key has its own stream and no
// draw depends on how many were taken for other keys. The uniform and normal transforms are
// written out here (not std::*_distribution, whose outputs differ between standard libraries),
// so a seed gives the same numbers everywhere.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>

namespace odam::oracle {

class NoiseStream {
 public:
  NoiseStream(std::initializer_list<uint64_t> key) {
    for (const uint64_t k : key) {
      state_ ^= k;
      state_ = next_of(state_);
    }
  }

  uint64_t next() { return next_of(state_); }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {                                              // Box-Muller, mean 0, sigma 1
    const double r = std::sqrt(-2 * std::log(1 - uniform()));    // 1 - u is in (0, 1]
    return r * std::cos(2 * std::numbers::pi * uniform());
  }
  // Knuth's product of uniforms; fine for the small means it is used with.
  int poisson(double mean) {
    const double limit = std::exp(-mean);
    int k = 0;
    for (double p = uniform(); p > limit; p *= uniform()) ++k;
    return k;
  }

 private:
  // splitmix64: advances the state and returns its mixed value.
  static uint64_t next_of(uint64_t& state) {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  uint64_t state_ = 0;
};

}  // namespace odam::oracle

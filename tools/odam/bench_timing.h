#pragma once
// Timing shared by the benchmarks: the median of repeated runs after one warm-up run.
#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace odam::cli {

inline double median_ms(int repeats, const std::function<void()>& f) {
  f();  // warm-up: pipeline creation, first touch of memory
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace odam::cli

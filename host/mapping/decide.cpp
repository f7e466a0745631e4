#include "host/mapping/decide.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "host/core/hungarian.h"

namespace odam::mapping {

std::vector<int> decide_matches(const associator::LogAssignment& z, float threshold) {
  std::vector<double> p(size_t(z.m) * z.n), cost(p.size());
  for (uint32_t i = 0; i < z.m; ++i)
    for (uint32_t j = 0; j < z.n; ++j) {
      p[size_t(i) * z.n + j] = std::exp(double(z.at(i, j)));
      cost[size_t(i) * z.n + j] = 1.0 - p[size_t(i) * z.n + j];
    }
  const std::vector<int> track_to_det = hungarian(cost, z.m, z.n);
  std::vector<int> matches(z.n, -1);
  for (uint32_t i = 0; i < z.m; ++i) {
    const int j = track_to_det[i];
    if (j >= 0 && p[size_t(i) * z.n + j] > threshold) matches[size_t(j)] = int(i);
  }
  return matches;
}

std::vector<Decision> decide(const associator::LogAssignment& z, const DecideOptions& options) {
  const std::vector<int> matches = decide_matches(z, float(options.match));
  std::vector<Decision> out(z.n);
  for (uint32_t j = 0; j < z.n; ++j) {
    const int i = matches[j];
    if (i >= 0) {
      if (std::exp(double(z.at(uint32_t(i), j))) >= options.attach) out[j] = {Fate::Attach, i};
    } else if (std::exp(double(z.at(z.m, j))) >= options.new_track) {
      out[j] = {Fate::NewTrack, -1};
    }
  }
  return out;
}

std::vector<size_t> top_detections(std::span<const Detection> dets, size_t limit) {
  std::vector<size_t> order(dets.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dets[a].score > dets[b].score; });
  order.resize(std::min(limit, order.size()));
  return order;
}

}  // namespace odam::mapping

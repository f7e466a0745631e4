#include "host/mapping/decide.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace odam::mapping {

std::vector<Decision> decide(const associator::LogAssignment& z, const DecideOptions& options) {
  const std::vector<int> matches = associator::decide_matches(z, float(options.match));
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

std::vector<size_t> top_detections(std::span<const detector::Detection> dets, size_t limit) {
  std::vector<size_t> order(dets.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dets[a].score > dets[b].score; });
  order.resize(std::min(limit, order.size()));
  return order;
}

}  // namespace odam::mapping

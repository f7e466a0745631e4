#include "host/backend/merge.h"

#include <algorithm>
#include <limits>
#include <map>

namespace odam::backend {
namespace {

constexpr uint32_t kSofa = 4, kChair = 5;  // host/core/classes.h

}  // namespace

uint32_t median_class(const mapping::MapTrack& track) {
  std::vector<uint32_t> ids;
  for (const mapping::WorldObservation& o : track.observations) ids.push_back(o.class_id);
  std::sort(ids.begin(), ids.end());
  return ids[(ids.size() - 1) / 2];
}

bool compatible_classes(uint32_t a, uint32_t b) {
  const auto group = [](uint32_t c) { return c == kChair ? kSofa : c; };
  return group(a) == group(b);
}

std::vector<std::vector<size_t>> merge_groups(std::span<const mapping::MapTrack> tracks, std::span<const Box3D> boxes,
                                              const MergeOptions& options) {
  const size_t n = tracks.size();
  // Incompatible pairs are infinitely far apart, so no cluster ever holds one.
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<uint32_t> classes;
  for (const mapping::MapTrack& t : tracks) classes.push_back(median_class(t));
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (compatible_classes(classes[i], classes[j])) d[i][j] = d[j][i] = 1 - odam::iou(boxes[i], boxes[j]);

  std::vector<std::vector<size_t>> clusters;
  for (size_t i = 0; i < n; ++i) clusters.push_back({i});
  auto linkage = [&](const std::vector<size_t>& a, const std::vector<size_t>& b) {
    double sum = 0;
    for (size_t i : a)
      for (size_t j : b) sum += d[i][j];
    return sum / double(a.size() * b.size());
  };
  for (;;) {
    double best = options.distance_threshold;
    size_t bi = 0, bj = 0;
    for (size_t i = 0; i < clusters.size(); ++i)
      for (size_t j = i + 1; j < clusters.size(); ++j)
        if (const double l = linkage(clusters[i], clusters[j]); l < best) {
          best = l;
          bi = i;
          bj = j;
        }
    if (bi == bj) break;
    clusters[bi].insert(clusters[bi].end(), clusters[bj].begin(), clusters[bj].end());
    std::sort(clusters[bi].begin(), clusters[bi].end());
    clusters.erase(clusters.begin() + std::ptrdiff_t(bj));
  }
  std::sort(clusters.begin(), clusters.end());
  return clusters;
}

mapping::MapTrack merge_tracks(std::span<const mapping::MapTrack> tracks, std::span<const size_t> group) {
  std::vector<size_t> by_length(group.begin(), group.end());
  std::stable_sort(by_length.begin(), by_length.end(),
                   [&](size_t a, size_t b) { return tracks[a].observations.size() > tracks[b].observations.size(); });
  std::map<uint32_t, mapping::WorldObservation> per_frame;
  for (size_t t : by_length)
    for (const mapping::WorldObservation& o : tracks[t].observations) per_frame.emplace(o.frame, o);  // first one wins
  mapping::MapTrack merged;
  merged.id = tracks[group.front()].id;
  for (const auto& [frame, o] : per_frame) merged.observations.push_back(o);
  return merged;
}

uint32_t majority_class(std::span<const mapping::MapTrack> tracks, std::span<const size_t> group) {
  std::map<uint32_t, size_t> counts;
  for (size_t t : group)
    for (const mapping::WorldObservation& o : tracks[t].observations) ++counts[o.class_id];
  uint32_t best = 0;
  size_t best_count = 0;
  for (const auto& [c, count] : counts)
    if (count > best_count) best = c, best_count = count;
  return best;
}

}  // namespace odam::backend

#include "host/associator/observations.h"

#include <algorithm>

namespace odam::associator {

std::vector<float> window_tracks(std::span<const Track> tracks) {
  std::vector<float> out(tracks.size() * kWindow * kObsDim, kPad);
  for (size_t t = 0; t < tracks.size(); ++t) {
    const Track& track = tracks[t];
    const size_t keep = std::min<size_t>(track.size(), kWindow);
    for (size_t r = 0; r < keep; ++r) {
      const Observation& o = track[track.size() - keep + r];
      std::copy(o.begin(), o.end(), out.begin() + (t * kWindow + r) * kObsDim);
    }
  }
  return out;
}

std::vector<float> collate_detections(std::span<const Observation> detections) {
  std::vector<float> out(size_t(kMaxDetections) * kObsDim, kPad);
  const size_t keep = std::min<size_t>(detections.size(), kMaxDetections);
  for (size_t r = 0; r < keep; ++r) std::copy(detections[r].begin(), detections[r].end(), out.begin() + r * kObsDim);
  return out;
}

}  // namespace odam::associator

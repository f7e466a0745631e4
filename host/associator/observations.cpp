#include "host/associator/observations.h"

#include <algorithm>
#include <cmath>

namespace odam::associator {

Observation observation_row(const ObservationValues& v) {
  Observation row;
  row.fill(kPad);
  row[0] = float(v.frame);
  row[1] = float(v.class_id);
  for (int i = 0; i < 4; ++i) row[size_t(2 + i)] = float(v.box[size_t(i)]);
  for (int a = 0; a < 3; ++a) {
    row[size_t(6 + a)] = float(v.dims[size_t(a)]);
    row[size_t(9 + a)] = float(v.t_co[size_t(a)]);
  }
  row[12] = float(std::sin(v.yaw_co));
  row[13] = float(std::cos(v.yaw_co));
  row[14] = float(v.score);
  return row;
}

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

PackedWindows pack_windows(std::span<const Track> tracks) {
  PackedWindows p;
  for (const Track& track : tracks) {
    const size_t keep = std::min<size_t>(track.size(), kWindow);
    p.segments.push_back(float(p.weights.size()));
    p.segments.push_back(float(keep + (keep < kWindow ? 1 : 0)));
    for (size_t r = track.size() - keep; r < track.size(); ++r) {
      p.rows.insert(p.rows.end(), track[r].begin(), track[r].end());
      p.weights.push_back(1.0f);
    }
    if (keep < kWindow) {
      p.rows.insert(p.rows.end(), kObsDim, kPad);
      p.weights.push_back(float(kWindow - keep));
    }
  }
  return p;
}

std::vector<float> collate_detections(std::span<const Observation> detections) {
  std::vector<float> out(size_t(kMaxDetections) * kObsDim, kPad);
  const size_t keep = std::min<size_t>(detections.size(), kMaxDetections);
  for (size_t r = 0; r < keep; ++r) std::copy(detections[r].begin(), detections[r].end(), out.begin() + r * kObsDim);
  return out;
}

}  // namespace odam::associator

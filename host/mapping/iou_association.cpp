#include "host/mapping/iou_association.h"

#include <numeric>

#include "host/core/hungarian.h"

namespace odam::mapping {
namespace {

double same_class_iou(const Box3D& track_box, uint32_t track_cls, const WorldObservation& det) {
  return det.class_id == track_cls ? odam::iou(track_box, {det.t_wo, det.dims, det.yaw_wo}) : 0.0;
}

}  // namespace

std::vector<int> iou_associate(std::span<const MapTrack> tracks, std::span<const WorldObservation> dets,
                               const IouOptions& options) {
  std::vector<size_t> all(tracks.size());
  std::iota(all.begin(), all.end(), size_t{0});
  return iou_associate(tracks, all, dets, options);
}

std::vector<int> iou_associate(std::span<const MapTrack> tracks, std::span<const size_t> candidates,
                               std::span<const WorldObservation> dets, const IouOptions& options) {
  const size_t m = candidates.size(), n = dets.size();
  std::vector<int> out(n, -1);
  if (m == 0 || n == 0) return out;
  // Other classes get IoU 0: cost 1, never accepted, so the solver may pair them harmlessly.
  std::vector<double> iou(m * n, 0.0), cost(m * n);
  for (size_t i = 0; i < m; ++i) {
    const MapTrack& track = tracks[candidates[i]];
    const Box3D box = to_box(estimate(track));
    const uint32_t cls = track_class(track);
    for (size_t j = 0; j < n; ++j) {
      iou[i * n + j] = same_class_iou(box, cls, dets[j]);
      cost[i * n + j] = 1.0 - iou[i * n + j];
    }
  }
  const std::vector<int> track_to_det = hungarian(cost, m, n);
  for (size_t i = 0; i < m; ++i) {
    const int j = track_to_det[i];
    if (j >= 0 && iou[i * n + size_t(j)] > options.min_iou) out[size_t(j)] = int(candidates[i]);
  }
  return out;
}

double track_iou(const MapTrack& track, const WorldObservation& det) {
  return same_class_iou(to_box(estimate(track)), track_class(track), det);
}

}  // namespace odam::mapping

#include "host/mapping/iou_association.h"

#include "host/core/hungarian.h"

namespace odam::mapping {

std::vector<int> iou_associate(std::span<const MapTrack> tracks, std::span<const WorldObservation> dets,
                               const IouOptions& options) {
  const size_t m = tracks.size(), n = dets.size();
  std::vector<int> out(n, -1);
  if (m == 0 || n == 0) return out;
  // Other classes get IoU 0: cost 1, never accepted, so the solver may pair them harmlessly.
  std::vector<double> iou(m * n, 0.0), cost(m * n);
  for (size_t i = 0; i < m; ++i) {
    const Box3D box = to_box(estimate(tracks[i]));
    const uint32_t cls = track_class(tracks[i]);
    for (size_t j = 0; j < n; ++j) {
      if (dets[j].class_id == cls) iou[i * n + j] = odam::iou(box, {dets[j].t_wo, dets[j].dims, dets[j].yaw_wo});
      cost[i * n + j] = 1.0 - iou[i * n + j];
    }
  }
  const std::vector<int> track_to_det = hungarian(cost, m, n);
  for (size_t i = 0; i < m; ++i) {
    const int j = track_to_det[i];
    if (j >= 0 && iou[i * n + size_t(j)] > options.min_iou) out[size_t(j)] = int(i);
  }
  return out;
}

}  // namespace odam::mapping

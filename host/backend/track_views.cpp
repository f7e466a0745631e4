#include "host/backend/track_views.h"

namespace odam::backend {

std::vector<View> track_views(const mapping::MapTrack& track, const FramePoses& poses) {
  std::vector<View> views;
  for (const mapping::WorldObservation& o : track.observations)
    if (const Eigen::Matrix4d* t_wc = poses.find(o.frame)) views.push_back({*t_wc, o.box, o.frame});
  return views;
}

mapping::TrackEstimate to_estimate(const SuperQuadric& q) {
  mapping::TrackEstimate e;
  e.t_wo = {q.center.x(), q.center.y(), q.center.z()};
  e.dims = {2 * q.axes.x(), 2 * q.axes.y(), 2 * q.axes.z()};
  e.yaw_wo = q.yaw();
  e.epsilon = {q.epsilon.x(), q.epsilon.y()};
  return e;
}

}  // namespace odam::backend

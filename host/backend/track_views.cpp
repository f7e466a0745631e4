#include "host/backend/track_views.h"

namespace odam::backend {

std::vector<View> track_views(const mapping::MapTrack& track, const FramePoses& poses) {
  std::vector<View> views;
  for (const mapping::WorldObservation& o : track.observations)
    if (const Eigen::Matrix4d* t_wc = poses.find(o.frame)) views.push_back({*t_wc, o.box, o.frame});
  return views;
}

size_t frames_in_view(const std::array<double, 3>& t_wo, const FramePoses& poses, const CameraModel& camera) {
  size_t n = 0;
  for (const auto& [frame, t_wc] : poses.all()) {
    const std::array<double, 3> p = world_to_camera(t_wc, t_wo);
    if (p[2] < 0.3) continue;
    const Eigen::Vector3d uv = camera.k * Eigen::Vector3d(p[0] / p[2], p[1] / p[2], 1.0);
    if (uv.x() >= 0 && uv.y() >= 0 && uv.x() < camera.width && uv.y() < camera.height) ++n;
  }
  return n;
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

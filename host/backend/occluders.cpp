#include "host/backend/occluders.h"

#include <algorithm>

#include "host/backend/track_views.h"

namespace odam::backend {

OccluderRule occluder_rule(const CameraModel& cam) {
  OccluderRule rule;
  rule.tolerance_px = 0.025 * std::max(cam.width, cam.height);
  return rule;
}

double camera_depth(const std::array<double, 3>& t_wo, const Eigen::Matrix4d& t_wc) {
  const Eigen::Vector3d p(t_wo[0], t_wo[1], t_wo[2]);
  // Depth is the camera's z: the third row of the world-to-camera rotation, R_wc's third column.
  return t_wc.block<3, 1>(0, 2).dot(p - t_wc.block<3, 1>(0, 3));
}

std::array<bool, 4> covered_sides(const std::array<double, 4>& box, double depth, std::span<const Occluder> others,
                                  const OccluderRule& rule) {
  std::array<bool, 4> covered{};
  for (const Occluder& e : others) {
    if (!(e.depth < depth - rule.min_gap)) continue;
    for (size_t s = 0; s < 4; ++s) {
      // Side s lies on axis a (0: u, 1: v) at coordinate c; outward is -1 for x1, y1 and +1 for x2, y2.
      const size_t a = s % 2, along = 1 - a;
      const double c = box[s], outward = s < 2 ? -1 : 1;
      const double e_lo = e.box[a], e_hi = e.box[a + 2];
      // The occluder spans the strip just outside the side: it starts no further than the
      // tolerance inside and reaches the tolerance beyond.
      const double beyond = c + outward * rule.tolerance_px;
      if (!(e_lo <= beyond && e_hi >= beyond)) continue;
      const double length = box[along + 2] - box[along];
      const double overlap = std::min(box[along + 2], e.box[along + 2]) - std::max(box[along], e.box[along]);
      if (length > 0 && overlap >= rule.min_overlap * length) covered[s] = true;
    }
  }
  return covered;
}

FrameOccluders::FrameOccluders(std::span<const mapping::MapTrack> tracks, const FramePoses& poses, OccluderRule rule)
    : rule_(rule) {
  for (const mapping::MapTrack& track : tracks)
    for (const mapping::WorldObservation& o : track.observations)
      if (const Eigen::Matrix4d* t_wc = poses.find(o.frame))
        frames_[o.frame].push_back({o.box, camera_depth(o.t_wo, *t_wc)});
}

std::array<bool, 4> FrameOccluders::covered(const mapping::WorldObservation& o, const Eigen::Matrix4d& t_wc) const {
  const auto it = frames_.find(o.frame);
  if (it == frames_.end()) return {};
  // The observation itself is in its frame's list, at its own depth, which min_gap leaves out.
  return covered_sides(o.box, camera_depth(o.t_wo, t_wc), it->second, rule_);
}

}  // namespace odam::backend

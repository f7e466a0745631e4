#pragma once
// From the tracker's world-frame observations to the fit's views: the camera pose of every frame
// seen so far, and a track's observations paired with the poses of their frames.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

#include "host/backend/fit.h"
#include "host/mapping/tracks.h"

namespace odam::backend {

class FramePoses {
 public:
  void set(uint32_t frame, const Eigen::Matrix4d& t_wc) { poses_[frame] = t_wc; }
  const Eigen::Matrix4d* find(uint32_t frame) const {
    const auto it = poses_.find(frame);
    return it == poses_.end() ? nullptr : &it->second;
  }

 private:
  std::map<uint32_t, Eigen::Matrix4d> poses_;
};

// The track's observations as views, oldest first; observations of frames without a pose are left out.
std::vector<View> track_views(const mapping::MapTrack& track, const FramePoses& poses);

// A fitted shape as the estimate the association step projects (mapping::reexpress).
mapping::TrackEstimate to_estimate(const SuperQuadric& q);

}  // namespace odam::backend

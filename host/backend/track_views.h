#pragma once
// From the tracker's world-frame observations to the fit's views: the camera pose of every frame
// seen so far, and a track's observations paired with the poses of their frames.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

#include "host/backend/fit.h"
#include "host/core/camera.h"
#include "host/mapping/tracks.h"

namespace odam::backend {

class FramePoses {
 public:
  void set(uint32_t frame, const Eigen::Matrix4d& t_wc) { poses_[frame] = t_wc; }
  const Eigen::Matrix4d* find(uint32_t frame) const {
    const auto it = poses_.find(frame);
    return it == poses_.end() ? nullptr : &it->second;
  }
  const std::map<uint32_t, Eigen::Matrix4d>& all() const { return poses_; }

 private:
  std::map<uint32_t, Eigen::Matrix4d> poses_;
};

// The track's observations as views, oldest first; observations of frames without a pose are left out.
std::vector<View> track_views(const mapping::MapTrack& track, const FramePoses& poses);

// How many of the frames in `poses` had the world point in view: at least 0.3 m in front of the
// camera and projecting into the image.
size_t frames_in_view(const std::array<double, 3>& t_wo, const FramePoses& poses, const CameraModel& camera);

// A fitted shape as the estimate the association step projects (mapping::reexpress).
mapping::TrackEstimate to_estimate(const SuperQuadric& q);

}  // namespace odam::backend

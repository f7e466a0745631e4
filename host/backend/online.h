#pragma once
// The back-end while the sequence runs (the paper's schedule): after each frame, every track
// that has gathered another `every` (50) observations since its last fit is refitted with a few
// iterations, warm-started from its previous fit. The association step then projects the
// fitted shape instead of the detector mean:
//
//   OnlineFitter online(tracker.store(), camera, &prior);
//   ... tracker.step(frame) ...;  online.after_frame(frame.frame, frame.t_wc);
//   reexpress(track, online.estimate(i), t_wc, camera);
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "host/backend/fit.h"
#include "host/backend/track_views.h"
#include "host/core/camera.h"
#include "host/mapping/tracks.h"

namespace odam::backend {

struct OnlineOptions {
  int every = 50;  // observations between refits of a track
  FitOptions fit = few_iterations();

  static FitOptions few_iterations() {
    FitOptions o;
    o.iterations = 5;
    return o;
  }
};

class OnlineFitter {
 public:
  // `store` must outlive the fitter (the tracker's store: tracks are only ever added or grown).
  OnlineFitter(const mapping::TrackStore& store, const CameraModel& camera, const ScalePrior* prior,
               OnlineOptions options = {});

  // Records the frame's pose (call it for every frame, after the tracker's step for that frame)
  // and refits the tracks that are due. Returns the indices of the tracks refitted.
  std::vector<size_t> after_frame(uint32_t frame, const Eigen::Matrix4d& t_wc);

  // The track's estimate for reexpress: its latest fit, or its detector mean before the first
  // one (and while it has fewer than 10 usable views).
  mapping::TrackEstimate estimate(size_t track) const;
  // The latest fit that optimised the track, or null.
  const FitResult* fitted(size_t track) const;
  const FramePoses& poses() const { return poses_; }

 private:
  const mapping::TrackStore& store_;
  CameraModel camera_;
  const ScalePrior* prior_;
  OnlineOptions options_;
  FramePoses poses_;
  std::vector<size_t> refit_at_;  // per track: the observation count that triggers its next refit
  std::vector<std::optional<FitResult>> fits_;
};

}  // namespace odam::backend

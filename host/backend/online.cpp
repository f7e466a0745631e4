#include "host/backend/online.h"

#include <algorithm>

#include "host/core/camera.h"

namespace odam::backend {

OnlineFitter::OnlineFitter(const mapping::TrackStore& store, const CameraModel& camera, const ScalePrior* prior,
                           OnlineOptions options)
    : store_(store), camera_(camera), prior_(prior), options_(options) {}

std::vector<size_t> OnlineFitter::after_frame(uint32_t frame, const Eigen::Matrix4d& t_wc) {
  poses_.set(frame, t_wc);
  const size_t every = size_t(std::max(1, options_.every));
  refit_at_.resize(store_.size(), every);
  fits_.resize(store_.size());
  std::vector<size_t> refitted;
  for (size_t t = 0; t < store_.size(); ++t) {
    const mapping::MapTrack& track = store_.tracks()[t];
    if (track.observations.size() < refit_at_[t]) continue;
    refit_at_[t] = (track.observations.size() / every + 1) * every;
    const std::vector<View> views = track_views(track, poses_);
    const SuperQuadric* start = fits_[t] ? &fits_[t]->shape : nullptr;
    FitResult r =
        fit_object(mapping::track_class(track), mapping::estimate(track), views, camera_, prior_, options_.fit, start);
    if (!r.optimised) continue;
    fits_[t] = std::move(r);
    refitted.push_back(t);
  }
  return refitted;
}

mapping::TrackEstimate OnlineFitter::estimate(size_t track) const {
  if (const FitResult* f = fitted(track)) return to_estimate(f->shape);
  return mapping::estimate(store_.tracks()[track]);
}

const FitResult* OnlineFitter::fitted(size_t track) const {
  return track < fits_.size() && fits_[track] ? &*fits_[track] : nullptr;
}

}  // namespace odam::backend

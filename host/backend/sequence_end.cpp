#include "host/backend/sequence_end.h"

#include <algorithm>

#include "host/core/camera.h"
#include "host/mapping/tracker.h"

namespace odam::backend {
namespace {

double mean_score(const mapping::MapTrack& track) {
  double sum = 0;
  for (const mapping::WorldObservation& o : track.observations) sum += o.score;
  return sum / double(track.observations.size());
}

// Whether an object seen in `frames` frames is mapped (SequenceOptions::min_frames, min_seen_share).
bool seen_enough(const mapping::MapTrack& merged, size_t frames, const FramePoses& poses, const CameraModel& camera,
                 const SequenceOptions& options) {
  if (frames >= options.min_frames) return true;
  if (options.min_seen_share <= 0 || frames < kMinSeenFrames) return false;
  const size_t in_view = frames_in_view(mapping::estimate(merged).t_wo, poses, camera);
  return double(frames) >= options.min_seen_share * double(in_view);
}

}  // namespace

std::vector<MappedObject> finish_sequence(const mapping::TrackStore& store, const FramePoses& poses,
                                          const CameraModel& camera, const ScalePrior* prior,
                                          const SequenceOptions& options, const OnlineFitter* online) {
  const std::span<const mapping::MapTrack> tracks = store.tracks();
  std::vector<FitResult> fits;
  std::vector<Box3D> boxes;
  for (size_t t = 0; t < tracks.size(); ++t) {
    const FitResult* warm = online ? online->fitted(t) : nullptr;
    fits.push_back(fit_object(mapping::track_class(tracks[t]), mapping::estimate(tracks[t]),
                              track_views(tracks[t], poses), camera, prior, options.fit,
                              warm ? &warm->shape : nullptr));
    boxes.push_back(fits.back().box);
  }

  std::vector<MappedObject> map;
  std::vector<mapping::MapTrack> kept;  // each map object's (merged) track
  for (const std::vector<size_t>& group : merge_groups(tracks, boxes, options.merge)) {
    mapping::MapTrack merged = group.size() == 1 ? tracks[group[0]] : merge_tracks(tracks, group);
    std::vector<uint32_t> frames = mapping::frame_ids(merged);
    if (!seen_enough(merged, frames.size(), poses, camera, options)) continue;
    MappedObject o;
    o.id = uint32_t(map.size());
    o.class_id = majority_class(tracks, group);
    // A merged track starts again from its own detector mean, as released.
    o.fit = group.size() == 1 ? fits[group[0]]
                              : fit_object(o.class_id, mapping::estimate(merged), track_views(merged, poses), camera,
                                           prior, options.fit);
    o.frames = std::move(frames);
    std::sort(o.frames.begin(), o.frames.end());
    for (size_t t : group) o.tracks.push_back(tracks[t].id);
    o.score = mean_score(merged);
    map.push_back(std::move(o));
    kept.push_back(std::move(merged));
  }
  if (options.floor.prior == FloorPrior::Estimate)
    if (const std::optional<double> floor = estimate_floor(map, options.floor.min_objects)) {
      FitOptions fit = options.fit;
      fit.floor = *floor;
      for (size_t k = 0; k < map.size(); ++k) {
        MappedObject& o = map[k];
        if (!o.fit.optimised || !near_floor(o, *floor, options.floor.gate)) continue;
        FitResult floored = fit_object(o.class_id, mapping::estimate(kept[k]), track_views(kept[k], poses), camera,
                                       prior, fit, &o.fit.shape);
        o.floor = keep_floor_refit(floored, options.floor.slack) ? FloorRefit::Kept : FloorRefit::Refused;
        if (o.floor == FloorRefit::Kept) o.fit = std::move(floored);
      }
    }
  return map;
}

}  // namespace odam::backend

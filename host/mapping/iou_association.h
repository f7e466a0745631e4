#pragma once
// The `--association iou` baseline: detections in the world frame matched to the tracks'
// current estimates by Hungarian on 1 - 3D IoU, same class only.
#include <span>
#include <vector>

#include "host/mapping/tracks.h"

namespace odam::mapping {

struct IouOptions {
  // A pair is accepted when its IoU is above this. 0.1 is the decision rule's match threshold:
  // low, since a single noisy view of an object overlaps the track's mean loosely.
  double min_iou = 0.1;
};

// For each detection, the index of its track in `tracks`, or -1 (it starts a new track).
std::vector<int> iou_associate(std::span<const MapTrack> tracks, std::span<const WorldObservation> dets,
                               const IouOptions& options = {});
// The same over only the tracks listed in `candidates` (indices into `tracks`, which the result
// also holds).
std::vector<int> iou_associate(std::span<const MapTrack> tracks, std::span<const size_t> candidates,
                               std::span<const WorldObservation> dets, const IouOptions& options = {});

// The 3D IoU of a detection with a track's current estimate; 0 when their classes differ.
double track_iou(const MapTrack& track, const WorldObservation& det);

}  // namespace odam::mapping

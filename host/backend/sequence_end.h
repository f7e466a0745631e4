#pragma once
// The back-end at the end of a sequence, as one call: a full solve of every track (from its
// online fit when there is one), merging of split tracks, and a fresh fit of each merged track.
#include <span>
#include <vector>

#include "host/backend/fit.h"
#include "host/backend/floor.h"
#include "host/backend/mapped_object.h"
#include "host/backend/merge.h"
#include "host/backend/online.h"
#include "host/backend/track_views.h"
#include "host/core/camera.h"

namespace odam::backend {

// The fewest frames an object kept by SequenceOptions::min_seen_share is seen in.
constexpr size_t kMinSeenFrames = 5;

struct SequenceOptions {
  FitOptions fit;  // the full solve
  MergeOptions merge;
  // Merged objects seen in fewer frames are left out of the map. 1 keeps every object, as the
  // released code does; a weaker detector's one-off false positives make short tracks (docs/pipeline.md).
  size_t min_frames = 1;
  // Above 0, an object seen in fewer than min_frames frames stays when it was seen in at least
  // kMinSeenFrames frames and in at least this share of the frames that had its detection mean's
  // centre in view (frames_in_view): an object in view only briefly but seen whenever it was.
  double min_seen_share = 0;
  FloorOptions floor;  // none, as released
};

// The map, one object per merged group seen in at least min_frames frames, in the order of the
// groups' first tracks; ids 0, 1, ... With a floor prior, the objects near the map's floor are
// then refitted from their fits with the floor term.
// `online` (optional) supplies warm starts; `poses` the pose of every frame the tracks saw.
std::vector<MappedObject> finish_sequence(const mapping::TrackStore& store, const FramePoses& poses,
                                          const CameraModel& camera, const ScalePrior* prior,
                                          const SequenceOptions& options = {}, const OnlineFitter* online = nullptr);

}  // namespace odam::backend

#pragma once
// Merging the tracks of one object that the tracker split (docs/released-code.md, "Back-end"): two
// tracks may merge when their median classes agree (sofa and chair also agree with each other);
// their distance is 1 - the oriented 3D IoU of their boxes; average-linkage agglomerative
// clustering joins clusters while their distance is below 0.95. A merged track keeps, in each
// frame, the observation of its longest member, and takes the majority class of all members'
// detections.
#include <cstdint>
#include <span>
#include <vector>

#include "host/core/box3d.h"
#include "host/mapping/tracks.h"

namespace odam::backend {

struct MergeOptions {
  double distance_threshold = 0.95;  // clusters closer than this (1 - IoU, average linkage) merge
};

// The lower median of the track's observation class ids.
uint32_t median_class(const mapping::MapTrack& track);

// Same class, or one sofa and one chair (detectors confuse them; the released code merges them).
bool compatible_classes(uint32_t a, uint32_t b);

// Groups of track indices (each ascending, groups ordered by their first member); every track is
// in exactly one group. boxes[i] is track i's fitted box.
std::vector<std::vector<size_t>> merge_groups(std::span<const mapping::MapTrack> tracks, std::span<const Box3D> boxes,
                                              const MergeOptions& options = {});

// One track of the group's observations: per frame the one of the longest member (the earliest
// member on ties), in frame order. It takes the first member's id.
mapping::MapTrack merge_tracks(std::span<const mapping::MapTrack> tracks, std::span<const size_t> group);

// The class most of the group's detections have (the smallest id on ties).
uint32_t majority_class(std::span<const mapping::MapTrack> tracks, std::span<const size_t> group);

}  // namespace odam::backend

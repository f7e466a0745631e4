#pragma once
// Association matching accuracy (the paper's Table 3): the fraction of detections assigned to
// the track of their ground-truth instance, where a track's instance is the ground-truth
// instance most of its detections belong to. Ties go to the smallest instance id; they cannot
// change the accuracy, since either instance gives the track the same number of right
// detections. An instance split over several tracks is not penalised; tracks that merge
// instances are.
#include <cstdint>
#include <map>
#include <span>

#include "host/core/detection.h"

namespace odam::eval {

struct AssignedDetection {
  int track = -1;  // < 0: assigned to no track, which is always wrong
  // Negative (kNoInstance) for a detection of nothing, a spurious one: it has no right track,
  // so it is left out of the majorities and of the ratio.
  int instance = kNoInstance;
  uint32_t frame = 0;  // orders the identity scores (host/eval/identity.h); the accuracy ignores it
};

struct AssociationScore {
  int correct = 0, counted = 0;
  std::map<int, int> track_instance;  // each track's majority instance
  double accuracy() const { return counted == 0 ? 0.0 : static_cast<double>(correct) / counted; }
};

AssociationScore association_accuracy(std::span<const AssignedDetection> detections);

}  // namespace odam::eval

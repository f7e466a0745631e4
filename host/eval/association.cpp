#include "host/eval/association.h"

namespace odam::eval {

AssociationScore association_accuracy(std::span<const AssignedDetection> detections) {
  AssociationScore s;
  std::map<int, std::map<int, int>> votes;  // track -> instance -> detections
  for (const auto& d : detections) {
    if (d.instance < 0) continue;
    ++s.counted;
    if (d.track >= 0) ++votes[d.track][d.instance];
  }
  for (const auto& [track, by_instance] : votes) {
    int best = 0, best_votes = 0;
    // Ascending instance ids with a strict comparison keep the smallest id on a tie.
    for (const auto& [instance, n] : by_instance) {
      if (n <= best_votes) continue;
      best = instance;
      best_votes = n;
    }
    s.track_instance[track] = best;
    s.correct += best_votes;
  }
  return s;
}

}  // namespace odam::eval

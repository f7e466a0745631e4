#include "host/pipeline/map_scores.h"

#include <algorithm>

namespace odam::pipeline {

std::vector<eval::AssignedDetection> assigned_detections(std::span<const FrameAssignment> assignments) {
  std::vector<eval::AssignedDetection> out;
  for (const auto& f : assignments)
    for (size_t i = 0; i < f.tracks.size(); ++i) out.push_back({f.tracks[i], f.instances[i], f.frame});
  return out;
}

namespace {

bool any_known(std::span<const eval::AssignedDetection> dets) {
  return std::any_of(dets.begin(), dets.end(), [](const auto& d) { return d.instance != kNoInstance; });
}

}  // namespace

std::optional<eval::AssociationScore> score_association(std::span<const FrameAssignment> assignments) {
  const auto dets = assigned_detections(assignments);
  if (!any_known(dets)) return std::nullopt;
  return eval::association_accuracy(dets);
}

std::optional<eval::IdentityScore> score_identity(std::span<const FrameAssignment> assignments) {
  const auto dets = assigned_detections(assignments);
  if (!any_known(dets)) return std::nullopt;
  return eval::identity_scores(dets);
}

}  // namespace odam::pipeline

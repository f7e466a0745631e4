#include "host/pipeline/map_scores.h"

#include <algorithm>

namespace odam::pipeline {

std::vector<eval::Prediction> predictions(std::span<const backend::MappedObject> objects, const std::string& scene) {
  std::vector<eval::Prediction> out;
  for (const auto& o : objects)
    out.push_back({scene, o.class_id < uint32_t(eval::kNumClasses) ? int(o.class_id) : -1, o.fit.box,
                   o.score < 0 ? 0.0 : o.score});
  return out;
}

std::vector<eval::Evaluation> score_boxes(std::span<const eval::Prediction> pred, std::span<const eval::GroundTruth> gt,
                                          eval::Protocol protocol) {
  std::vector<eval::Evaluation> out;
  for (double t : kThresholds) out.push_back(eval::evaluate(pred, gt, t, protocol));
  return out;
}

std::vector<eval::AssignedDetection> assigned_detections(std::span<const FrameAssignment> assignments) {
  std::vector<eval::AssignedDetection> out;
  for (const auto& f : assignments)
    for (size_t i = 0; i < f.tracks.size(); ++i) out.push_back({f.tracks[i], f.instances[i], f.frame});
  return out;
}

namespace {

bool any_known(std::span<const eval::AssignedDetection> dets) {
  return std::any_of(dets.begin(), dets.end(), [](const auto& d) { return d.instance != eval::kNoInstance; });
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

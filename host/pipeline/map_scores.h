#pragma once
// How good a map is: the Scan2CAD detection scores of its boxes against the sequence's ground
// truth (host/eval/), and the association accuracy of the detections whose ground-truth
// instance is known.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/backend/mapped_object.h"
#include "host/eval/association.h"
#include "host/eval/protocol.h"
#include "host/pipeline/sequence_mapper.h"

namespace odam::pipeline {

inline constexpr std::array<double, 2> kThresholds = {0.25, 0.5};

// The map's objects as predictions of `scene`, scored by their mean detection score.
std::vector<eval::Prediction> predictions(std::span<const backend::MappedObject> objects, const std::string& scene);

// kThresholds, in order.
std::vector<eval::Evaluation> score_boxes(std::span<const eval::Prediction> pred, std::span<const eval::GroundTruth> gt,
                                          eval::Protocol protocol = eval::Protocol::Released);

// Empty when no detection has a known instance.
std::optional<eval::AssociationScore> score_association(std::span<const FrameAssignment> assignments);

}  // namespace odam::pipeline

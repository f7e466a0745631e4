#pragma once
// How good a map is: the Scan2CAD detection scores of its boxes against the sequence's ground
// truth (host/eval/), and the association accuracy and identity scores of the detections whose
// ground-truth instance is known.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/backend/mapped_object.h"
#include "host/eval/association.h"
#include "host/eval/identity.h"
#include "host/eval/protocol.h"
#include "host/pipeline/sequence_mapper.h"

namespace odam::pipeline {

inline constexpr std::array<double, 2> kThresholds = {0.25, 0.5};

// The map's objects as predictions of `scene`, scored by their mean detection score.
std::vector<eval::Prediction> predictions(std::span<const backend::MappedObject> objects, const std::string& scene);

// kThresholds, in order.
std::vector<eval::Evaluation> score_boxes(std::span<const eval::Prediction> pred, std::span<const eval::GroundTruth> gt,
                                          eval::Protocol protocol = eval::Protocol::Released);

// Every detection of the sequence, with its frame, track and instance.
std::vector<eval::AssignedDetection> assigned_detections(std::span<const FrameAssignment> assignments);

// Empty when no detection has a known instance.
std::optional<eval::AssociationScore> score_association(std::span<const FrameAssignment> assignments);
std::optional<eval::IdentityScore> score_identity(std::span<const FrameAssignment> assignments);

}  // namespace odam::pipeline

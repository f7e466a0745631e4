#pragma once
// How good a map's association is: the association accuracy and identity scores of the
// detections whose ground-truth instance is known (its boxes: host/eval/map_boxes.h).
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/eval/association.h"
#include "host/eval/identity.h"
#include "host/pipeline/sequence_mapper.h"

namespace odam::pipeline {

// Every detection of the sequence, with its frame, track and instance.
std::vector<eval::AssignedDetection> assigned_detections(std::span<const FrameAssignment> assignments);

// Empty when no detection has a known instance.
std::optional<eval::AssociationScore> score_association(std::span<const FrameAssignment> assignments);
std::optional<eval::IdentityScore> score_identity(std::span<const FrameAssignment> assignments);

}  // namespace odam::pipeline

#pragma once
// How good a map's boxes are: its objects as predictions, and their Scan2CAD detection scores
// against the sequence's ground truth at both of the paper's thresholds.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "host/backend/mapped_object.h"
#include "host/eval/protocol.h"

namespace odam::eval {

inline constexpr std::array<double, 2> kThresholds = {0.25, 0.5};

// The map's objects as predictions of `scene`, scored by their mean detection score.
std::vector<Prediction> predictions(std::span<const backend::MappedObject> objects, const std::string& scene);

// kThresholds, in order.
std::vector<Evaluation> score_boxes(std::span<const Prediction> pred, std::span<const GroundTruth> gt,
                                    Protocol protocol = Protocol::Released);

}  // namespace odam::eval

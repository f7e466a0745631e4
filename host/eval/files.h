#pragma once
// The files of `odam eval` (docs/files.md): map.json predictions and GT.json ground truth in,
// the result JSON out. Malformed input throws Error naming the file and the key, e.g.
// "GT.json: objects[3].size: expected 3 numbers".
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/eval/protocol.h"

namespace odam::io {
class Sequence;
}

namespace odam::eval {

// map.json: {"objects": [{"class" and/or "class_id", "box": {"center", "size", "yaw"},
// optional "score", optional "scene"}], optional "meta": {"scene"}}. An object's own scene
// wins over meta.scene. A class outside the evaluation classes reads as class_id -1.
std::vector<Prediction> read_predictions(const std::filesystem::path& path);

// GT.json: {"objects": [{"class", "center", "size", "yaw", optional "scene"}]}.
std::vector<GroundTruth> read_ground_truth(const std::filesystem::path& path);

// GT.json for `scene`, one object per line: {"scene", "objects": [{"class", "class_id", "center",
// "size", "yaw"}]}, written to a temporary name and renamed. Boxes of other classes than the 8
// evaluation classes (class_id -1) are left out.
void write_ground_truth(const std::filesystem::path& path, const std::string& scene, std::span<const GroundTruth> gt);

// {"thresholds": {"0.25": {"classes": {"display": {"tp", "n_pred", "n_gt", "precision",
// "recall", "f1"}, ...}, "average": {...}}, ...}}, classes in class-id order.
nlohmann::ordered_json results_json(std::span<const Evaluation> results);

// results_json, written to a temporary name beside `path` and then renamed over it.
void write_results(const std::filesystem::path& path, std::span<const Evaluation> results);

// The sequence's ground truth: its gt/objects.json when there is one, else an ARKitScenes
// capture's annotation (io/arkit_annotation.h; boxes of labels without an odam class left out),
// else nullopt (an annotation without boxes of odam's classes is an empty list, not none).
std::optional<std::vector<GroundTruth>> read_sequence_ground_truth(const io::Sequence& sequence);

}  // namespace odam::eval

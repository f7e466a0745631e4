#pragma once
// assignments.json (docs/files.md): the track each detection of a run joined, beside its
// ground-truth instance, so that `odam eval --assignments` can score the association by
// identity after the run. Malformed files throw Error naming the file and the key, e.g.
// "A.json: frames[2].instances: expected 3 integers in [0, 2147483647], as many as \"tracks\"".
#include <filesystem>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/eval/association.h"

namespace odam::eval {

// {"frames": [{"frame": i, "tracks": [t, ...], "instances": [k, ...]}], "meta": {...}?}: per
// detection, in the frame's detection order, its track (-1: dropped) and its instance (0: none
// known or a detection of nothing). Each frame once.
std::vector<AssignedDetection> read_assignments(const std::filesystem::path& path);

// Frames in ascending order; `meta`, when not null, is stored as "meta". Written to a temporary
// name and renamed.
void write_assignments(const std::filesystem::path& path, std::span<const AssignedDetection> detections,
                       const nlohmann::json& meta = nullptr);

}  // namespace odam::eval

#pragma once
// The files `odam run` writes into its output folder (docs/pipeline.md): map.json,
// objects.ply and objects.glb, overlays/<frame>.jpg (the final map's boxes projected into the
// frames), topdown.png (with the ground truth, when the sequence has it, and the camera path)
// and map.html (all of it in 3D, docs/viewer.md).
#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "host/backend/mapped_object.h"
#include "host/eval/protocol.h"
#include "host/io/sequence.h"

namespace odam::pipeline {

struct OutputOptions {
  size_t overlay_every = 1;  // every n-th frame of the run gets an overlay; 0: none
};

// map.json (its meta gains "fits_rejected": the objects the fit guard rails kept at their start,
// by reason, and "floor_refits": the floor prior's refits kept and refused), objects.ply and
// objects.glb.
void write_map_files(const std::filesystem::path& dir, std::span<const backend::MappedObject> objects,
                     const nlohmann::ordered_json& meta);

void write_pictures(const std::filesystem::path& dir, const io::Sequence& sequence,
                    std::span<const backend::MappedObject> objects, std::span<const eval::GroundTruth> ground_truth,
                    const OutputOptions& options = {});

}  // namespace odam::pipeline

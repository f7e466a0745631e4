#pragma once
// Writes map.html for a map, with the camera path of the sequence it was made from when there is
// one: what `odam run` writes beside map.json, and what `odam view` writes.
#include <filesystem>

#include "host/io/sequence.h"
#include "host/viewer/viewer_data.h"

namespace odam::viewer {

// `input.frames` and `input.camera` are filled from `sequence` when it is given, each frame
// showing its picture under `overlays_dir` if there is one (sequence_frames.h).
void write_map_page(const std::filesystem::path& path, ViewerInput input, const io::Sequence* sequence,
                    const std::filesystem::path& overlays_dir);

}  // namespace odam::viewer

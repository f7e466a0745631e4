#pragma once
// `odam synth`: generated rooms, or a given scanned mesh, rendered along a scan trajectory and
// written as sequences.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "host/synth/layout.h"
#include "host/synth/sequence_writer.h"

namespace odam::synth {

// How a generated room is rendered: lit and textured; as a scan of it (host/synth/scan_bake.h)
// drawn unlit as a user's --mesh is; or lit and textured through a real camera's faults
// (host/synth/photo.h).
enum class Style { Procedural, Scan, Photo };
Style parse_style(std::string_view s);  // throws std::invalid_argument listing the choices

struct SynthOptions {
  int frames = 300;
  uint64_t seed = 0;
  Occlusion occlusion = Occlusion::Normal;  // generated rooms only
  Style style = Style::Procedural;          // generated rooms only
  SequenceOptions sequence;
};

struct SceneReport {
  std::string name;
  int frames = 0;
  int objects = 0;
  double seconds = 0;  // layout, rendering and writing
};

// Scene `index` of the run with `options.seed`: "synth<seed>_<index, 4 digits>". Each scene
// depends only on (seed, index), never on how many scenes the run makes.
std::string room_scene_name(uint64_t seed, int index);

// Generates that room and writes its sequence to out/<name>. With Style::Scan the sequence
// also holds the scan as mesh.ply (binary, sRGB colours, `instance`), which --mesh renders too.
SceneReport write_room_scene(const std::filesystem::path& out, int index, const SynthOptions& options);

// Renders the mesh along a trajectory inside its bounds into out/<name>. The name is the "scene"
// of `gt` when it has one, else the PLY file's stem; `gt` (validated as GT.json) is copied to
// gt/objects.json.
SceneReport write_mesh_scene(const std::filesystem::path& out, const std::filesystem::path& ply,
                             const std::optional<std::filesystem::path>& gt, const SynthOptions& options);

}  // namespace odam::synth

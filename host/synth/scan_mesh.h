#pragma once
// A user's scan (a PLY mesh, host/io/ply_file.h) as the renderer's mesh: one Unlit material,
// since a scan's colours carry its lighting; sRGB colours turned into linear light (grey when
// the file has none); each triangle's instance the one most of its vertices have.
#include <filesystem>
#include <string>

#include "host/io/ply_file.h"

#include "host/synth/mesh.h"

namespace odam::synth {

struct ScanMesh {
  Mesh mesh;
  bool has_colour = false;
  bool has_instance = false;
};

// Throws Error naming the file on anything malformed, a coordinate beyond float range or an
// instance outside 0..65535 included.
ScanMesh read_scan(const std::filesystem::path& path);

// The same from a mesh already in memory (a baked scan, host/synth/scan_bake.h); `source` names it
// in errors.
ScanMesh scan_from_ply(const io::PlyMesh& ply, const std::string& source);

}  // namespace odam::synth

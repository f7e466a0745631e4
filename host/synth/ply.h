#pragma once
// Reads a triangle mesh from a PLY file (ascii or binary little-endian): vertex x, y, z, optional
// red, green, blue (uchar 0..255, or float 0..1) and an optional integer `instance` (0 =
// background); faces as vertex index lists (polygons are split into fans). Other elements and
// properties are skipped.
#include <filesystem>

#include "host/synth/mesh.h"

namespace odam::synth {

struct PlyMesh {
  Mesh mesh;  // one Unlit material; each triangle's instance is the one most of its vertices have
  bool has_colour = false;
  bool has_instance = false;
};

// Throws rt::Error naming the file (and the header line or element) on anything malformed.
PlyMesh read_ply(const std::filesystem::path& path);

}  // namespace odam::synth

#pragma once
// objects.ply: one super-quadric mesh (host/backend/mesh.h) per map object, its vertices
// coloured by class, as one PLY file (binary little-endian or ASCII) with
//   element vertex: float x, y, z; uchar red, green, blue; int object (the map id)
//   element face: list uchar int vertex_indices
// written to a temporary name and renamed.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "host/backend/mapped_object.h"

namespace odam::backend {

enum class PlyEncoding { Binary, Ascii };

std::string ply_contents(std::span<const MappedObject> objects, PlyEncoding encoding);

void write_ply(const std::filesystem::path& path, std::span<const MappedObject> objects, PlyEncoding encoding = PlyEncoding::Binary);

}  // namespace odam::backend

#pragma once
// objects.glb: the map's objects as glTF 2.0 (binary container, one file), for Blender or any
// glTF viewer. Each object is a node named "<class> <id>" holding a mesh named by its class:
// the super-quadric surface of objects.ply (host/backend/mesh.h), float32 positions in the map's
// world frame and uint32 triangle indices, with one material per class in the class colour
// (host/core/class_colors.h, converted from sRGB to glTF's linear base colour). No normals: glTF
// readers then shade flat. The nodes hang under one root node whose rotation takes odam's z-up
// world to glTF's y-up (x, y, z) -> (x, z, -y). Node extras carry the map id, class and score.
// Written to a temporary name and renamed.
#include <filesystem>
#include <span>
#include <string>

#include "host/backend/mapped_object.h"

namespace odam::backend {

std::string glb_contents(std::span<const MappedObject> objects);

void write_glb(const std::filesystem::path& path, std::span<const MappedObject> objects);

}  // namespace odam::backend

#pragma once
// objects.ply: one super-quadric mesh (host/backend/mesh.h) per map object, its vertices
// coloured by class and labelled with the object's map id (vertex property `object`), as one
// PLY file (host/io/ply_file.h).
#include <filesystem>
#include <span>
#include <string>

#include "host/backend/mapped_object.h"
#include "host/io/ply_file.h"

namespace odam::backend {

io::PlyMesh objects_mesh(std::span<const MappedObject> objects);

std::string ply_contents(std::span<const MappedObject> objects, io::PlyEncoding encoding);

void write_ply(const std::filesystem::path& path, std::span<const MappedObject> objects,
               io::PlyEncoding encoding = io::PlyEncoding::Binary);

}  // namespace odam::backend

#pragma once
// map.json (docs/backend.md, "Files"):
//   {"objects": [{"id", "class", "class_id", "center": [x, y, z], "yaw", "axes": [a1, a2, a3],
//                 "epsilon": [e1, e2], "box": {"center", "size", "yaw"}, "observations": [frame ids],
//                 "n_views", "optimised", "score"?}],
//    "meta": {...}}
// written to a temporary name and renamed (host/io/atomic_file.h).
#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "host/backend/mapped_object.h"

namespace odam::backend {

// `meta` is copied as the "meta" object (e.g. {"representation", "prior", "loss"}).
nlohmann::ordered_json map_json(std::span<const MappedObject> objects, const nlohmann::ordered_json& meta);

void write_map(const std::filesystem::path& path, std::span<const MappedObject> objects,
               const nlohmann::ordered_json& meta);

}  // namespace odam::backend

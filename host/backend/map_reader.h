#pragma once
// Reads back a map.json that host/backend/map_file.h wrote, for the tools that show or export a
// map after the run (odam view). Every object's super-quadric, box, views and score come back as
// written; malformed input throws Error naming the file and key, e.g.
// "map.json: objects[2].axes: expected 3 numbers".
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/backend/mapped_object.h"

namespace odam::backend {

struct MapFile {
  std::vector<MappedObject> objects;
  nlohmann::ordered_json meta = nlohmann::ordered_json::object();  // {} when the file has none
};

MapFile read_map(const std::filesystem::path& path);

}  // namespace odam::backend

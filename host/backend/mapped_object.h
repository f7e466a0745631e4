#pragma once
// One object of the final map, as map.json and objects.ply write it.
#include <cstdint>
#include <vector>

#include "host/backend/fit.h"

namespace odam::backend {

// What the floor prior did to an object (floor.h): nothing (not near the floor, or no floor),
// its refit standing on the floor kept, or that refit refused because it raised the box term by
// more than the slack (the object keeps its fit without the floor).
enum class FloorRefit { None, Kept, Refused };

struct MappedObject {
  uint32_t id = 0;
  uint32_t class_id = 0;
  FitResult fit;
  std::vector<uint32_t> frames;  // the frames of its observations, ascending
  std::vector<uint32_t> tracks;  // the ids of the tracks merged into it
  double score = -1;             // mean detection score; < 0 when unknown (not written)
  FloorRefit floor = FloorRefit::None;
};

}  // namespace odam::backend

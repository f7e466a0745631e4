#pragma once
// What the drawings need of a map object: its box, class and track id.
#include <cstdint>

#include "host/eval/box3d.h"

namespace odam::pipeline {

struct ObjectView {
  eval::Box3D box;
  int class_id = -1;
  uint32_t id = 0;
};

}  // namespace odam::pipeline

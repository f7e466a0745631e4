#pragma once
// One colour per evaluation class, shared by the overlays, the top-down plot and objects.ply, so
// a class looks the same everywhere. Other classes are grey.
#include <array>
#include <cstdint>

#include "host/eval/classes.h"

namespace odam::pipeline {

using Rgb = std::array<uint8_t, 3>;

inline Rgb class_color(int class_id) {
  static constexpr std::array<Rgb, eval::kNumClasses> kPalette = {{
      {66, 135, 245},   // display
      {245, 166, 35},   // table
      {80, 200, 220},   // bathtub
      {140, 140, 60},   // trashbin
      {200, 60, 160},   // sofa
      {230, 60, 50},    // chair
      {60, 180, 75},    // cabinet
      {150, 90, 40},    // bookshelf
  }};
  if (class_id < 0 || class_id >= eval::kNumClasses) return {160, 160, 160};
  return kPalette[size_t(class_id)];
}

}  // namespace odam::pipeline

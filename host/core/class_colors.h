#pragma once
// One colour per evaluation class, shared by objects.ply, the overlays and the top-down plot, so
// a class looks the same everywhere. Other classes are grey.
#include <array>
#include <cstdint>

#include "host/core/classes.h"

namespace odam {

using Rgb = std::array<uint8_t, 3>;

inline Rgb class_color(int64_t class_id) {
  static constexpr std::array<Rgb, kNumClasses> kPalette = {{
      {66, 135, 245},  // display
      {245, 166, 35},  // table
      {80, 200, 220},  // bathtub
      {140, 140, 60},  // trashbin
      {200, 60, 160},  // sofa
      {230, 60, 50},   // chair
      {60, 180, 75},   // cabinet
      {150, 90, 40},   // bookshelf
  }};
  if (class_id < 0 || class_id >= kNumClasses) return {160, 160, 160};
  return kPalette[size_t(class_id)];
}

}  // namespace odam

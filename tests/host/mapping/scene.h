#pragma once
// Cameras for the mapping tests: a roll-free pose looking at a point (the one of the back-end
// scenes, reference/scenes/look_at.h), and a 640x480 pinhole.
#include <numbers>

#include "host/core/camera.h"
#include "host/mapping/tracks.h"
#include "reference/scenes/look_at.h"

namespace odam::mapping::test {

constexpr double kPi = std::numbers::pi;

using ref::look_at;

inline CameraModel camera() {
  CameraModel c;
  c.k << 500, 0, 320, 0, 500, 240, 0, 0, 1;
  c.width = 640;
  c.height = 480;
  return c;
}

}  // namespace odam::mapping::test

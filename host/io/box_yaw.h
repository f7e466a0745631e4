#pragma once
// A box turned by pi is the same box: yaws of boxes are written wrapped into [0, pi), the range
// of the detector's yaw bins.
#include <cmath>
#include <numbers>

namespace odam::io {

inline double box_yaw(double yaw) {
  double y = std::fmod(yaw, std::numbers::pi);
  if (y < 0) y += std::numbers::pi;
  return y >= std::numbers::pi ? 0 : y;  // -tiny + pi rounds up to pi
}

}  // namespace odam::io

#pragma once
// Upright rectangles on the floor plan (an object's footprint): the placement's collision test
// and the camera's free-space test.
#include <Eigen/Core>

namespace odam::synth {

struct Footprint {
  Eigen::Vector2f centre{0, 0};
  Eigen::Vector2f half{0, 0};  // half extents along the rectangle's own x and y
  float yaw = 0;               // radians about +z

  // The point in the rectangle's own frame.
  Eigen::Vector2f local(const Eigen::Vector2f& p) const;
  // Whether p lies within `margin` of the rectangle (inside it, or closer than margin outside).
  bool near(const Eigen::Vector2f& p, float margin) const;
  // The world position of a point given in the rectangle's frame.
  Eigen::Vector2f world(const Eigen::Vector2f& local_point) const;
};

// Whether the rectangles, each grown by `margin` on every side, overlap (separating axes).
bool overlaps(const Footprint& a, const Footprint& b, float margin);

// Whether the rectangle lies in [lo, hi] (all four corners).
bool inside(const Footprint& f, const Eigen::Vector2f& lo, const Eigen::Vector2f& hi);

}  // namespace odam::synth

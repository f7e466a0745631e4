#pragma once
// A hand-held scan: the camera walks once around the room 1.2-1.7 m above the floor, smoothly,
// mostly looking at objects and now and then past them, with a little hand shake.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace odam::synth {

struct ScanArea {
  Eigen::Vector2f lo{0, 0}, hi{1, 1};  // where the camera may go (floor plan)
  float floor_z = 0;
  // Whether the camera may be at this floor-plan point, keeping `margin` metres from everything.
  std::function<bool(const Eigen::Vector2f&, float margin)> free;
  std::vector<Eigen::Vector3f> targets;    // what it looks at, mostly (object centres)
  std::vector<Eigen::Vector3f> backdrops;  // what it looks at otherwise (walls, far points)
};

// `frames` camera-to-world poses (OpenCV camera). Throws std::invalid_argument when the area
// has no free point.
std::vector<Eigen::Matrix4d> scan_trajectory(const ScanArea& area, int frames, uint64_t seed);

// Camera-to-world pose at `eye` looking along yaw (about +z from +x) and pitch (up positive),
// turned by `roll` about the viewing direction.
Eigen::Matrix4d camera_pose(const Eigen::Vector3d& eye, double yaw, double pitch, double roll);

}  // namespace odam::synth

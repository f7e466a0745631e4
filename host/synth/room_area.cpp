#include "host/synth/room_area.h"

#include "host/synth/random.h"

namespace odam::synth {

ScanArea room_scan_area(const RoomLayout& room, uint64_t seed) {
  ScanArea a;
  a.lo = {0, 0};
  a.hi = room.extent.head<2>();
  const std::vector<Footprint> obstacles = floor_obstacles(room);
  const Eigen::Vector2f extent = room.extent.head<2>();
  a.free = [room, obstacles](const Eigen::Vector2f& p, float margin) {
    return camera_can_stand(room, obstacles, p, margin);
  };
  for (const auto& o : room.objects) a.targets.push_back(o.base + Eigen::Vector3f(0, 0, o.size.z() / 2));
  // Backdrops: points on the walls, to look past the objects now and then.
  Rng rng(seed);
  for (int i = 0; i < 16; ++i) {
    const float t = float(rng.uniform()), z = float(rng.uniform(0.5, 1.3));  // a little below the eye
    const int w = i % 4;
    const Eigen::Vector2f p = w == 0   ? Eigen::Vector2f(t * extent.x(), 0)
                              : w == 1 ? Eigen::Vector2f(extent.x(), t * extent.y())
                              : w == 2 ? Eigen::Vector2f(t * extent.x(), extent.y())
                                       : Eigen::Vector2f(0, t * extent.y());
    a.backdrops.push_back({p.x(), p.y(), z});
  }
  return a;
}

}  // namespace odam::synth

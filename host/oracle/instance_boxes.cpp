#include "host/oracle/instance_boxes.h"

#include <algorithm>
#include <map>

namespace odam::oracle {

std::vector<InstanceBox> instance_boxes(const io::InstanceImage& image) {
  struct Extent {
    uint32_t x1, y1, x2, y2;
    uint64_t pixels = 0;
  };
  std::map<uint16_t, Extent> extents;
  for (uint32_t v = 0; v < image.height; ++v) {
    const uint16_t* row = image.ids.data() + size_t(v) * image.width;
    for (uint32_t u = 0; u < image.width; ++u) {
      if (row[u] == 0) continue;
      Extent& e = extents.try_emplace(row[u], Extent{u, v, u, v}).first->second;
      e.x1 = std::min(e.x1, u), e.y1 = std::min(e.y1, v);
      e.x2 = std::max(e.x2, u), e.y2 = std::max(e.y2, v);
      ++e.pixels;
    }
  }
  std::vector<InstanceBox> out;
  for (const auto& [id, e] : extents)
    out.push_back({int(id), {double(e.x1), double(e.y1), double(e.x2) + 1, double(e.y2) + 1}, e.pixels});
  return out;
}

}  // namespace odam::oracle

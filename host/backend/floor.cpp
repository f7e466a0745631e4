#include "host/backend/floor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/classes.h"

namespace odam::backend {

bool stands_on_floor(uint32_t class_id) { return class_id > 0 && class_id < uint32_t(kNumClasses); }

double bottom_of(const MappedObject& o) { return o.fit.box.center[2] - o.fit.box.size[2] / 2; }

std::optional<double> estimate_floor(std::span<const MappedObject> map, size_t min_objects) {
  std::vector<double> bottoms;
  for (const MappedObject& o : map)
    if (stands_on_floor(o.class_id)) bottoms.push_back(bottom_of(o));
  if (bottoms.empty() || bottoms.size() < min_objects) return std::nullopt;
  const auto mid = bottoms.begin() + std::ptrdiff_t(bottoms.size() / 2);
  std::nth_element(bottoms.begin(), mid, bottoms.end());
  if (bottoms.size() % 2) return *mid;
  return (*mid + *std::max_element(bottoms.begin(), mid)) / 2;
}

bool near_floor(const MappedObject& o, double floor, double gate) {
  return stands_on_floor(o.class_id) && std::abs(bottom_of(o) - floor) <= gate;
}

bool keep_floor_refit(const FitResult& floored, double slack) {
  if (!floored.optimised) return false;
  const double rise = floored.box_cost - floored.start_box_cost;
  return rise <= slack * double(std::max(floored.usable_views, 1));
}

std::string_view name(FloorPrior f) { return f == FloorPrior::Estimate ? "estimate" : "none"; }

FloorPrior parse_floor_prior(std::string_view s) {
  if (s == "estimate") return FloorPrior::Estimate;
  if (s == "none") return FloorPrior::None;
  throw std::invalid_argument("--floor: '" + std::string(s) + "', expected estimate or none");
}

}  // namespace odam::backend

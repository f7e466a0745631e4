#include "runtime/hazard.h"

#include <algorithm>

namespace odam::rt {

namespace {
bool overlaps(const MemAccess& a, const MemAccess& b) {
  return a.resource == b.resource && a.begin < b.end && b.begin < a.end;
}
bool any_overlap(const std::vector<MemAccess>& set, const MemAccess& a) {
  return std::any_of(set.begin(), set.end(), [&](const MemAccess& s) { return overlaps(s, a); });
}
}  // namespace

bool HazardTracker::conflicts(std::span<const MemAccess> next) const {
  for (const auto& a : next) {
    if (any_overlap(writes_, a)) return true;            // RAW or WAW
    if (a.write && any_overlap(reads_, a)) return true;  // WAR
  }
  return false;
}

void HazardTracker::record(std::span<const MemAccess> accesses) {
  for (const auto& a : accesses) (a.write ? writes_ : reads_).push_back(a);
}

}  // namespace odam::rt

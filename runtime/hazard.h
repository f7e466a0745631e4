#pragma once
// Read/write hazard tracking for automatic barriers. A stream records which byte ranges of
// which buffers were read and written since its last barrier; a new dispatch that reads
// something written (RAW), writes something written (WAW) or writes something read (WAR)
// needs a barrier first. Op authors never place barriers themselves.
#include <cstdint>
#include <span>
#include <vector>

namespace odam::rt {

struct MemAccess {
  uint64_t resource;    // the VkBuffer handle
  uint64_t begin, end;  // byte range [begin, end)
  bool write;
};

class HazardTracker {
 public:
  bool conflicts(std::span<const MemAccess> next) const;
  void record(std::span<const MemAccess> accesses);
  void clear() { reads_.clear(), writes_.clear(); }

 private:
  std::vector<MemAccess> reads_, writes_;
};

}  // namespace odam::rt

#pragma once
// Timestamp queries, grown in chunks while a stream records. Raw ticks are masked by the
// queue's timestampValidBits and scaled by timestampPeriod.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "runtime/adapter.h"

namespace odam::rt {

class TimestampQueries {
 public:
  TimestampQueries(VkDevice device, const Capabilities& caps) : device_(device), caps_(caps) {}
  ~TimestampQueries();
  TimestampQueries(const TimestampQueries&) = delete;
  TimestampQueries& operator=(const TimestampQueries&) = delete;

  // Records a timestamp at `stage` and returns its index.
  uint32_t write(VkCommandBuffer cb, VkPipelineStageFlagBits stage);
  // Nanoseconds between two recorded timestamps after the submission completed.
  std::vector<uint64_t> read_all() const;
  double elapsed_ns(const std::vector<uint64_t>& ticks, uint32_t from, uint32_t to) const;

 private:
  static constexpr uint32_t kChunk = 512;
  VkDevice device_;
  const Capabilities& caps_;
  std::vector<VkQueryPool> pools_;
  uint32_t count_ = 0;
};

}  // namespace odam::rt

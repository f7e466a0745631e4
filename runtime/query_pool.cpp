#include "runtime/query_pool.h"

#include "runtime/error.h"

namespace odam::rt {

TimestampQueries::~TimestampQueries() {
  for (auto p : pools_) vkDestroyQueryPool(device_, p, nullptr);
}

uint32_t TimestampQueries::write(VkCommandBuffer cb, VkPipelineStageFlagBits stage) {
  if (count_ == pools_.size() * kChunk) {
    VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    ci.queryCount = kChunk;
    VkQueryPool p = VK_NULL_HANDLE;
    vk_check(vkCreateQueryPool(device_, &ci, nullptr, &p), "vkCreateQueryPool");
    pools_.push_back(p);
    vkCmdResetQueryPool(cb, p, 0, kChunk);  // recorded once; the reset repeats on every submission
  }
  const uint32_t i = count_++;
  vkCmdWriteTimestamp(cb, stage, pools_[i / kChunk], i % kChunk);
  return i;
}

std::vector<uint64_t> TimestampQueries::read_all() const {
  std::vector<uint64_t> ticks(count_);
  for (size_t p = 0; p < pools_.size(); ++p) {
    const uint32_t n = std::min(kChunk, count_ - static_cast<uint32_t>(p * kChunk));
    vk_check(vkGetQueryPoolResults(device_, pools_[p], 0, n, n * sizeof(uint64_t), ticks.data() + p * kChunk,
                                   sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
             "vkGetQueryPoolResults");
  }
  return ticks;
}

double TimestampQueries::elapsed_ns(const std::vector<uint64_t>& ticks, uint32_t from, uint32_t to) const {
  const uint64_t mask = caps_.timestamp_valid_bits >= 64 ? ~0ull : ((1ull << caps_.timestamp_valid_bits) - 1);
  const uint64_t d = ((ticks[to] & mask) - (ticks[from] & mask)) & mask;  // wraps correctly within the valid bits
  return static_cast<double>(d) * caps_.timestamp_period_ns;
}

}  // namespace odam::rt

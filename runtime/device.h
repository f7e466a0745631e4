#pragma once
// The logical device: one compute queue, the memory allocator, the pipeline registry, and
// one-shot submissions for uploads and downloads.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "runtime/adapter.h"
#include "runtime/memory.h"
#include "runtime/pipeline.h"

namespace odam::rt {

// Plain values: building options never reads the environment or throws; the Device does both.
struct DeviceOptions {
  std::string device;              // index or name substring; "" = $ODAM_DEVICE or policy
  std::optional<bool> validation;  // the Khronos validation layer; unset: $ODAM_VALIDATION
  bool fp16 = false;               // fp16 storage for kernels that offer it
  std::optional<Tier> tier;        // force a kernel tier; unset: $ODAM_TIER, else the device's choice
  bool force_staging = false;      // never map device memory; always stage
  // Run as if the device had only Vulkan's minimum compute limits (with_minimum_limits), to
  // test what the smallest device would run; unset: $ODAM_MIN_LIMITS.
  std::optional<bool> min_limits;
  VkDeviceSize block_bytes = VkDeviceSize(64) << 20;
  bool persistent_pipeline_cache = true;
};

class Device {
 public:
  explicit Device(const DeviceOptions& options = {});
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  const Capabilities& caps() const { return caps_; }
  Tier tier() const { return tier_; }
  bool fp16() const { return fp16_; }
  // Whether gemm/conv accept fp16 weights (DType::F16 B operands) beside fp32 activations.
  bool fp16_weights() const { return caps_.supports_fp16_weights(tier_); }
  // Fallbacks taken because the device lacks a requested feature, one line each.
  const std::vector<std::string>& notes() const { return notes_; }
  uint64_t validation_messages() const { return instance_->validation_messages(); }
  bool validation() const { return instance_->validation(); }

  VkDevice vk() const { return device_; }
  VkQueue queue() const { return queue_; }
  VkCommandPool command_pool() const { return pool_; }
  Allocator& memory() { return *allocator_; }
  Pipelines& pipelines() { return *pipelines_; }

  // Host <-> device copies of `bytes` at `offset` within a slice; direct when the slice is
  // mapped, otherwise through the staging buffer with a one-shot submission.
  void upload(const BufferSlice& dst, const void* src, size_t bytes, size_t offset = 0);
  void download(const BufferSlice& src, void* dst, size_t bytes, size_t offset = 0);

  void submit_and_wait(VkCommandBuffer cb);

 private:
  template <class F>
  void one_shot(F&& record);
  void release();  // everything made on the device, then the device

  std::unique_ptr<Instance> instance_;
  Capabilities caps_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  Tier tier_ = Tier::Portable;
  bool fp16_ = false;
  std::vector<std::string> notes_;
  std::unique_ptr<Allocator> allocator_;
  std::unique_ptr<Pipelines> pipelines_;
};

}  // namespace odam::rt

#include "runtime/device.h"

#include <cstring>

#include "runtime/error.h"

namespace odam::rt {

Device::Device(const DeviceOptions& options)
    : instance_(std::make_unique<Instance>(options.validation ? *options.validation : validation_requested_by_env())) {
  const auto& all = instance_->devices();
  const uint32_t pick = select_device(all, options.device);
  caps_ = all[pick];
  physical_ = instance_->physical_devices()[caps_.index];
  if (options.min_limits ? *options.min_limits : min_limits_requested_by_env()) {
    caps_ = with_minimum_limits(caps_);
    notes_.push_back("compute limits capped to the Vulkan minimums (128 invocations, 128 x 128 x 64, 16 KiB shared)");
  }

  const std::optional<Tier> forced = options.tier ? options.tier : tier_requested_by_env();
  tier_ = forced.value_or(caps_.preferred_tier());
  if (tier_ == Tier::CpuDriver && !caps_.supports_cpu_tier()) {
    notes_.push_back(
        "the cpu-driver kernel tier needs subgroup shuffle and r32f/rgba32f storage texel buffers; "
        "using the portable tier");
    tier_ = Tier::Portable;
  }
  fp16_ = options.fp16;
  if (fp16_ && !caps_.fp16_storage) {
    notes_.push_back("the device has no 16-bit storage buffers; using fp32 storage");
    fp16_ = false;
  }

  uint32_t nq = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> qf(nq);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &nq, qf.data());
  queue_family_ = UINT32_MAX;
  for (uint32_t i = 0; i < nq && queue_family_ == UINT32_MAX; ++i)
    if (qf[i].queueFlags & VK_QUEUE_COMPUTE_BIT) queue_family_ = i;
  if (queue_family_ == UINT32_MAX) throw Error("Vulkan device '" + caps_.name + "' has no compute queue");

  const float prio = 1.0f;
  VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qi.queueFamilyIndex = queue_family_;
  qi.queueCount = 1;
  qi.pQueuePriorities = &prio;

  VkPhysicalDevice16BitStorageFeatures s16{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES};
  s16.storageBuffer16BitAccess = caps_.fp16_storage;  // fp16 storage or fp16 weights may use it
  VkPhysicalDeviceFeatures2 feats{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  feats.pNext = &s16;

  VkDeviceCreateInfo ci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  ci.pNext = &feats;
  ci.queueCreateInfoCount = 1;
  ci.pQueueCreateInfos = &qi;
  vk_check(vkCreateDevice(physical_, &ci, nullptr, &device_), "vkCreateDevice");
  try {
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = queue_family_;
    vk_check(vkCreateCommandPool(device_, &pi, nullptr, &pool_), "vkCreateCommandPool");
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    vk_check(vkCreateFence(device_, &fi, nullptr, &fence_), "vkCreateFence");

    allocator_ = std::make_unique<Allocator>(physical_, device_, caps_, options.block_bytes, !options.force_staging);
    pipelines_ = std::make_unique<Pipelines>(
        device_, caps_,
        options.persistent_pipeline_cache ? PipelineCache::default_path(caps_) : std::filesystem::path{});
  } catch (...) {
    release();  // a constructor that throws gets no destructor: the VkDevice would outlive the instance
    throw;
  }
}

Device::~Device() { release(); }

void Device::release() {
  if (device_) vkDeviceWaitIdle(device_);
  pipelines_.reset();
  allocator_.reset();
  if (fence_) vkDestroyFence(device_, fence_, nullptr);
  if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
  if (device_) vkDestroyDevice(device_, nullptr);
  fence_ = VK_NULL_HANDLE, pool_ = VK_NULL_HANDLE, device_ = VK_NULL_HANDLE;
}

void Device::submit_and_wait(VkCommandBuffer cb) {
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cb;
  vk_check(vkResetFences(device_, 1, &fence_), "vkResetFences");
  vk_check(vkQueueSubmit(queue_, 1, &si, fence_), "vkQueueSubmit");
  vk_check(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

template <class F>
void Device::one_shot(F&& record) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  vk_check(vkAllocateCommandBuffers(device_, &ai, &cb), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  try {
    vk_check(vkBeginCommandBuffer(cb, &bi), "vkBeginCommandBuffer");
    record(cb);
    vk_check(vkEndCommandBuffer(cb), "vkEndCommandBuffer");
    submit_and_wait(cb);
  } catch (...) {
    vkFreeCommandBuffers(device_, pool_, 1, &cb);
    throw;
  }
  vkFreeCommandBuffers(device_, pool_, 1, &cb);
}

static void check_range(const BufferSlice& s, size_t bytes, size_t offset, const char* what) {
  if (offset + bytes > s.size)
    throw Error(std::string(what) + " of " + std::to_string(bytes) + " bytes at offset " + std::to_string(offset) +
                " overruns a " + std::to_string(s.size) + "-byte buffer");
}

void Device::upload(const BufferSlice& dst, const void* src, size_t bytes, size_t offset) {
  check_range(dst, bytes, offset, "upload");
  if (bytes == 0) return;
  if (dst.mapped) {
    std::memcpy(dst.mapped + dst.offset + offset, src, bytes);
    return;
  }
  BufferSlice st = allocator_->staging(bytes);
  std::memcpy(st.mapped, src, bytes);
  one_shot([&](VkCommandBuffer cb) {
    VkBufferCopy c{0, dst.offset + offset, bytes};
    vkCmdCopyBuffer(cb, st.buffer, dst.buffer, 1, &c);
  });
}

void Device::download(const BufferSlice& src, void* dst, size_t bytes, size_t offset) {
  check_range(src, bytes, offset, "download");
  if (bytes == 0) return;
  if (src.mapped) {
    std::memcpy(dst, src.mapped + src.offset + offset, bytes);
    return;
  }
  BufferSlice st = allocator_->staging(bytes);
  one_shot([&](VkCommandBuffer cb) {
    VkBufferCopy c{src.offset + offset, 0, bytes};
    vkCmdCopyBuffer(cb, src.buffer, st.buffer, 1, &c);
    VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    mb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &mb, 0, nullptr, 0,
                         nullptr);
  });
  std::memcpy(dst, st.mapped, bytes);
}

}  // namespace odam::rt

#pragma once
// Device memory: a few large blocks, each one VkDeviceMemory bound to one VkBuffer, carved into
// aligned slices with a first-fit free list. Tensors never get their own vkAllocateMemory.
//
// A block may be larger than maxStorageBufferRange (128 MiB on lavapipe); that limit applies to
// each descriptor binding, and every binding is one slice, checked in Stream::dispatch.
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include <vulkan/vulkan.h>

#include "runtime/adapter.h"

namespace odam::rt {

struct BufferSlice {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  std::byte* mapped = nullptr;  // host address of offset 0 when the block is mapped
  uint32_t block = UINT32_MAX;
  explicit operator bool() const { return buffer != VK_NULL_HANDLE; }
};

class Allocator {
 public:
  // map_host_visible: on unified-memory devices (lavapipe, most phones) map device-local
  // memory and write it directly; otherwise every transfer goes through staging.
  Allocator(VkPhysicalDevice pd, VkDevice device, const Capabilities& caps, VkDeviceSize block_bytes,
            bool map_host_visible);
  ~Allocator();
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;

  BufferSlice allocate(VkDeviceSize bytes);
  void release(const BufferSlice& s);

  VkDeviceSize alignment() const { return alignment_; }
  size_t block_count() const { return blocks_.size(); }
  uint32_t vk_allocations() const { return vk_allocations_; }
  VkDeviceSize bytes_in_use() const { return in_use_; }

  // A host-visible buffer for staging transfers, grown on demand and kept.
  BufferSlice staging(VkDeviceSize bytes);

 private:
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    std::byte* mapped = nullptr;
    std::map<VkDeviceSize, VkDeviceSize> free;  // offset -> length, coalesced
  };
  Block make_block(VkDeviceSize bytes, VkMemoryPropertyFlags want, VkMemoryPropertyFlags avoid, bool map);
  void destroy_block(Block& b);
  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags want, VkMemoryPropertyFlags avoid) const;

  VkDevice device_;
  VkPhysicalDeviceMemoryProperties mem_props_{};
  VkDeviceSize block_bytes_;
  VkDeviceSize alignment_;
  bool map_host_visible_;
  std::vector<Block> blocks_;
  Block staging_;
  uint32_t vk_allocations_ = 0;
  VkDeviceSize in_use_ = 0;
};

}  // namespace odam::rt

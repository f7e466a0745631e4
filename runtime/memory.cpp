#include "runtime/memory.h"

#include <algorithm>

#include "runtime/error.h"

namespace odam::rt {

namespace {
constexpr VkBufferUsageFlags kUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT |
                                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
VkDeviceSize align_up(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }
}  // namespace

Allocator::Allocator(VkPhysicalDevice pd, VkDevice device, const Capabilities& caps, VkDeviceSize block_bytes,
                     bool map_host_visible)
    : device_(device), block_bytes_(block_bytes), map_host_visible_(map_host_visible) {
  vkGetPhysicalDeviceMemoryProperties(pd, &mem_props_);
  // Slices double as storage-buffer and texel-buffer bindings, and hold vec4s.
  alignment_ = std::max<VkDeviceSize>({caps.storage_offset_alignment, caps.texel_offset_alignment, 64});
}

Allocator::~Allocator() {
  for (auto& b : blocks_) destroy_block(b);
  destroy_block(staging_);
}

uint32_t Allocator::memory_type(uint32_t type_bits, VkMemoryPropertyFlags want, VkMemoryPropertyFlags avoid) const {
  for (uint32_t i = 0; i < mem_props_.memoryTypeCount; ++i) {
    const auto f = mem_props_.memoryTypes[i].propertyFlags;
    if ((type_bits & (1u << i)) && (f & want) == want && !(f & avoid)) return i;
  }
  return UINT32_MAX;
}

Allocator::Block Allocator::make_block(VkDeviceSize bytes, VkMemoryPropertyFlags want, VkMemoryPropertyFlags avoid,
                                       bool map) {
  Block b;
  b.size = bytes;
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = bytes;
  bi.usage = kUsage;
  bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  vk_check(vkCreateBuffer(device_, &bi, nullptr, &b.buffer), "vkCreateBuffer (memory block)");

  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(device_, b.buffer, &req);
  uint32_t type = memory_type(req.memoryTypeBits, want, avoid);
  if (type == UINT32_MAX) type = memory_type(req.memoryTypeBits, want, 0);
  if (type == UINT32_MAX) {
    vkDestroyBuffer(device_, b.buffer, nullptr);
    throw Error("no Vulkan memory type with the required properties for a " + std::to_string(bytes >> 20) +
                " MiB block");
  }
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  VkResult r = vkAllocateMemory(device_, &ai, nullptr, &b.memory);
  if (r != VK_SUCCESS) {
    vkDestroyBuffer(device_, b.buffer, nullptr);
    vk_check(r, "vkAllocateMemory (memory block)");
  }
  ++vk_allocations_;
  vk_check(vkBindBufferMemory(device_, b.buffer, b.memory, 0), "vkBindBufferMemory");
  const auto flags = mem_props_.memoryTypes[type].propertyFlags;
  if (map && (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) && (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)) {
    void* p = nullptr;
    vk_check(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory");
    b.mapped = static_cast<std::byte*>(p);
  }
  b.free[0] = bytes;
  return b;
}

void Allocator::destroy_block(Block& b) {
  if (b.buffer) vkDestroyBuffer(device_, b.buffer, nullptr);
  if (b.memory) vkFreeMemory(device_, b.memory, nullptr);
  b = Block{};
}

BufferSlice Allocator::allocate(VkDeviceSize bytes) {
  const VkDeviceSize need = align_up(std::max<VkDeviceSize>(bytes, 1), alignment_);
  auto carve = [&](uint32_t bi) -> BufferSlice {
    Block& b = blocks_[bi];
    for (auto it = b.free.begin(); it != b.free.end(); ++it) {
      if (it->second < need) continue;
      const VkDeviceSize off = it->first, len = it->second;
      b.free.erase(it);
      if (len > need) b.free[off + need] = len - need;
      in_use_ += need;
      return BufferSlice{b.buffer, off, bytes, b.mapped, bi};
    }
    return {};
  };
  for (uint32_t i = 0; i < blocks_.size(); ++i)
    if (auto s = carve(i)) return s;
  const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  blocks_.push_back(make_block(std::max(block_bytes_, need), want, 0, map_host_visible_));
  return carve(static_cast<uint32_t>(blocks_.size() - 1));
}

void Allocator::release(const BufferSlice& s) {
  if (!s || s.block >= blocks_.size()) return;
  Block& b = blocks_[s.block];
  const VkDeviceSize len = align_up(std::max<VkDeviceSize>(s.size, 1), alignment_);
  in_use_ -= len;
  auto [it, ok] = b.free.emplace(s.offset, len);
  if (!ok) throw Error("memory slice released twice");
  auto next = std::next(it);
  if (next != b.free.end() && it->first + it->second == next->first) {
    it->second += next->second;
    b.free.erase(next);
  }
  if (it != b.free.begin()) {
    auto prev = std::prev(it);
    if (prev->first + prev->second == it->first) {
      prev->second += it->second;
      b.free.erase(it);
    }
  }
}

BufferSlice Allocator::staging(VkDeviceSize bytes) {
  if (staging_.size < bytes) {
    destroy_block(staging_);
    staging_ = make_block(std::max<VkDeviceSize>(align_up(bytes, 1 << 20), 4 << 20),
                          VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, 0, true);
    if (!staging_.mapped) throw Error("the staging buffer could not be mapped");
  }
  return BufferSlice{staging_.buffer, 0, bytes, staging_.mapped, UINT32_MAX};
}

}  // namespace odam::rt

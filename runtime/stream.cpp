#include "runtime/stream.h"

#include <chrono>

#include "runtime/error.h"

namespace odam::rt {

namespace {
constexpr uint32_t kSetsPerPool = 128;
constexpr uint32_t kMaxBindings = 8;
}  // namespace

Stream::Stream(Device& device, StreamOptions options)
    : device_(device),
      options_(options),
      profile_(options.profile && device.caps().timestamps),
      queries_(device.vk(), device.caps()) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = device_.command_pool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  vk_check(vkAllocateCommandBuffers(device_.vk(), &ai, &cb_), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  vk_check(vkBeginCommandBuffer(cb_, &bi), "vkBeginCommandBuffer");
  // Work of an earlier submission (or an upload copy) must be visible to this one.
  barrier(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
          VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

Stream::~Stream() {
  VkDevice d = device_.vk();
  vkDeviceWaitIdle(d);
  for (auto v : views_) vkDestroyBufferView(d, v, nullptr);
  for (auto p : pools_) vkDestroyDescriptorPool(d, p, nullptr);
  vkFreeCommandBuffers(d, device_.command_pool(), 1, &cb_);
}

void Stream::barrier(VkPipelineStageFlags src, VkAccessFlags src_access, VkPipelineStageFlags dst,
                     VkAccessFlags dst_access) {
  VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  mb.srcAccessMask = src_access;
  mb.dstAccessMask = dst_access;
  vkCmdPipelineBarrier(cb_, src, dst, 0, 1, &mb, 0, nullptr, 0, nullptr);
}

VkDescriptorSet Stream::allocate_set(const Kernel& k) {
  if (pools_.empty() || sets_in_pool_ == kSetsPerPool) {
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSetsPerPool * kMaxBindings},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, kSetsPerPool * kMaxBindings}};
    VkDescriptorPoolCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    ci.maxSets = kSetsPerPool;
    ci.poolSizeCount = 2;
    ci.pPoolSizes = sizes;
    VkDescriptorPool p = VK_NULL_HANDLE;
    vk_check(vkCreateDescriptorPool(device_.vk(), &ci, nullptr, &p), "vkCreateDescriptorPool");
    pools_.push_back(p);
    sets_in_pool_ = 0;
  }
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pools_.back();
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &k.set_layout;
  VkDescriptorSet s = VK_NULL_HANDLE;
  vk_check(vkAllocateDescriptorSets(device_.vk(), &ai, &s), "vkAllocateDescriptorSets");
  ++sets_in_pool_;
  return s;
}

VkBufferView Stream::texel_view(const Arg& a, VkDeviceSize offset, VkDeviceSize range, VkFormat format) {
  VkBufferViewCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  ci.buffer = a.slice.buffer;
  ci.format = format;
  ci.offset = offset;
  ci.range = range;
  VkBufferView v = VK_NULL_HANDLE;
  vk_check(vkCreateBufferView(device_.vk(), &ci, nullptr, &v), "vkCreateBufferView");
  views_.push_back(v);
  return v;
}

void Stream::dispatch(const Kernel& k, std::span<const Arg> args, std::span<const std::byte> push,
                      std::array<uint32_t, 3> groups, std::string name) {
  if (!recording_) throw Error("stream: dispatch '" + name + "' after the stream was run; record a new stream");
  if (args.size() != k.bindings.size() || args.size() > kMaxBindings)
    throw Error("kernel " + k.shader + " (" + name + "): " + std::to_string(args.size()) + " arguments, expected " +
                std::to_string(k.bindings.size()));
  if (push.size() != k.push_bytes)
    throw Error("kernel " + k.shader + " (" + name + "): " + std::to_string(push.size()) +
                " bytes of push constants, expected " + std::to_string(k.push_bytes));
  if (groups[0] == 0 || groups[1] == 0 || groups[2] == 0) return;  // empty problem
  const auto& caps = device_.caps();
  for (int i = 0; i < 3; ++i)
    if (groups[i] > caps.max_workgroup_count[i])
      throw Error("kernel " + k.shader + " (" + name + "): " + std::to_string(groups[i]) + " workgroups in dimension " +
                  std::to_string(i) + " exceed the device limit " + std::to_string(caps.max_workgroup_count[i]));

  VkDescriptorSet set = allocate_set(k);
  std::vector<VkDescriptorBufferInfo> infos(args.size());
  std::vector<VkBufferView> views(args.size());
  std::vector<VkWriteDescriptorSet> writes(args.size());
  std::vector<MemAccess> accesses(args.size());
  for (size_t i = 0; i < args.size(); ++i) {
    const Arg& a = args[i];
    const VkDeviceSize offset = a.slice.offset + a.offset;
    const VkDeviceSize range = a.size ? a.size : a.slice.size - a.offset;
    const std::string where = "kernel " + k.shader + " (" + name + ") binding " + std::to_string(i);
    if (a.offset + range > a.slice.size) throw Error(where + ": sub-range runs past its buffer");
    if (range == 0) throw Error(where + ": empty binding");
    VkWriteDescriptorSet& w = writes[i];
    w = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = static_cast<uint32_t>(i);
    w.descriptorCount = 1;
    if (k.bindings[i] == BindingKind::Storage) {
      if (range > caps.max_storage_buffer_range)
        throw Error(where + ": " + std::to_string(range) + " bytes exceed maxStorageBufferRange " +
                    std::to_string(caps.max_storage_buffer_range) + "; split the tensor");
      if (offset % caps.storage_offset_alignment) throw Error(where + ": offset not aligned for a storage buffer");
      infos[i] = {a.slice.buffer, offset, range};
      w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      w.pBufferInfo = &infos[i];
    } else {
      VkFormat format = VK_FORMAT_R32_SFLOAT;
      VkDeviceSize texel = 4;
      switch (k.bindings[i]) {
        case BindingKind::TexelRGBA32F: format = VK_FORMAT_R32G32B32A32_SFLOAT, texel = 16; break;
        case BindingKind::TexelRGBA16F: format = VK_FORMAT_R16G16B16A16_SFLOAT, texel = 8; break;
        case BindingKind::TexelR16F: format = VK_FORMAT_R16_SFLOAT, texel = 2; break;
        default: break;
      }
      // A view that reaches the end of its slice may cover the slice's alignment padding, so a
      // tensor of any length can be read as vec4s.
      const bool to_end = a.offset + range == a.slice.size;
      const VkDeviceSize elements = to_end ? (range + texel - 1) / texel : range / texel;
      if (elements == 0) throw Error(where + ": smaller than one texel");
      if (elements > caps.max_texel_buffer_elements)
        throw Error(where + ": " + std::to_string(elements) + " texels exceed maxTexelBufferElements " +
                    std::to_string(caps.max_texel_buffer_elements));
      if (offset % caps.texel_offset_alignment) throw Error(where + ": offset not aligned for a texel buffer");
      views[i] = texel_view(a, offset, elements * texel, format);
      w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
      w.pTexelBufferView = &views[i];
    }
    accesses[i] = {reinterpret_cast<uint64_t>(a.slice.buffer), offset, offset + range, a.access != Access::Read};
  }
  vkUpdateDescriptorSets(device_.vk(), static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);

  // Reads of a ReadWrite binding are hazards too: record it as both.
  std::vector<MemAccess> all = accesses;
  for (size_t i = 0; i < args.size(); ++i)
    if (args[i].access == Access::ReadWrite)
      all.push_back({accesses[i].resource, accesses[i].begin, accesses[i].end, false});
  if (hazards_.conflicts(all)) {
    barrier(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT,
            VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
    ++barriers_;
    hazards_.clear();
  }
  hazards_.record(all);

  std::array<uint32_t, 2> q{};
  if (profile_) q[0] = queries_.write(cb_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
  vkCmdBindPipeline(cb_, VK_PIPELINE_BIND_POINT_COMPUTE, k.pipeline);
  vkCmdBindDescriptorSets(cb_, VK_PIPELINE_BIND_POINT_COMPUTE, k.layout, 0, 1, &set, 0, nullptr);
  if (!push.empty())
    vkCmdPushConstants(cb_, k.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, static_cast<uint32_t>(push.size()), push.data());
  vkCmdDispatch(cb_, groups[0], groups[1], groups[2]);
  if (profile_) q[1] = queries_.write(cb_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  names_.push_back(std::move(name));
  query_pairs_.push_back(q);
}

void Stream::run() {
  if (recording_) {
    barrier(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
            VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
            VK_ACCESS_HOST_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT);
    vk_check(vkEndCommandBuffer(cb_), "vkEndCommandBuffer");
    recording_ = false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  device_.submit_and_wait(cb_);
  wall_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  timings_.clear();
  gpu_ms_ = 0;
  if (!profile_) return;
  const auto ticks = queries_.read_all();
  for (size_t i = 0; i < names_.size(); ++i) {
    const double ms = queries_.elapsed_ns(ticks, query_pairs_[i][0], query_pairs_[i][1]) * 1e-6;
    timings_.push_back({names_[i], ms});
    gpu_ms_ += ms;
  }
}

}  // namespace odam::rt

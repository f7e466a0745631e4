#pragma once
// A command stream: a whole network recorded once into one command buffer and submitted as
// many times as needed (frame after frame). Each dispatch declares what it reads and writes;
// the stream inserts the barriers those hazards need, allocates descriptor sets and texel
// views, and, when profiling, brackets every dispatch with timestamps named after the layer.
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "runtime/device.h"
#include "runtime/hazard.h"
#include "runtime/pipeline.h"
#include "runtime/query_pool.h"
#include "runtime/tensor.h"

namespace odam::rt {

// How shapes reach the kernels: baked in as specialization constants (static networks, one
// pipeline per shape) or passed as push constants (one pipeline for every shape).
enum class ShapeMode { Specialize, Push };

struct StreamOptions {
  bool profile = false;
  ShapeMode shapes = ShapeMode::Specialize;
};

enum class Access : uint8_t { Read, Write, ReadWrite };

// One binding of a dispatch: a tensor (or any slice), optionally a byte sub-range of it.
struct Arg {
  BufferSlice slice;
  Access access = Access::Read;
  VkDeviceSize offset = 0;  // bytes into the slice
  VkDeviceSize size = 0;    // 0 = to the end of the slice

  Arg(const Tensor& t, Access a) : slice(t.slice()), access(a) {}
  Arg(const BufferSlice& s, Access a, VkDeviceSize off = 0, VkDeviceSize sz = 0)
      : slice(s), access(a), offset(off), size(sz) {}
};

struct DispatchTiming {
  std::string name;
  double gpu_ms = 0;
};

class Stream {
 public:
  explicit Stream(Device& device, StreamOptions options = {});
  ~Stream();
  Stream(const Stream&) = delete;
  Stream& operator=(const Stream&) = delete;

  Device& device() const { return device_; }
  ShapeMode shape_mode() const { return options_.shapes; }
  bool profiling() const { return profile_; }

  void dispatch(const Kernel& k, std::span<const Arg> args, std::span<const std::byte> push,
                std::array<uint32_t, 3> groups, std::string name);
  template <class Push>
  void dispatch(const Kernel& k, std::initializer_list<Arg> args, const Push& push, std::array<uint32_t, 3> groups,
                std::string name) {
    dispatch(k, std::span<const Arg>(args.begin(), args.size()), std::as_bytes(std::span<const Push>(&push, 1)), groups,
             std::move(name));
  }

  // Ends recording on the first call, then submits and waits.
  void run();

  size_t dispatch_count() const { return names_.size(); }
  size_t barrier_count() const { return barriers_; }
  // Per-dispatch GPU time of the last run (empty unless profiling and timestamps exist).
  const std::vector<DispatchTiming>& timings() const { return timings_; }
  double gpu_ms() const { return gpu_ms_; }    // sum over dispatches of the last run
  double wall_ms() const { return wall_ms_; }  // submit to fence, host clock

 private:
  VkDescriptorSet allocate_set(const Kernel& k);
  VkBufferView texel_view(const Arg& a, VkDeviceSize offset, VkDeviceSize range, VkFormat format);
  void barrier(VkPipelineStageFlags src, VkAccessFlags src_access, VkPipelineStageFlags dst, VkAccessFlags dst_access);

  Device& device_;
  StreamOptions options_;
  bool profile_;
  VkCommandBuffer cb_ = VK_NULL_HANDLE;
  bool recording_ = true;
  HazardTracker hazards_;
  size_t barriers_ = 0;
  std::vector<VkDescriptorPool> pools_;
  uint32_t sets_in_pool_ = 0;
  std::vector<VkBufferView> views_;
  TimestampQueries queries_;
  std::vector<std::string> names_;
  std::vector<std::array<uint32_t, 2>> query_pairs_;
  std::vector<DispatchTiming> timings_;
  double gpu_ms_ = 0, wall_ms_ = 0;
};

}  // namespace odam::rt

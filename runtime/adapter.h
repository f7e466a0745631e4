#pragma once
// Vulkan instance, physical-device probing and the device-selection policy.
//
// Capabilities is the one place that decides which kernel variants run: the tier (portable GPU
// kernels, or kernels written for CPU Vulkan drivers such as lavapipe) and fp16 storage.
#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

namespace odam::rt {

enum class Tier {
  Portable,   // SSBO kernels with shared-memory tiling: discrete, integrated and mobile GPUs
  CpuDriver,  // texel-buffer loads and subgroup-shuffle register blocking: lavapipe/llvmpipe
};
const char* tier_name(Tier t);

// llvmpipe (lavapipe) compiles shaders for 256-bit vectors, 8-lane subgroups, unless this variable
// asks for more. On a CPU with AVX-512, every Instance asks for 512 bits (16-lane subgroups),
// which the cpu tier's gemm turns into 16-row tiles: 1.3x at the detector's sizes (docs/kernels.md,
// "Vector width"). A value the user set wins. llvmpipe reads it once per process, when the
// driver loads, so it must be set before the first vkCreateInstance.
inline constexpr const char* kCpuVectorWidthVar = "LP_NATIVE_VECTOR_WIDTH";

struct Capabilities {
  uint32_t index = 0;
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  std::string driver_name;
  std::string driver_info;
  uint32_t api_version = 0;
  uint32_t vendor_id = 0, device_id = 0, driver_version = 0;
  std::array<uint8_t, VK_UUID_SIZE> pipeline_cache_uuid{};

  uint32_t subgroup_size = 1;
  bool subgroup_shuffle = false;     // in compute shaders
  bool subgroup_arithmetic = false;  // in compute shaders
  uint32_t shared_memory_bytes = 0;
  uint32_t max_workgroup_invocations = 0;
  std::array<uint32_t, 3> max_workgroup_size{};
  std::array<uint32_t, 3> max_workgroup_count{};

  bool fp16_storage = false, fp16_arithmetic = false;
  bool int8_storage = false, int8_arithmetic = false;

  uint64_t max_storage_buffer_range = 0;
  uint32_t max_texel_buffer_elements = 0;
  VkDeviceSize storage_offset_alignment = 1;
  VkDeviceSize texel_offset_alignment = 1;
  bool texel_rgba32f = false, texel_r32f = false;  // storage texel buffer formats
  bool texel_rgba16f = false, texel_r16f = false;

  bool timestamps = false;
  uint32_t timestamp_valid_bits = 0;
  float timestamp_period_ns = 1.0f;

  bool is_cpu() const { return type == VK_PHYSICAL_DEVICE_TYPE_CPU; }
  bool supports_cpu_tier() const { return subgroup_shuffle && texel_rgba32f && texel_r32f; }
  // fp16 weights beside fp32 activations (gemm/conv B operands), for a given tier.
  bool supports_fp16_weights(Tier t) const { return t == Tier::CpuDriver ? texel_rgba16f && texel_r16f : fp16_storage; }
  // The tier a device gets unless the user forces one.
  Tier preferred_tier() const { return is_cpu() && supports_cpu_tier() ? Tier::CpuDriver : Tier::Portable; }
};

const char* device_type_name(VkPhysicalDeviceType t);
std::string version_string(uint32_t api_version);

// Owns VkInstance and, when asked, the Khronos validation layer with a messenger that prints
// and counts every warning and error.
class Instance {
 public:
  explicit Instance(bool validation);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance vk() const { return instance_; }
  bool validation() const { return messenger_ != VK_NULL_HANDLE; }
  uint64_t validation_messages() const { return messages_.load(); }
  const std::vector<VkPhysicalDevice>& physical_devices() const { return physical_; }
  const std::vector<Capabilities>& devices() const { return caps_; }

 private:
  void finish_setup(bool validation, const VkDebugUtilsMessengerCreateInfoEXT& dbg);
  void release();
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT*, void* self);
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::atomic<uint64_t> messages_{0};
  std::vector<VkPhysicalDevice> physical_;
  std::vector<Capabilities> caps_;
};

Capabilities probe_capabilities(VkPhysicalDevice pd, uint32_t index);

// The compute limits every Vulkan device has: maxComputeWorkGroupInvocations 128,
// maxComputeWorkGroupSize 128 x 128 x 64, maxComputeWorkGroupCount 65535 each and
// maxComputeSharedMemorySize 16384 bytes.
inline constexpr uint32_t kMinWorkgroupInvocations = 128;
inline constexpr std::array<uint32_t, 3> kMinWorkgroupSize{128, 128, 64};
inline constexpr uint32_t kMinWorkgroupCount = 65535;
inline constexpr uint32_t kMinSharedMemoryBytes = 16384;
// `c` with those limits lowered to the minimums (never raised), to emulate the smallest device.
Capabilities with_minimum_limits(Capabilities c);

// Validation messages reported by every Instance of this process so far.
uint64_t validation_messages_in_process();

// Picks a device: `request` (or $ODAM_DEVICE when request is empty) is an index or a
// case-insensitive substring of the name; otherwise discrete > integrated > virtual > CPU.
// Throws Error listing what was found when nothing matches.
uint32_t select_device(const std::vector<Capabilities>& devices, std::string_view request);

// $ODAM_TIER: "portable" or "cpu-driver" forces that kernel tier; unset or empty leaves the
// choice to the device. Throws Error on any other value.
std::optional<Tier> tier_requested_by_env();

// True if $ODAM_VALIDATION is set to something other than 0/empty.
bool validation_requested_by_env();

// True if $ODAM_MIN_LIMITS is set to something other than 0/empty: devices then run with
// with_minimum_limits (DeviceOptions::min_limits).
bool min_limits_requested_by_env();

}  // namespace odam::rt

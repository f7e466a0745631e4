#pragma once
// Compute pipelines built from embedded SPIR-V with explicit specialization constants.
//
// Constant ids 0..2 are the workgroup size (local_size_{x,y,z}_id); ids 3.. are the kernel's
// own constants, in the order given. Every constant is always passed explicitly: leaving a
// shader's default in place gave wrong results with tiled kernels on lavapipe.
#include <array>
#include <bit>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "runtime/pipeline_cache.h"

namespace odam::rt {

enum class BindingKind : uint8_t {
  Storage,       // storage buffer (std430)
  TexelRGBA32F,  // storage texel buffer viewed as rgba32f (imageBuffer, 4 floats a texel)
  TexelR32F,     // storage texel buffer viewed as r32f
  TexelRGBA16F,  // storage texel buffer of halves viewed as rgba16f (read as fp32 vec4)
  TexelR16F,     // storage texel buffer of halves viewed as r16f
};

struct KernelSpec {
  std::string shader;                 // embedded variant name
  std::vector<BindingKind> bindings;  // binding i of set 0
  uint32_t push_bytes = 0;
  std::array<uint32_t, 3> local{1, 1, 1};
  std::vector<uint32_t> constants;  // ids 3, 4, ...
};

inline uint32_t spec_float(float f) { return std::bit_cast<uint32_t>(f); }

struct Kernel {
  std::string shader;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  std::vector<BindingKind> bindings;
  uint32_t push_bytes = 0;
  std::array<uint32_t, 3> local{};
};

class Pipelines {
 public:
  Pipelines(VkDevice device, const Capabilities& caps, std::filesystem::path cache_file);
  ~Pipelines();
  Pipelines(const Pipelines&) = delete;
  Pipelines& operator=(const Pipelines&) = delete;

  // Builds (once) and returns the pipeline for this exact spec.
  const Kernel& get(const KernelSpec& spec);
  size_t size() const { return kernels_.size(); }
  PipelineCache& cache() { return cache_; }

 private:
  VkShaderModule module(const std::string& shader);
  VkDescriptorSetLayout set_layout(const std::vector<BindingKind>& bindings);

  VkDevice device_;
  const Capabilities& caps_;
  PipelineCache cache_;
  std::map<std::string, VkShaderModule> modules_;
  std::map<std::vector<BindingKind>, VkDescriptorSetLayout> set_layouts_;
  std::map<std::string, std::unique_ptr<Kernel>> kernels_;
};

}  // namespace odam::rt

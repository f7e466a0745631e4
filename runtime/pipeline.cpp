#include "runtime/pipeline.h"

#include "runtime/error.h"
#include "runtime/shaders.h"

namespace odam::rt {

namespace {
std::string key_of(const KernelSpec& s) {
  std::string k = s.shader + "|";
  for (auto b : s.bindings) k += static_cast<char>('0' + static_cast<int>(b));
  k += "|" + std::to_string(s.push_bytes);
  for (auto v : s.local) k += "," + std::to_string(v);
  k += "|";
  for (auto v : s.constants) k += std::to_string(v) + ",";
  return k;
}
}  // namespace

Pipelines::Pipelines(VkDevice device, const Capabilities& caps, std::filesystem::path cache_file)
    : device_(device), caps_(caps), cache_(device, caps, std::move(cache_file)) {}

Pipelines::~Pipelines() {
  for (auto& [_, k] : kernels_) {
    vkDestroyPipeline(device_, k->pipeline, nullptr);
    vkDestroyPipelineLayout(device_, k->layout, nullptr);
  }
  for (auto& [_, l] : set_layouts_) vkDestroyDescriptorSetLayout(device_, l, nullptr);
  for (auto& [_, m] : modules_) vkDestroyShaderModule(device_, m, nullptr);
}

VkShaderModule Pipelines::module(const std::string& shader) {
  if (auto it = modules_.find(shader); it != modules_.end()) return it->second;
  const EmbeddedShader& s = find_shader(shader);
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = s.word_count * sizeof(uint32_t);
  ci.pCode = s.words;
  VkShaderModule m = VK_NULL_HANDLE;
  vk_check(vkCreateShaderModule(device_, &ci, nullptr, &m), "vkCreateShaderModule");
  modules_[shader] = m;
  return m;
}

VkDescriptorSetLayout Pipelines::set_layout(const std::vector<BindingKind>& bindings) {
  if (auto it = set_layouts_.find(bindings); it != set_layouts_.end()) return it->second;
  std::vector<VkDescriptorSetLayoutBinding> b(bindings.size());
  for (uint32_t i = 0; i < bindings.size(); ++i) {
    b[i].binding = i;
    b[i].descriptorType = bindings[i] == BindingKind::Storage ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER
                                                              : VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    b[i].descriptorCount = 1;
    b[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  }
  VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = static_cast<uint32_t>(b.size());
  ci.pBindings = b.data();
  VkDescriptorSetLayout l = VK_NULL_HANDLE;
  vk_check(vkCreateDescriptorSetLayout(device_, &ci, nullptr, &l), "vkCreateDescriptorSetLayout");
  set_layouts_[bindings] = l;
  return l;
}

const Kernel& Pipelines::get(const KernelSpec& spec) {
  const std::string key = key_of(spec);
  if (auto it = kernels_.find(key); it != kernels_.end()) return *it->second;

  const uint32_t invocations = spec.local[0] * spec.local[1] * spec.local[2];
  if (invocations == 0 || invocations > caps_.max_workgroup_invocations ||
      spec.local[0] > caps_.max_workgroup_size[0] || spec.local[1] > caps_.max_workgroup_size[1] ||
      spec.local[2] > caps_.max_workgroup_size[2])
    throw Error("kernel " + spec.shader + ": workgroup " + std::to_string(spec.local[0]) + "x" +
                std::to_string(spec.local[1]) + "x" + std::to_string(spec.local[2]) + " exceeds the device limit of " +
                std::to_string(caps_.max_workgroup_invocations) + " invocations");

  const VkShaderModule shader_module = module(spec.shader);  // first: it throws for an unknown shader
  auto k = std::make_unique<Kernel>();
  k->shader = spec.shader;
  k->bindings = spec.bindings;
  k->push_bytes = spec.push_bytes;
  k->local = spec.local;
  k->set_layout = set_layout(spec.bindings);

  VkPushConstantRange pc{VK_SHADER_STAGE_COMPUTE_BIT, 0, spec.push_bytes};
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  li.setLayoutCount = 1;
  li.pSetLayouts = &k->set_layout;
  li.pushConstantRangeCount = spec.push_bytes ? 1 : 0;
  li.pPushConstantRanges = spec.push_bytes ? &pc : nullptr;
  vk_check(vkCreatePipelineLayout(device_, &li, nullptr, &k->layout), "vkCreatePipelineLayout");

  std::vector<uint32_t> values(spec.local.begin(), spec.local.end());
  values.insert(values.end(), spec.constants.begin(), spec.constants.end());
  std::vector<VkSpecializationMapEntry> entries(values.size());
  for (uint32_t i = 0; i < values.size(); ++i) entries[i] = {i, i * 4u, 4};
  VkSpecializationInfo si{};
  si.mapEntryCount = static_cast<uint32_t>(entries.size());
  si.pMapEntries = entries.data();
  si.dataSize = values.size() * 4;
  si.pData = values.data();

  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = shader_module;
  ci.stage.pName = "main";
  ci.stage.pSpecializationInfo = &si;
  ci.layout = k->layout;
  VkResult r = vkCreateComputePipelines(device_, cache_.vk(), 1, &ci, nullptr, &k->pipeline);
  if (r != VK_SUCCESS) {
    vkDestroyPipelineLayout(device_, k->layout, nullptr);
    vk_check(r, ("vkCreateComputePipelines (" + spec.shader + ")").c_str());
  }
  return *kernels_.emplace(key, std::move(k)).first->second;
}

}  // namespace odam::rt

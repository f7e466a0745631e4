#include "runtime/adapter.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "runtime/error.h"

namespace odam::rt {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDeviceHelp =
    "install a Vulkan driver; for the CPU driver lavapipe: apt-get install mesa-vulkan-drivers";

std::atomic<uint64_t> g_process_messages{0};

bool layer_available(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool format_has(VkPhysicalDevice pd, VkFormat f, VkFormatFeatureFlags bits) {
  VkFormatProperties p{};
  vkGetPhysicalDeviceFormatProperties(pd, f, &p);
  return (p.bufferFeatures & bits) == bits;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

int type_rank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

// Before the driver loads (adapter.h, kCpuVectorWidthVar); a value already set stays.
void prefer_wide_cpu_vectors() {
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx512f")) ::setenv(kCpuVectorWidthVar, "512", /*overwrite=*/0);
#endif
}

}  // namespace

const char* tier_name(Tier t) { return t == Tier::CpuDriver ? "cpu-driver" : "portable"; }

const char* device_type_name(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

std::string version_string(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

std::optional<Tier> tier_requested_by_env() {
  const char* v = std::getenv("ODAM_TIER");
  if (!v || !*v) return std::nullopt;
  if (std::strcmp(v, tier_name(Tier::Portable)) == 0) return Tier::Portable;
  if (std::strcmp(v, tier_name(Tier::CpuDriver)) == 0) return Tier::CpuDriver;
  throw Error(std::string("$ODAM_TIER is '") + v + "', expected 'portable' or 'cpu-driver'");
}

bool validation_requested_by_env() {
  const char* v = std::getenv("ODAM_VALIDATION");
  return v && *v && std::strcmp(v, "0") != 0;
}

bool min_limits_requested_by_env() {
  const char* v = std::getenv("ODAM_MIN_LIMITS");
  return v && *v && std::strcmp(v, "0") != 0;
}

Capabilities with_minimum_limits(Capabilities c) {
  c.max_workgroup_invocations = std::min(c.max_workgroup_invocations, kMinWorkgroupInvocations);
  for (int i = 0; i < 3; ++i) {
    c.max_workgroup_size[i] = std::min(c.max_workgroup_size[i], kMinWorkgroupSize[i]);
    c.max_workgroup_count[i] = std::min(c.max_workgroup_count[i], kMinWorkgroupCount);
  }
  c.shared_memory_bytes = std::min(c.shared_memory_bytes, kMinSharedMemoryBytes);
  return c;
}

Instance::Instance(bool validation) {
  prefer_wide_cpu_vectors();
  if (validation && !layer_available(kValidationLayer))
    throw Error(std::string("Vulkan validation was requested but ") + kValidationLayer +
                " is not installed; expected it from apt-get install vulkan-validationlayers");

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "odam";
  app.pEngineName = "odam-runtime";
  app.apiVersion = VK_API_VERSION_1_1;

  std::vector<const char*> layers, extensions;
  VkDebugUtilsMessengerCreateInfoEXT dbg{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  dbg.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  dbg.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  dbg.pfnUserCallback = &Instance::on_message;
  dbg.pUserData = this;

  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  if (validation) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    ci.pNext = &dbg;  // also reports problems inside vkCreateInstance itself
  }
  ci.enabledLayerCount = static_cast<uint32_t>(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  ci.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();

  VkResult r = vkCreateInstance(&ci, nullptr, &instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
    throw Error(std::string("no Vulkan 1.1 driver found (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER); ") +
                kNoDeviceHelp);
  vk_check(r, "vkCreateInstance");
  try {
    finish_setup(validation, dbg);
  } catch (...) {
    release();
    throw;
  }
}

void Instance::finish_setup(bool validation, const VkDebugUtilsMessengerCreateInfoEXT& dbg) {
  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw Error("the validation layer is present but vkCreateDebugUtilsMessengerEXT is missing");
    vk_check(create(instance_, &dbg, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
  }

  uint32_t n = 0;
  vkEnumeratePhysicalDevices(instance_, &n, nullptr);
  physical_.resize(n);
  vkEnumeratePhysicalDevices(instance_, &n, physical_.data());
  for (uint32_t i = 0; i < n; ++i) caps_.push_back(probe_capabilities(physical_[i], i));
  std::erase_if(caps_, [](const Capabilities& c) { return c.api_version < VK_API_VERSION_1_1; });
  if (caps_.empty())
    throw Error(std::string("no Vulkan 1.1 device found (") + std::to_string(n) + " physical devices reported); " +
                kNoDeviceHelp);
}

Instance::~Instance() { release(); }

void Instance::release() {
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Instance::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
  static_cast<Instance*>(self)->messages_.fetch_add(1);
  g_process_messages.fetch_add(1);
  std::fprintf(stderr, "odam: vulkan validation %s: %s\n",
               severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning",
               data && data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;
}

uint64_t validation_messages_in_process() { return g_process_messages.load(); }

Capabilities probe_capabilities(VkPhysicalDevice pd, uint32_t index) {
  Capabilities c;
  c.index = index;

  VkPhysicalDeviceProperties base{};
  vkGetPhysicalDeviceProperties(pd, &base);
  c.api_version = base.apiVersion;
  if (c.api_version < VK_API_VERSION_1_1) {
    c.name = base.deviceName;
    return c;
  }

  VkPhysicalDeviceSubgroupProperties sub{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceDriverProperties drv{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &sub;
  const bool has_driver_props = c.api_version >= VK_API_VERSION_1_2;
  if (has_driver_props) sub.pNext = &drv;
  vkGetPhysicalDeviceProperties2(pd, &props);
  const auto& p = props.properties;
  const auto& lim = p.limits;

  c.name = p.deviceName;
  c.type = p.deviceType;
  c.vendor_id = p.vendorID;
  c.device_id = p.deviceID;
  c.driver_version = p.driverVersion;
  std::copy(std::begin(p.pipelineCacheUUID), std::end(p.pipelineCacheUUID), c.pipeline_cache_uuid.begin());
  if (has_driver_props) {
    c.driver_name = drv.driverName;
    c.driver_info = drv.driverInfo;
  } else {
    c.driver_name = "unknown (Vulkan 1.1 device)";
  }

  c.subgroup_size = sub.subgroupSize;
  const bool compute = sub.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT;
  c.subgroup_shuffle = compute && (sub.supportedOperations & VK_SUBGROUP_FEATURE_SHUFFLE_BIT);
  c.subgroup_arithmetic = compute && (sub.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT);
  c.shared_memory_bytes = lim.maxComputeSharedMemorySize;
  c.max_workgroup_invocations = lim.maxComputeWorkGroupInvocations;
  for (int i = 0; i < 3; ++i) {
    c.max_workgroup_size[i] = lim.maxComputeWorkGroupSize[i];
    c.max_workgroup_count[i] = lim.maxComputeWorkGroupCount[i];
  }
  c.max_storage_buffer_range = lim.maxStorageBufferRange;
  c.max_texel_buffer_elements = lim.maxTexelBufferElements;
  c.storage_offset_alignment = lim.minStorageBufferOffsetAlignment;
  c.texel_offset_alignment = lim.minTexelBufferOffsetAlignment;
  c.texel_rgba32f = format_has(pd, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT);
  c.texel_r32f = format_has(pd, VK_FORMAT_R32_SFLOAT, VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT);
  c.texel_rgba16f = format_has(pd, VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT);
  c.texel_r16f = format_has(pd, VK_FORMAT_R16_SFLOAT, VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT);
  c.timestamp_period_ns = lim.timestampPeriod;

  VkPhysicalDevice16BitStorageFeatures s16{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES};
  VkPhysicalDevice8BitStorageFeatures s8{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_8BIT_STORAGE_FEATURES};
  VkPhysicalDeviceShaderFloat16Int8Features f16{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES};
  s16.pNext = &s8;
  s8.pNext = &f16;
  VkPhysicalDeviceFeatures2 feats{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  feats.pNext = &s16;
  vkGetPhysicalDeviceFeatures2(pd, &feats);
  c.fp16_storage = s16.storageBuffer16BitAccess;
  c.int8_storage = s8.storageBuffer8BitAccess;
  c.fp16_arithmetic = f16.shaderFloat16;
  c.int8_arithmetic = f16.shaderInt8;

  uint32_t nq = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> q(nq);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, q.data());
  for (const auto& f : q) {
    if ((f.queueFlags & VK_QUEUE_COMPUTE_BIT) && f.timestampValidBits > 0) {
      c.timestamp_valid_bits = f.timestampValidBits;
      break;
    }
  }
  c.timestamps = c.timestamp_valid_bits > 0 && lim.timestampPeriod > 0.0f;
  return c;
}

uint32_t select_device(const std::vector<Capabilities>& devices, std::string_view request) {
  std::string req(request);
  if (req.empty())
    if (const char* env = std::getenv("ODAM_DEVICE")) req = env;

  auto listing = [&] {
    std::string s;
    for (const auto& d : devices) s += (s.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name;
    return s;
  };

  if (!req.empty()) {
    const bool numeric =
        std::all_of(req.begin(), req.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); });
    for (size_t i = 0; i < devices.size(); ++i) {
      if (numeric ? std::to_string(devices[i].index) == req
                  : lower(devices[i].name).find(lower(req)) != std::string::npos)
        return static_cast<uint32_t>(i);
    }
    throw Error("--device/ODAM_DEVICE '" + req + "' matches no Vulkan device; found " + listing());
  }
  auto best = std::min_element(devices.begin(), devices.end(), [](const Capabilities& a, const Capabilities& b) {
    return type_rank(a.type) < type_rank(b.type);
  });
  return static_cast<uint32_t>(best - devices.begin());
}

}  // namespace odam::rt

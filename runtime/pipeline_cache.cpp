#include "runtime/pipeline_cache.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "runtime/error.h"
#include "runtime/shaders.h"

namespace odam::rt {

namespace {

constexpr char kMagic[8] = {'O', 'D', 'A', 'M', 'P', 'I', 'P', 'E'};
constexpr uint32_t kFormat = 1;

#pragma pack(push, 1)
struct FileHeader {
  char magic[8];
  uint32_t format;
  uint32_t vendor_id, device_id, driver_version;
  uint8_t uuid[VK_UUID_SIZE];
  uint64_t shaders_hash;
  uint64_t payload_bytes;
  uint64_t payload_hash;
};
#pragma pack(pop)

uint64_t fnv1a(const void* data, size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

FileHeader header_for(const Capabilities& caps) {
  FileHeader h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.format = kFormat;
  h.vendor_id = caps.vendor_id;
  h.device_id = caps.device_id;
  h.driver_version = caps.driver_version;
  std::memcpy(h.uuid, caps.pipeline_cache_uuid.data(), VK_UUID_SIZE);
  h.shaders_hash = embedded_shaders_hash();
  return h;
}

}  // namespace

std::string PipelineCache::validate(const std::vector<char>& file, const Capabilities& caps) {
  if (file.size() < sizeof(FileHeader)) return "file shorter than its header";
  FileHeader got;
  std::memcpy(&got, file.data(), sizeof got);
  const FileHeader want = header_for(caps);
  if (std::memcmp(got.magic, kMagic, sizeof kMagic) != 0) return "not an odam pipeline cache";
  if (got.format != kFormat) return "format version " + std::to_string(got.format);
  if (got.vendor_id != want.vendor_id || got.device_id != want.device_id ||
      std::memcmp(got.uuid, want.uuid, VK_UUID_SIZE) != 0)
    return "written for another device";
  if (got.driver_version != want.driver_version) return "written by another driver version";
  if (got.shaders_hash != want.shaders_hash) return "written by a build with other shaders";
  if (got.payload_bytes != file.size() - sizeof(FileHeader)) return "truncated payload";
  if (fnv1a(file.data() + sizeof(FileHeader), got.payload_bytes) != got.payload_hash) return "checksum mismatch";
  // Vulkan's own header (VkPipelineCacheHeaderVersionOne) must name this device too.
  const char* vk = file.data() + sizeof(FileHeader);
  if (got.payload_bytes < 16 + VK_UUID_SIZE) return "payload without a Vulkan cache header";
  uint32_t vk_header[4];
  std::memcpy(vk_header, vk, sizeof vk_header);
  if (vk_header[1] != VK_PIPELINE_CACHE_HEADER_VERSION_ONE || vk_header[2] != caps.vendor_id ||
      vk_header[3] != caps.device_id || std::memcmp(vk + 16, want.uuid, VK_UUID_SIZE) != 0)
    return "Vulkan cache header names another device";
  return "";
}

std::filesystem::path PipelineCache::default_path(const Capabilities& caps) {
  if (const char* off = std::getenv("ODAM_PIPELINE_CACHE"); off && std::strcmp(off, "0") == 0) return {};
  std::filesystem::path dir;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    dir = x;
  else if (const char* home = std::getenv("HOME"); home && *home)
    dir = std::filesystem::path(home) / ".cache";
  else
    return {};
  char id[64];
  std::snprintf(id, sizeof id, "pipelines-%04x-%04x.bin", caps.vendor_id, caps.device_id);
  return dir / "odam" / id;
}

PipelineCache::PipelineCache(VkDevice device, const Capabilities& caps, std::filesystem::path file)
    : device_(device), caps_(caps), file_(std::move(file)) {
  std::vector<char> bytes;
  if (!file_.empty()) {
    std::ifstream in(file_, std::ios::binary);
    if (in) bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string why = bytes.empty() ? "" : validate(bytes, caps_);
  VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  if (!bytes.empty() && why.empty()) {
    ci.initialDataSize = bytes.size() - sizeof(FileHeader);
    ci.pInitialData = bytes.data() + sizeof(FileHeader);
    status_ = "loaded";
  } else if (!bytes.empty()) {
    status_ = "stale: " + why;
  }
  vk_check(vkCreatePipelineCache(device_, &ci, nullptr, &cache_), "vkCreatePipelineCache");
}

PipelineCache::~PipelineCache() {
  save();
  vkDestroyPipelineCache(device_, cache_, nullptr);
}

void PipelineCache::save() {
  if (file_.empty()) return;
  size_t n = 0;
  if (vkGetPipelineCacheData(device_, cache_, &n, nullptr) != VK_SUCCESS || n == 0) return;
  std::vector<char> payload(n);
  if (vkGetPipelineCacheData(device_, cache_, &n, payload.data()) != VK_SUCCESS) return;
  payload.resize(n);
  FileHeader h = header_for(caps_);
  h.payload_bytes = n;
  h.payload_hash = fnv1a(payload.data(), n);

  std::error_code ec;
  std::filesystem::create_directories(file_.parent_path(), ec);
  const auto tmp = file_.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return;
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(payload.data(), static_cast<std::streamsize>(n));
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::filesystem::rename(tmp, file_, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

}  // namespace odam::rt

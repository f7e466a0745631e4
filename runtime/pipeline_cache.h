#pragma once
// A VkPipelineCache persisted under $XDG_CACHE_HOME/odam (or ~/.cache/odam), one file per
// device. The file carries its own header (format version, device identity, driver version,
// a hash of the embedded shaders, a checksum of the payload); anything that does not match is
// discarded as stale and the cache starts empty. Writes go to a temporary file, then rename.
#include <filesystem>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "runtime/adapter.h"

namespace odam::rt {

class PipelineCache {
 public:
  // An empty path keeps the cache in memory only.
  PipelineCache(VkDevice device, const Capabilities& caps, std::filesystem::path file);
  ~PipelineCache();
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  VkPipelineCache vk() const { return cache_; }
  const std::string& load_status() const { return status_; }  // "loaded", "empty", or "stale: why"
  void save();                                                // best effort: failure to write the cache is not an error

  // The file for this device, or an empty path if $ODAM_PIPELINE_CACHE=0 or no home is known.
  static std::filesystem::path default_path(const Capabilities& caps);
  // Checks a cache file's contents against this build and device; returns "" when valid.
  static std::string validate(const std::vector<char>& file, const Capabilities& caps);

 private:
  VkDevice device_;
  const Capabilities& caps_;
  std::filesystem::path file_;
  VkPipelineCache cache_ = VK_NULL_HANDLE;
  std::string status_ = "empty";
};

}  // namespace odam::rt

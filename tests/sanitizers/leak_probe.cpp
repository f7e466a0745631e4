// Leaks on purpose, so that the sanitizer build shows LeakSanitizer (with lsan.supp) still
// catches a leak of odam's own: `heap` drops a new int[10]; `vulkan` leaves a VkBuffer
// undestroyed on a validated device; `clean` destroys everything and must report nothing.
#include <cstdio>
#include <string>

#include "runtime/device.h"
#include "runtime/error.h"

int* volatile g_sink = nullptr;  // volatile: the allocation cannot be optimised away

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "heap") {
    g_sink = new int[10];
    g_sink = nullptr;
    return 0;
  }
  if (what != "vulkan" && what != "clean") {
    std::fprintf(stderr, "usage: leak_probe heap|vulkan|clean\n");
    return 2;
  }
  odam::rt::DeviceOptions o;
  o.persistent_pipeline_cache = false;
  odam::rt::Device d(o);
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = 4096;
  bi.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer b = VK_NULL_HANDLE;
  odam::rt::vk_check(vkCreateBuffer(d.vk(), &bi, nullptr, &b), "vkCreateBuffer");
  if (what == "clean") vkDestroyBuffer(d.vk(), b, nullptr);
  return 0;
}

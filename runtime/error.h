#pragma once
// One exception type for everything the runtime reports; callers print what() as a single line.
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace odam::rt {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* vk_result_name(VkResult r);

// Throws Error naming the failed call unless r is VK_SUCCESS.
void vk_check(VkResult r, const char* what);

}  // namespace odam::rt

#define ODAM_VK(call) ::odam::rt::vk_check((call), #call)

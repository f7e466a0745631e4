// The validation layer is really on in tests: misuse is reported and counted, so a clean
// count elsewhere means something.
#include <gtest/gtest.h>

#include "runtime/device.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

TEST(Validation, LayerReportsMisuseToTheCounter) {
  rt::DeviceOptions o;
  o.persistent_pipeline_cache = false;
  rt::Device d(o);
  if (!d.validation()) GTEST_SKIP() << "run under ctest (ODAM_VALIDATION=1) to check the layer";
  const uint64_t before = d.validation_messages();
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = 0;  // VUID-VkBufferCreateInfo-size-00912: size must be greater than 0
  bi.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer b = VK_NULL_HANDLE;
  const VkResult r = vkCreateBuffer(d.vk(), &bi, nullptr, &b);
  if (r == VK_SUCCESS && b) vkDestroyBuffer(d.vk(), b, nullptr);
  EXPECT_GT(d.validation_messages(), before);
  allow_validation_messages(d.validation_messages() - before);
}

}  // namespace
}  // namespace odam::test

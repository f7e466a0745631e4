#include <cstdio>

#include "runtime/device.h"
#include "tools/odam/cli.h"

namespace odam::cli {

int validation_status(const rt::Device& device, const char* verb) {
  if (device.validation_messages() == 0) return kExitOk;
  std::fprintf(stderr, "odam %s: the Vulkan validation layer reported %llu problems\n", verb,
               static_cast<unsigned long long>(device.validation_messages()));
  return kExitFailure;
}

}  // namespace odam::cli

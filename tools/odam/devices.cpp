// odam devices: every Vulkan device with the capabilities that pick kernel variants.
#include <cstdio>

#include "runtime/adapter.h"
#include "tools/odam/cli.h"

namespace odam::cli {

int cmd_devices(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "validation"}, {"device"});
  if (a.has("help")) {
    std::printf(
        "usage: odam devices [--device NAME|INDEX] [--validation]\n"
        "Lists every Vulkan device; the one odam would use is marked with *.\n"
        "--device (or $ODAM_DEVICE) picks a device by index or name substring.\n");
    return kExitOk;
  }
  rt::Instance inst(a.has("validation") || rt::validation_requested_by_env());
  const auto& devs = inst.devices();
  const uint32_t chosen = rt::select_device(devs, a.get("device"));
  auto yn = [](bool b) { return b ? "yes" : "no"; };
  for (size_t i = 0; i < devs.size(); ++i) {
    const auto& c = devs[i];
    std::printf("%s [%u] %s\n", i == chosen ? "*" : " ", c.index, c.name.c_str());
    std::printf("    type                 %s\n", rt::device_type_name(c.type));
    std::printf("    driver               %s (%s)\n", c.driver_name.c_str(), c.driver_info.c_str());
    std::printf("    api version          %s\n", rt::version_string(c.api_version).c_str());
    std::printf("    subgroup size        %u (shuffle %s, arithmetic %s)\n", c.subgroup_size, yn(c.subgroup_shuffle),
                yn(c.subgroup_arithmetic));
    std::printf("    shared memory        %u bytes\n", c.shared_memory_bytes);
    std::printf("    max workgroup        %u invocations, %u x %u x %u\n", c.max_workgroup_invocations,
                c.max_workgroup_size[0], c.max_workgroup_size[1], c.max_workgroup_size[2]);
    std::printf("    fp16                 storage %s, arithmetic %s\n", yn(c.fp16_storage), yn(c.fp16_arithmetic));
    std::printf("    int8                 storage %s, arithmetic %s\n", yn(c.int8_storage), yn(c.int8_arithmetic));
    std::printf("    maxStorageBufferRange %llu bytes (%llu MiB)\n",
                static_cast<unsigned long long>(c.max_storage_buffer_range),
                static_cast<unsigned long long>(c.max_storage_buffer_range >> 20));
    std::printf("    texel buffers        rgba32f %s, r32f %s, max %u texels\n", yn(c.texel_rgba32f), yn(c.texel_r32f),
                c.max_texel_buffer_elements);
    if (c.timestamps)
      std::printf("    timestamps           yes (%u valid bits, %.3g ns per tick)\n", c.timestamp_valid_bits,
                  c.timestamp_period_ns);
    else
      std::printf("    timestamps           no (profiles report wall time only)\n");
    std::printf("    kernel tier          %s\n", rt::tier_name(c.preferred_tier()));
  }
  return kExitOk;
}

}  // namespace odam::cli

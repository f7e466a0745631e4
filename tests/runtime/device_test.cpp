// Device selection policy and capability probing.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "runtime/adapter.h"
#include "runtime/device.h"
#include "runtime/error.h"

namespace odam::test {
namespace {

rt::Capabilities fake(uint32_t index, const char* name, VkPhysicalDeviceType type) {
  rt::Capabilities c;
  c.index = index;
  c.name = name;
  c.type = type;
  return c;
}

const std::vector<rt::Capabilities> kMixed = {fake(0, "llvmpipe (LLVM 15)", VK_PHYSICAL_DEVICE_TYPE_CPU),
                                              fake(1, "Mali-G78", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
                                              fake(2, "NVIDIA GeForce RTX", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)};

TEST(DeviceSelection, PrefersDiscreteThenIntegratedThenCpu) {
  unsetenv("ODAM_DEVICE");
  EXPECT_EQ(rt::select_device(kMixed, ""), 2u);
  const std::vector<rt::Capabilities> no_discrete(kMixed.begin(), kMixed.begin() + 2);
  EXPECT_EQ(rt::select_device(no_discrete, ""), 1u);
  const std::vector<rt::Capabilities> cpu_only(kMixed.begin(), kMixed.begin() + 1);
  EXPECT_EQ(rt::select_device(cpu_only, ""), 0u);
}

TEST(DeviceSelection, ByIndexOrNameAndEnvironment) {
  unsetenv("ODAM_DEVICE");
  EXPECT_EQ(rt::select_device(kMixed, "0"), 0u);
  EXPECT_EQ(rt::select_device(kMixed, "mali"), 1u);
  EXPECT_EQ(rt::select_device(kMixed, "LLVMPIPE"), 0u);
  setenv("ODAM_DEVICE", "geforce", 1);
  EXPECT_EQ(rt::select_device(kMixed, ""), 2u);
  EXPECT_EQ(rt::select_device(kMixed, "1"), 1u) << "an explicit --device beats $ODAM_DEVICE";
  unsetenv("ODAM_DEVICE");
}

TEST(DeviceSelection, UnknownDeviceErrorListsWhatExists) {
  try {
    rt::select_device(kMixed, "adreno");
    FAIL() << "expected an error";
  } catch (const rt::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("adreno"), std::string::npos) << m;
    EXPECT_NE(m.find("1: Mali-G78"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line";
  }
  EXPECT_THROW(rt::select_device(kMixed, "7"), rt::Error);
}

TEST(Capabilities, TierFollowsDeviceTypeAndFeatures) {
  auto cpu = fake(0, "cpu", VK_PHYSICAL_DEVICE_TYPE_CPU);
  cpu.subgroup_shuffle = cpu.texel_r32f = cpu.texel_rgba32f = true;
  EXPECT_EQ(cpu.preferred_tier(), rt::Tier::CpuDriver);
  cpu.subgroup_shuffle = false;
  EXPECT_EQ(cpu.preferred_tier(), rt::Tier::Portable) << "no shuffle: fall back to the portable kernels";
  auto gpu = fake(1, "gpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
  gpu.subgroup_shuffle = gpu.texel_r32f = gpu.texel_rgba32f = true;
  EXPECT_EQ(gpu.preferred_tier(), rt::Tier::Portable);
}

TEST(Capabilities, ProbedDeviceIsConsistent) {
  rt::Instance inst(rt::validation_requested_by_env());
  ASSERT_FALSE(inst.devices().empty());
  for (const auto& c : inst.devices()) {
    EXPECT_FALSE(c.name.empty());
    EXPECT_GE(c.api_version, VK_API_VERSION_1_1);
    EXPECT_GE(c.subgroup_size, 1u);
    EXPECT_GE(c.max_workgroup_invocations, 128u) << "Vulkan guarantees 128";
    EXPECT_GE(c.max_storage_buffer_range, 1u << 27) << "Vulkan guarantees 2^27 bytes";
    EXPECT_GE(c.shared_memory_bytes, 16384u) << "Vulkan guarantees 16 KiB";
    if (c.timestamps) {
      EXPECT_GT(c.timestamp_valid_bits, 0u);
    }
  }
  EXPECT_EQ(inst.validation_messages(), 0u);
}

// Options are plain values: a bad $ODAM_TIER is refused by the Device that reads it, and an
// explicit tier overrides it.
TEST(Device, OptionsReadNoEnvironmentAndTheDeviceRefusesABadTier) {
  const char* saved = std::getenv("ODAM_TIER");
  const std::string before = saved ? saved : "";
  ::setenv("ODAM_TIER", "gpu", 1);
  rt::DeviceOptions o;
  o.persistent_pipeline_cache = false;
  EXPECT_FALSE(o.tier.has_value());
  EXPECT_FALSE(o.validation.has_value());
  EXPECT_THROW(rt::Device{o}, rt::Error);
  o.tier = rt::Tier::Portable;
  EXPECT_EQ(rt::Device(o).tier(), rt::Tier::Portable);
  if (saved)
    ::setenv("ODAM_TIER", before.c_str(), 1);
  else
    ::unsetenv("ODAM_TIER");
}

TEST(Device, ForcedCpuTierWithoutSupportFallsBackWithANote) {
  rt::DeviceOptions o;
  o.persistent_pipeline_cache = false;
  o.tier = rt::Tier::CpuDriver;
  rt::Device d(o);
  if (d.caps().supports_cpu_tier()) {
    EXPECT_EQ(d.tier(), rt::Tier::CpuDriver);
    EXPECT_TRUE(d.notes().empty());
  } else {
    EXPECT_EQ(d.tier(), rt::Tier::Portable);
    EXPECT_FALSE(d.notes().empty());
  }
  EXPECT_EQ(d.validation_messages(), 0u);
}

}  // namespace
}  // namespace odam::test

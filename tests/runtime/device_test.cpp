// Device selection policy and capability probing.
#include <bit>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "runtime/adapter.h"
#include "runtime/device.h"
#include "runtime/error.h"
#include "runtime/ops/op_support.h"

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

// llvmpipe's lanes are its vector width over 32 bits, and it names the width in the device name.
// An Instance asks for 512 bits on a CPU with AVX-512 unless the variable was set: then that value
// stays (the ctest run runtime.kernels_at_8_lanes sets 256).
TEST(Capabilities, LavapipeLanesFollowTheRequestedVectorWidth) {
  const char* before = std::getenv(rt::kCpuVectorWidthVar);
  const std::string requested = before ? before : "";
  rt::Instance inst(rt::validation_requested_by_env());
  const char* after = std::getenv(rt::kCpuVectorWidthVar);
  if (!requested.empty()) {
    ASSERT_NE(after, nullptr);
    EXPECT_EQ(std::string(after), requested) << "the user's setting must win";
  }
#if defined(__x86_64__) || defined(__i386__)
  if (requested.empty() && __builtin_cpu_supports("avx512f")) {
    ASSERT_NE(after, nullptr);
    EXPECT_EQ(std::string(after), "512");
  }
#endif
  if (!after) GTEST_SKIP() << "no AVX-512 and no width requested: llvmpipe picks its own";
  const uint32_t bits = static_cast<uint32_t>(std::atoi(after));
  int lavapipes = 0;
  for (const auto& c : inst.devices()) {
    if (c.name.find("llvmpipe") == std::string::npos) continue;
    ++lavapipes;
    EXPECT_EQ(c.subgroup_size, bits / 32) << c.name;
    EXPECT_NE(c.name.find(std::to_string(bits) + " bits"), std::string::npos) << c.name;
  }
  if (lavapipes == 0) GTEST_SKIP() << "no lavapipe device";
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
  o.min_limits = false;  // no note for the cap either, whatever $ODAM_MIN_LIMITS says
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

rt::Capabilities limits(uint32_t invocations, uint32_t size_x, uint32_t subgroup) {
  rt::Capabilities c = fake(0, "fake", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
  c.max_workgroup_invocations = invocations;
  c.max_workgroup_size = {size_x, size_x, 64};
  c.subgroup_size = subgroup;
  return c;
}

TEST(Workgroup1d, ThePreferenceWithinTheLimitsAsAPowerOfTwo) {
  using rt::ops::fit_local_1d;
  EXPECT_EQ(fit_local_1d(limits(1024, 1024, 32), 256), 256u) << "desktop GPU";
  EXPECT_EQ(fit_local_1d(limits(128, 128, 32), 256), 128u) << "Vulkan's minimum";
  EXPECT_EQ(fit_local_1d(limits(1024, 128, 32), 256), 128u) << "maxComputeWorkGroupSize[0] binds";
  EXPECT_EQ(fit_local_1d(limits(192, 1024, 32), 256), 128u) << "not a power of two: round down";
  EXPECT_EQ(fit_local_1d(limits(1024, 1024, 32), 300), 256u);
  EXPECT_EQ(fit_local_1d(limits(1024, 1024, 64), 32), 64u) << "at least one subgroup";
  EXPECT_EQ(fit_local_1d(limits(128, 128, 128), 64), 128u);
  EXPECT_EQ(fit_local_1d(limits(128, 128, 256), 64), 64u) << "a subgroup above the limit is not a floor";
  EXPECT_EQ(fit_local_1d(limits(1024, 1024, 8), 0), 8u);
  EXPECT_EQ(fit_local_1d(limits(1024, 1024, 1), 0), 1u);
  EXPECT_THROW(fit_local_1d(limits(0, 0, 32), 256), rt::Error) << "caps never probed";
  for (uint32_t inv : {1u, 64u, 100u, 128u, 129u, 512u, 1024u, 1536u})
    for (uint32_t x : {1u, 96u, 128u, 1024u})
      for (uint32_t sg : {1u, 4u, 8u, 16u, 32u, 64u, 128u})
        for (uint32_t pref : {1u, 64u, 256u, 1000u}) {
          const uint32_t l = fit_local_1d(limits(inv, x, sg), pref);
          EXPECT_TRUE(std::has_single_bit(l)) << inv << " " << x << " " << sg << " " << pref;
          EXPECT_LE(l, std::min(inv, x)) << inv << " " << x << " " << sg << " " << pref;
          EXPECT_LE(l, std::max(pref, std::min(sg, std::bit_floor(std::min(inv, x))))) << inv << " " << x << " " << sg;
        }
}

TEST(Capabilities, MinimumLimitsLowerButNeverRaise) {
  rt::Capabilities big = limits(1024, 1024, 32);
  big.max_workgroup_count = {1u << 31, 65535, 65535};
  big.shared_memory_bytes = 49152;
  const rt::Capabilities m = rt::with_minimum_limits(big);
  EXPECT_EQ(m.max_workgroup_invocations, 128u);
  EXPECT_EQ(m.max_workgroup_size, (std::array<uint32_t, 3>{128, 128, 64}));
  EXPECT_EQ(m.max_workgroup_count, (std::array<uint32_t, 3>{65535, 65535, 65535}));
  EXPECT_EQ(m.shared_memory_bytes, 16384u);
  EXPECT_EQ(m.subgroup_size, 32u);
  rt::Capabilities odd = limits(64, 64, 8);  // below the minimums (not a real device): kept
  EXPECT_EQ(rt::with_minimum_limits(odd).max_workgroup_invocations, 64u);
  EXPECT_EQ(rt::with_minimum_limits(odd).max_workgroup_size[0], 64u);
}

// DeviceOptions::min_limits, else $ODAM_MIN_LIMITS, caps the device's limits; a kernel above
// them is refused at pipeline creation with one line.
TEST(Device, MinimumLimitsFromTheOptionOrTheEnvironment) {
  const char* saved = std::getenv("ODAM_MIN_LIMITS");
  const std::string before = saved ? saved : "";
  ::unsetenv("ODAM_MIN_LIMITS");
  rt::DeviceOptions o;
  o.persistent_pipeline_cache = false;
  EXPECT_FALSE(o.min_limits.has_value());
  uint32_t full = 0;
  {
    rt::Device d(o);
    full = d.caps().max_workgroup_invocations;
    EXPECT_GE(full, 128u);
  }
  ::setenv("ODAM_MIN_LIMITS", "1", 1);
  {
    rt::Device d(o);
    EXPECT_EQ(d.caps().max_workgroup_invocations, 128u);
    EXPECT_LE(d.caps().max_workgroup_size[0], 128u);
    EXPECT_LE(d.caps().max_workgroup_size[2], 64u);
    EXPECT_LE(d.caps().shared_memory_bytes, 16384u);
    ASSERT_FALSE(d.notes().empty());
    EXPECT_NE(d.notes().back().find("Vulkan minimums"), std::string::npos) << d.notes().back();
    try {
      d.pipelines().get({"eltwise_portable",
                         {rt::BindingKind::Storage, rt::BindingKind::Storage, rt::BindingKind::Storage},
                         8,
                         {16, 16, 1},
                         {0, 0, 0}});
      FAIL() << "a 16x16 workgroup must be refused at 128 invocations";
    } catch (const rt::Error& e) {
      EXPECT_NE(std::string(e.what()).find("exceeds the device limit of 128 invocations"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(d.validation_messages(), 0u);
  }
  o.min_limits = false;  // the option beats the environment
  EXPECT_EQ(rt::Device(o).caps().max_workgroup_invocations, full);
  if (saved)
    ::setenv("ODAM_MIN_LIMITS", before.c_str(), 1);
  else
    ::unsetenv("ODAM_MIN_LIMITS");
}

}  // namespace
}  // namespace odam::test

#pragma once
// Test harness for kernels, in the spirit of ncnn's layer tests: every kernel runs over each
// configuration (tier x shape path x storage precision) against a double-precision Eigen
// reference. Devices are created with the Khronos validation layer, and a test fails if the
// layer printed anything while it ran.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/device.h"
#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::test {

struct KernelConfig {
  rt::Tier tier;
  rt::ShapeMode shapes;
  bool fp16;
  bool min_limits = false;  // the device capped to Vulkan's minimum compute limits (DeviceOptions)
};
std::string config_name(const ::testing::TestParamInfo<KernelConfig>& info);
// How gtest (and so ctest's test list) prints a configuration.
void PrintTo(const KernelConfig& c, std::ostream* os);

// fp32 configurations: both tiers, both shape paths, and both tiers (specialized shapes) on a
// device capped to Vulkan's minimum compute limits (names ending in _min).
std::vector<KernelConfig> fp32_configs();
// fp32 configurations plus fp16 storage on the portable tier.
std::vector<KernelConfig> all_configs();

// Every test binary that links this file fails a test during which the validation layer
// reported anything, whichever device or instance it came from (ctest runs one test per
// process). A test that provokes messages on purpose declares how many it expects.
void allow_validation_messages(uint64_t n);

// One validated device per (tier, fp16, min_limits) for the whole test binary, destroyed after
// the last test. min_limits: DeviceOptions::min_limits, the limits capped to Vulkan's minimums.
rt::Device& test_device(rt::Tier tier, bool fp16 = false, bool min_limits = false);

class KernelTest : public ::testing::TestWithParam<KernelConfig> {
 protected:
  void SetUp() override;
  void TearDown() override;
  rt::Device& device() { return *device_; }
  rt::StreamOptions stream_options() const { return {false, GetParam().shapes}; }
  // Storage type the kernels under test use in this configuration.
  rt::DType dtype() const { return GetParam().fp16 ? rt::DType::F16 : rt::DType::F32; }
  // A device tensor filled from `values`.
  rt::Tensor tensor(const std::vector<float>& values, std::vector<int64_t> shape, const std::string& name = "t",
                    bool storage_dtype = true);
  rt::Tensor zeros(std::vector<int64_t> shape, const std::string& name = "out", bool storage_dtype = true);
  // A device tensor of an explicit storage type (e.g. fp16 weights beside fp32 activations).
  rt::Tensor typed_tensor(const std::vector<float>& values, std::vector<int64_t> shape, rt::DType type,
                          const std::string& name);

 private:
  rt::Device* device_ = nullptr;
  uint64_t messages_before_ = 0;
};

// The values as the device stores them (rounded to fp16 for DType::F16), so a reference can
// start from exactly what the kernel read.
std::vector<float> as_stored(std::vector<float> values, rt::DType dtype);

// Uniform values in [lo, hi) from a fixed seed.
std::vector<float> random_values(size_t n, uint32_t seed, float lo = -1.0f, float hi = 1.0f);

// Max |got - want| / max(1e-30, max|want|): the error relative to the output's magnitude.
double relative_max_error(const std::vector<float>& got, const std::vector<double>& want);

// Asserts sizes match, every value is finite, and relative_max_error <= tol.
void expect_close(const std::vector<float>& got, const std::vector<double>& want, double tol,
                  const std::string& what = "");

}  // namespace odam::test

#include "tests/support/vulkan_test.h"

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include "runtime/half.h"

namespace odam::test {

namespace {

uint64_t g_allowed_messages = 0;

// The shared test devices, one per (tier, fp16, min_limits).
std::map<std::tuple<int, bool, bool>, std::unique_ptr<rt::Device>>& shared_devices() {
  static std::map<std::tuple<int, bool, bool>, std::unique_ptr<rt::Device>> devices;
  return devices;
}

class ValidationGuard : public ::testing::Environment {
 public:
  void TearDown() override {
    // Destroyed here, before main returns: from a static destructor they would be destroyed
    // after the validation layer's own statics, which then never pass the vkFree*/vkDestroy*
    // calls on to the driver (LeakSanitizer saw every driver allocation leak). Here, what the
    // layer reports at vkDestroyDevice (objects never destroyed) is counted too.
    shared_devices().clear();
    EXPECT_EQ(rt::validation_messages_in_process(), g_allowed_messages)
        << "the Vulkan validation layer reported problems during this test run";
  }
};
const auto* const g_guard = ::testing::AddGlobalTestEnvironment(new ValidationGuard);

std::string name_of(const KernelConfig& c) {
  return std::string(c.tier == rt::Tier::CpuDriver ? "cpu" : "portable") +
         (c.shapes == rt::ShapeMode::Specialize ? "_spec" : "_push") + (c.fp16 ? "_f16" : "_f32") +
         (c.min_limits ? "_min" : "");
}
}  // namespace

void allow_validation_messages(uint64_t n) { g_allowed_messages += n; }

std::string config_name(const ::testing::TestParamInfo<KernelConfig>& info) { return name_of(info.param); }

void PrintTo(const KernelConfig& c, std::ostream* os) { *os << name_of(c); }

std::vector<KernelConfig> fp32_configs() {
  std::vector<KernelConfig> v;
  for (auto tier : {rt::Tier::CpuDriver, rt::Tier::Portable})
    for (auto shapes : {rt::ShapeMode::Specialize, rt::ShapeMode::Push}) v.push_back({tier, shapes, false});
  for (auto tier : {rt::Tier::CpuDriver, rt::Tier::Portable})
    v.push_back({tier, rt::ShapeMode::Specialize, false, true});
  return v;
}

std::vector<KernelConfig> all_configs() {
  auto v = fp32_configs();
  for (auto shapes : {rt::ShapeMode::Specialize, rt::ShapeMode::Push}) v.push_back({rt::Tier::Portable, shapes, true});
  return v;
}

rt::Device& test_device(rt::Tier tier, bool fp16, bool min_limits) {
  auto& d = shared_devices()[{static_cast<int>(tier), fp16, min_limits}];
  if (!d) {
    rt::DeviceOptions o;
    o.tier = tier;
    o.fp16 = fp16;
    o.min_limits = min_limits;
    o.persistent_pipeline_cache = false;
    d = std::make_unique<rt::Device>(o);
  }
  return *d;
}

void KernelTest::SetUp() {
  const auto& c = GetParam();
  device_ = &test_device(c.tier, c.fp16, c.min_limits);
  if (device_->tier() != c.tier) GTEST_SKIP() << "device cannot run the " << rt::tier_name(c.tier) << " tier";
  if (c.fp16 && !device_->fp16()) GTEST_SKIP() << "device has no fp16 storage";
  messages_before_ = device_->validation_messages();
}

void KernelTest::TearDown() {
  if (device_) {
    EXPECT_EQ(device_->validation_messages(), messages_before_) << "Vulkan validation reported problems";
  }
}

rt::Tensor KernelTest::tensor(const std::vector<float>& values, std::vector<int64_t> shape, const std::string& name,
                              bool storage_dtype) {
  rt::Tensor t(*device_, std::move(shape), storage_dtype ? dtype() : rt::DType::F32, name);
  t.upload(values);
  return t;
}

rt::Tensor KernelTest::typed_tensor(const std::vector<float>& values, std::vector<int64_t> shape, rt::DType type,
                                    const std::string& name) {
  rt::Tensor t(*device_, std::move(shape), type, name);
  t.upload(values);
  return t;
}

rt::Tensor KernelTest::zeros(std::vector<int64_t> shape, const std::string& name, bool storage_dtype) {
  rt::Tensor t(*device_, std::move(shape), storage_dtype ? dtype() : rt::DType::F32, name);
  t.upload(std::vector<float>(static_cast<size_t>(t.numel()), 0.0f));
  return t;
}

std::vector<float> as_stored(std::vector<float> values, rt::DType dtype) {
  if (dtype == rt::DType::F16)
    for (auto& v : values) v = rt::half_to_float(rt::float_to_half(v));
  return values;
}

std::vector<float> random_values(size_t n, uint32_t seed, float lo, float hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

double relative_max_error(const std::vector<float>& got, const std::vector<double>& want) {
  double scale = 1e-30, err = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    scale = std::max(scale, std::abs(want[i]));
    err = std::max(err, std::abs(static_cast<double>(got[i]) - want[i]));
  }
  return err / scale;
}

void expect_close(const std::vector<float>& got, const std::vector<double>& want, double tol, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(std::isfinite(got[i])) << what << ": non-finite at " << i;
  const double e = relative_max_error(got, want);
  EXPECT_LE(e, tol) << what << ": relative max error " << e << " above " << tol;
}

}  // namespace odam::test

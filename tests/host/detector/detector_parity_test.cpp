// The detector on the device against PyTorch, on the fixture configurations (full: ResNet-50
// 6+6 at 256x341; tiny: ResNet-18 2+2 at 96x128; tiny_dc5: tiny with args.dilation, layer4 at
// stride 16). The tiny ones run in both kernel tiers, full in the cpu tier only (the portable
// tier takes some 40 s for it on lavapipe).
#include <gtest/gtest.h>

#include "host/detector/architecture.h"
#include "host/detector/detector.h"
#include "host/detector/preprocess.h"
#include "host/io/image.h"
#include "tests/host/detector/parity.h"
#include "tests/support/vulkan_test.h"

namespace odam::detector {
namespace {

// Returns the number of dispatches of the recording.
// min_limits: on a device capped to Vulkan's minimum compute limits (DeviceOptions::min_limits).
size_t check_config(const std::string& config, rt::Tier tier, DetectorOptions options = {}, bool min_limits = false) {
  const auto dir = test::detector_fixture(config);
  if (dir.empty()) {
    ADD_FAILURE() << "ODAM_DETECTOR_FIXTURES is not set (ctest sets it)";
    return 0;
  }
  const nlohmann::json ref = test::read_json(dir / "raw.json");
  const RawOutputs want = raw_from_json(ref, (dir / "raw.json").string());

  rt::Device& dev = test::test_device(tier, false, min_limits);
  const uint64_t messages = dev.validation_messages();
  const io::RgbImage image = io::load_rgb(dir / "image.png");
  const NetworkInput input = preprocess(image, std::min(image.height, image.width));
  EXPECT_EQ(input.height, ref.at("height").get<uint32_t>());
  EXPECT_EQ(input.width, ref.at("width").get<uint32_t>());

  Detector det(dev, io::read_checkpoint(dir / "detector.pth"), options);
  const RawOutputs got = det.run(input.nhwc, input.height, input.width);
  std::printf("    %s: %zu dispatches\n", det.architecture().summary().c_str(), det.stream()->dispatch_count());
  test::expect_parity(got, want);
  // A second image of the same size reuses the recording, with the same result.
  const rt::Stream* stream = det.stream();
  const RawOutputs again = det.run(input.nhwc, input.height, input.width);
  EXPECT_EQ(det.stream(), stream);
  EXPECT_EQ(again.logits.values, got.logits.values);
  EXPECT_EQ(again.depth.values, got.depth.values);
  EXPECT_EQ(dev.validation_messages(), messages) << "Vulkan validation reported problems";
  return stream->dispatch_count();
}

TEST(DetectorParity, TinyCpuTier) { check_config("tiny", rt::Tier::CpuDriver); }
TEST(DetectorParity, TinyPortableTier) { check_config("tiny", rt::Tier::Portable); }
// The smallest device Vulkan allows (128 invocations a workgroup), against the same fixtures.
TEST(DetectorParity, TinyMinimumLimitsCpuTier) { check_config("tiny", rt::Tier::CpuDriver, {}, true); }
TEST(DetectorParity, TinyMinimumLimitsPortableTier) { check_config("tiny", rt::Tier::Portable, {}, true); }
TEST(DetectorParity, TinyDilatedCpuTier) { check_config("tiny_dc5", rt::Tier::CpuDriver); }
TEST(DetectorParity, TinyDilatedPortableTier) { check_config("tiny_dc5", rt::Tier::Portable); }
TEST(DetectorParity, DilationComesFromTheCheckpointArgs) {
  for (const std::string config : {"tiny", "tiny_dc5"}) {
    const auto dir = test::detector_fixture(config);
    ASSERT_FALSE(dir.empty()) << "ODAM_DETECTOR_FIXTURES is not set (ctest sets it)";
    const Architecture a = infer_architecture(io::read_checkpoint(dir / "detector.pth"));
    EXPECT_EQ(a.dilation, config == "tiny_dc5") << config;
    EXPECT_EQ(a.stride(3, 0), a.dilation ? 1u : 2u) << config;
    EXPECT_EQ(a.dilation_of(3, 1), a.dilation ? 2u : 1u) << config;
    EXPECT_EQ(a.dilation_of(3, 0), 1u) << config;
  }
}
TEST(DetectorParity, TinyPushedShapes) { check_config("tiny", rt::Tier::CpuDriver, {false, rt::ShapeMode::Push}); }
TEST(DetectorParity, TinyReRecordsWhenTheSizeChanges) {
  const auto dir = test::detector_fixture("tiny");
  ASSERT_FALSE(dir.empty()) << "ODAM_DETECTOR_FIXTURES is not set (ctest sets it)";
  const RawOutputs want = raw_from_json(test::read_json(dir / "raw.json"), "raw.json");
  const NetworkInput input = preprocess(io::load_rgb(dir / "image.png"), 96);
  Detector det(test::test_device(rt::Tier::CpuDriver), io::read_checkpoint(dir / "detector.pth"));
  const std::vector<float> other(64 * 80 * 4, 0.25f);
  det.run(other, 64, 80);
  test::expect_parity(det.run(input.nhwc, input.height, input.width), want);
}

// fp16 weights: half the weight memory, and outputs no further from PyTorch's fp32 outputs than
// twice what rounding the same weights to fp16 does in PyTorch itself (raw_fp16_weights.json),
// plus the fp32 parity tolerance. Twice, because odam rounds the batch-norm-folded weights.
void check_fp16_weights(const std::string& config, rt::Tier tier) {
  const auto dir = test::detector_fixture(config);
  ASSERT_FALSE(dir.empty()) << "ODAM_DETECTOR_FIXTURES is not set (ctest sets it)";
  const RawOutputs want = raw_from_json(test::read_json(dir / "raw.json"), "raw.json");
  const io::RgbImage image = io::load_rgb(dir / "image.png");
  const NetworkInput input = preprocess(image, std::min(image.height, image.width));
  rt::Device& dev = test::test_device(tier);
  if (!dev.fp16_weights()) GTEST_SKIP() << "device cannot read fp16 weights";
  const io::Checkpoint ckpt = io::read_checkpoint(dir / "detector.pth");
  const size_t fp32_bytes = Detector(dev, ckpt).weight_bytes();
  DetectorOptions options;
  options.fp16_weights = true;
  Detector det(dev, ckpt, options);
  EXPECT_LT(det.weight_bytes(), fp32_bytes * 0.55) << "fp16 weights should halve the weight memory";
  const RawOutputs got = det.run(input.nhwc, input.height, input.width);
  const RawOutputs rounded = raw_from_json(test::read_json(dir / "raw_fp16_weights.json"), "raw_fp16_weights.json");
  const auto g = got.named(), w = want.named(), r = rounded.named();
  for (size_t i = 0; i < w.size(); ++i) {
    const test::ParityErrors ours = test::parity_errors(*g[i].second, *w[i].second);
    const test::ParityErrors torch = test::parity_errors(*r[i].second, *w[i].second);
    EXPECT_LE(ours.max_abs, 2 * torch.max_abs + test::kParityTolerance) << w[i].first;
    EXPECT_LE(ours.centered, 2 * torch.centered + test::kParityTolerance) << w[i].first;
    std::printf("    %-12s fp16 weights: max abs error %.2e (PyTorch with rounded weights %.2e), centred %.2e (%.2e)\n",
                w[i].first, ours.max_abs, torch.max_abs, ours.centered, torch.centered);
  }
}

TEST(DetectorParity, TinyFp16WeightsCpuTier) { check_fp16_weights("tiny", rt::Tier::CpuDriver); }
TEST(DetectorParity, TinyFp16WeightsPortableTier) { check_fp16_weights("tiny", rt::Tier::Portable); }
TEST(DetectorParity, FullFp16WeightsCpuTier) { check_fp16_weights("full", rt::Tier::CpuDriver); }

TEST(DetectorParity, FullCpuTier) {
  // 181 with every convolution an implicit gemm; on the cpu tier the 13 stride-1 3x3 convolutions
  // run as Winograd, 3 dispatches each (input transform, gemm, output transform): 207.
  EXPECT_LT(check_config("full", rt::Tier::CpuDriver), 210u) << "dispatches of the ResNet-50 6+6 network";
}

}  // namespace
}  // namespace odam::detector
